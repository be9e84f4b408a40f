#pragma once
// Cell shapes mapped from the unit icosphere, scaled to a volume-equivalent radius and turned to
// their initial inclination in the shear plane.
//
// Body frame: the symmetry axis is y (the seed's eq. 5 puts the thickness along y), the disc
// plane is x-z. Lab frame: x = flow, y = gradient, z = vorticity; theta0 rotates the body about
// z, so theta0 = 0 lies flat along the flow and 90 deg stands across it (seed Figs. 5 and 16).
#include <string>

#include "common/names.hpp"

#include "membrane/mesh.hpp"

namespace rbcx::membrane {

enum class Shape { sphere, biconcave, spheroid };
inline constexpr Name<Shape> shape_names[] = {
    {Shape::biconcave, "biconcave", "biconcave disc", "the Evans-Fung red cell shape (seed eq. 5)"},
    {Shape::sphere, "sphere", "sphere", "a spherical capsule (validation)"},
    {Shape::spheroid, "spheroid", "spheroid", "an oblate spheroid of cell.aspect (Jeffery's orbits)"},
};
Shape parse_shape(const std::string& name);  // throws std::invalid_argument naming the allowed
const char* name(Shape s);

// Evans-Fung coefficients (seed eq. 5; Evans & Fung 1972).
inline constexpr double evans_fung_c0 = 0.207, evans_fung_c2 = 2.003, evans_fung_c4 = -1.123;

// Evans-Fung biconcave disc of disc radius R0 from unit-sphere points (x', y', z'):
//   x = R0 x',  z = R0 z',  y = sign(y') (R0/2) sqrt(1 - rho^2) (C0 + C2 rho^2 + C4 rho^4),
//   rho^2 = x'^2 + z'^2 (seed eq. 5 with the factor R0/2 of the reference notes).
Points evans_fung(const Points& unit_sphere, double R0);

// Oblate spheroid with symmetry semi-axis `aspect` and equatorial radius 1 (0 < aspect <= 1).
Points spheroid(const Points& unit_sphere, double aspect);

struct CellSpec {
  Shape shape = Shape::biconcave;
  double aspect = 0.5;     // spheroid only: symmetry-axis length / equatorial diameter, (0, 1]
  int level = 3;           // icosphere level 0..5
  double radius = 1.0;     // volume-equivalent radius R = (3V / 4 pi)^(1/3) of the mesh
  double theta0_deg = 45;  // initial angle of the long axis to the flow direction
};

struct Cell {
  Mesh mesh;       // reference (stress-free) shape, centred at the origin, oriented
  int marker = 0;  // node on the rim in the shear plane, at body (+R0, 0, 0) before rotation
  CellSpec spec;
};

// Builds the cell; throws std::invalid_argument naming the bad field and what is allowed.
Cell make_cell(const CellSpec& spec);
// How many cells (meshes) make_cell has built in this process: a live change that must not
// rebuild the mesh is tested against it.
long cells_built();

}  // namespace rbcx::membrane
