#include "coupling/delta.hpp"

#include <stdexcept>

namespace rbcx::coupling {

Kernel parse_kernel(const std::string& n) {
  if (const auto k = find_name(kernel_names, n)) return *k;
  throw std::invalid_argument("unknown delta kernel \"" + n + "\"; allowed: " + name_list(kernel_names));
}

const char* name(Kernel k) { return name_of(kernel_names, k); }

}  // namespace rbcx::coupling
