#pragma once
// Published steady deformations a study can compare with (../shared/reference/validation.md).
#include <optional>
#include <string>

namespace rbcx::study {

struct Published {
  double D = 0;       // steady Taylor deformation
  double spread = 0;  // half the range of the published values (0 for a formula)
  std::string source;
};

// Where the reference notes have a steady D for this case: a spherical capsule with Skalak's law
// at small G (small-deformation theory, section 1.1), a neo-Hookean capsule at G = 0.05 and 0.1
// (section 1.2), and with bending 0.0375 at G = 0.05 (section 1.4). Nothing for the RBC: the
// notes found no published D_xy(t) for it.
std::optional<Published> published_steady_D(const std::string& shape, const std::string& law, double C,
                                            double bending, double G);

}  // namespace rbcx::study
