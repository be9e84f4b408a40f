#pragma once
// The coupled step as a list of named stages, compiled from the effects a scene calls for: an
// effect that is off has no stage, or no part in the one pass it shares with others, and costs
// nothing. Stage order and why: step.hpp. Timers are kept per stage (Workspace), so `rbcx bench step`
// reports each by name.
//
// Names: a stage that computes effects is named by them, joined with '+': the in-plane terms
// share one pass over the triangles (triangle_terms.hpp: three separate passes cost three walks
// of the mesh), so with the elastic law and the area penalty on it is "elasticity+area_constraint";
// the lattice is "lattice+shear" while the walls move and "lattice" in still fluid. The others
// ("spread", "interpolate", "move") serve every effect.
#include <string>
#include <vector>

#include "sim/effects.hpp"

namespace rbcx::sim {

enum class StageKind { triangle_terms, bending, spread, lattice, interpolate, move };

struct StageInfo {
  StageKind kind;
  const char* base;  // the name when it computes no effect of its own
  const char* what;
};

inline constexpr StageInfo stage_table[] = {
    {StageKind::triangle_terms, "triangle_terms",
     "in-plane elastic law and global area and volume penalties, one pass over the triangles (seed eq. 6-7)"},
    {StageKind::bending, "bending", "bending forces of cell.bending_model"},
    {StageKind::spread, "spread", "membrane forces to the lattice force density (seed eq. 8)"},
    {StageKind::lattice, "lattice", "collide and stream with the force (seed eq. 1); moving walls for shear"},
    {StageKind::interpolate, "interpolate", "node velocities from the lattice, with the blow-up check (seed eq. 11)"},
    {StageKind::move, "move", "explicit Euler node update (seed eq. 12)"},
};

struct Stage {
  StageKind kind;
  std::string name;
  EffectSet effects;  // what it computes (none: it serves them all)
};

// The stages for the effects the solver computes (the physics ones; marker and flow_field are
// outputs, observers of the run), in step order.
inline std::vector<Stage> compile_stages(const EffectSet& on) {
  auto named = [](StageKind k, EffectSet e) {
    std::string n;
    for (const EffectInfo& i : effect_table)
      if (has(e, i.effect)) {
        if (!n.empty()) n += '+';
        n += i.name;
      }
    return Stage{k, n.empty() ? stage_table[static_cast<int>(k)].base : n, e};
  };
  std::vector<Stage> s;
  EffectSet tri;
  for (Effect x : {Effect::elasticity, Effect::area_constraint, Effect::volume_constraint}) set(tri, x, has(on, x));
  if (tri.any()) s.push_back(named(StageKind::triangle_terms, tri));
  if (has(on, Effect::bending)) {
    EffectSet e;
    set(e, Effect::bending);
    s.push_back(named(StageKind::bending, e));
  }
  s.push_back(named(StageKind::spread, {}));
  EffectSet walls;
  set(walls, Effect::shear, has(on, Effect::shear));
  Stage lattice = named(StageKind::lattice, walls);
  if (has(on, Effect::shear)) lattice.name = "lattice+shear";
  s.push_back(lattice);
  s.push_back(named(StageKind::interpolate, {}));
  s.push_back(named(StageKind::move, {}));
  return s;
}

}  // namespace rbcx::sim
