#include "coupling/delta.hpp"

#include <stdexcept>

namespace rbcx::coupling {

Kernel parse_kernel(const std::string& n) {
  if (n == "2-point") return Kernel::two_point;
  if (n == "3-point") return Kernel::three_point;
  if (n == "4-point") return Kernel::four_point;
  throw std::invalid_argument("unknown delta kernel \"" + n + "\"; allowed: \"2-point\", \"3-point\", \"4-point\"");
}

const char* name(Kernel k) {
  switch (k) {
    case Kernel::two_point: return "2-point";
    case Kernel::three_point: return "3-point";
    case Kernel::four_point: return "4-point";
  }
  return "?";
}

}  // namespace rbcx::coupling
