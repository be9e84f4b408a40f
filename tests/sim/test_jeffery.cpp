// Jeffery (1922), reference notes 3: a stiff oblate spheroid of axis ratio r = 0.5 with its
// symmetry axis in the shear plane tumbles with gammadot T = 2 pi (r + 1/r) = 15.7 and its axis
// at tan(phi) = r tan(gammadot t / (r + 1/r)) (phi from the gradient direction towards the flow;
// the long axis of the section, theta, is -phi). Tolerance 5% (notes: walls at +-5 R and Re > 0
// perturb it). Over half a period and a little: the lingering along the flow and the flip.
// Label `validation`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rbc_track.hpp"

using namespace rbc_validation;

TEST(Jeffery, StiffOblateSpheroidTumblesWithJefferysPeriodAndTanLaw) {
  const double r = 0.5, period = 2 * M_PI * (r + 1 / r);
  const std::string toml =
      "[cell]\nshape = \"spheroid\"\naspect = 0.5\nC = 10\ntheta0_deg = 0\nmesh_level = 3\n"
      "[flow]\nG = 0.002\n[domain]\nbox = 10\n[run]\nsnapshot_every = 0\n";
  const Track k = track(toml, 0.55 * period, 0.05);  // the lingering and the flip
  // The tan law says the phase psi = atan(tan(phi) / r) grows uniformly, psi = t / (r + 1/r):
  // the slow lingering near the flow and the quick flip are all in phi(psi). So: the measured
  // psi(t), unwrapped, must be a straight line (the law) of slope 2 pi / T (the period).
  std::vector<double> psi;
  for (double th : k.theta) psi.push_back(std::atan(std::tan(-th * M_PI / 180) / r) * 180 / M_PI);
  psi = sim::unwrap(psi, 180.0);
  // Least-squares line through the origin's neighbourhood: psi = a + b t.
  double st = 0, sp = 0, stt = 0, stp = 0;
  const double n = static_cast<double>(psi.size());
  for (std::size_t i = 0; i < psi.size(); ++i) st += k.t[i], sp += psi[i], stt += k.t[i] * k.t[i], stp += k.t[i] * psi[i];
  const double b = (n * stp - st * sp) / (n * stt - st * st), a = (sp - b * st) / n;
  double off_line = 0;
  for (std::size_t i = 0; i < psi.size(); ++i) off_line = std::max(off_line, std::abs(psi[i] - (a + b * k.t[i])));
  const double measured = 360.0 / b;
  std::printf("phase off its line by at most %.2f deg; period %.3f t* (Jeffery %.3f)\n", off_line, measured, period);
  EXPECT_LT(off_line, 0.05 * 180.0);  // the tan law, to 5% of a half turn of phase
  EXPECT_NEAR(measured / period, 1.0, 0.05);
  EXPECT_LT(k.worst_volume, 0.01);
}
