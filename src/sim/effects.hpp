#pragma once
// The physical effects a run can include. One table gives the enum, the names used in scene
// files ([effects] disable = [...]), logs and results files, and a line for the UI, so no list
// is typed twice. A scene's effects are derived from its content and masked by the user; an
// effect that is off is not computed at all.
#include <bitset>
#include <optional>
#include <string>

namespace rbcx::sim {

enum class Effect {
  shear,       // moving walls that drive u = gammadot y
  elasticity,  // the membrane's in-plane elastic forces (Skalak / neo-Hookean)
  bending,     // bending forces, cell.bending_model (needs cell.bending > 0)
  area_constraint,    // global area penalty (needs cell.area_modulus > 0)
  volume_constraint,  // global volume penalty (needs cell.volume_modulus > 0)
  marker,      // tracking of the marker node's angle
  flow_field,  // shear-plane velocity slices stored with each snapshot (for streamlines)
  count
};

struct EffectInfo {
  Effect effect;
  const char* name;
  const char* what;
};

inline constexpr EffectInfo effect_table[] = {
    {Effect::shear, "shear", "moving walls driving the simple shear"},
    {Effect::elasticity, "elasticity", "membrane elastic forces"},
    {Effect::bending, "bending", "membrane bending forces"},
    {Effect::area_constraint, "area_constraint", "global membrane area penalty"},
    {Effect::volume_constraint, "volume_constraint", "global cell volume penalty"},
    {Effect::marker, "marker", "marker point angle"},
    {Effect::flow_field, "flow_field", "shear-plane velocity slices in the snapshots"},
};
static_assert(sizeof(effect_table) / sizeof(effect_table[0]) == static_cast<std::size_t>(Effect::count));

using EffectSet = std::bitset<static_cast<std::size_t>(Effect::count)>;

inline const char* effect_name(Effect e) { return effect_table[static_cast<int>(e)].name; }
inline std::optional<Effect> parse_effect(const std::string& n) {
  for (const EffectInfo& i : effect_table)
    if (n == i.name) return i.effect;
  return std::nullopt;
}
inline std::string effect_names() {
  std::string s;
  for (const EffectInfo& i : effect_table) s += std::string(s.empty() ? "" : ", ") + "\"" + i.name + "\"";
  return s;
}
inline bool has(const EffectSet& s, Effect e) { return s.test(static_cast<std::size_t>(e)); }
inline void set(EffectSet& s, Effect e, bool on = true) { s.set(static_cast<std::size_t>(e), on); }

}  // namespace rbcx::sim
