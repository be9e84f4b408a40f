#include "sim/simulation.hpp"

#include <omp.h>

#include <chrono>
#include <exception>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <variant>

namespace rbcx::sim {

Instability::Instability(long s, int n, double v)
    : std::runtime_error("node " + std::to_string(n) + " moved " + std::to_string(v) + " lattice spacings in step " +
                         std::to_string(s) + " (numerical instability)"),
      step(s), node(n), speed(v) {}

namespace {
membrane::Cell build_cell(const RunSetup& s) {
  membrane::CellSpec spec = s.cell;
  spec.radius = s.flow.radius;
  return membrane::make_cell(spec);
}

membrane::MembraneParams membrane_params(const RunSetup& s, const LatticeUnits& u) {
  membrane::MembraneParams p;
  p.law = membrane::make_law(s.law, u.Es, s.C);
  p.elastic = s.elastic;
  p.bending = {s.bending_model, u.kappa, u.c0};
  // Penalties scale with Es like the elastic law, so they keep their meaning when G changes.
  p.k_area = s.area_modulus * u.Es;
  p.k_volume = s.volume_modulus * u.Es / s.flow.radius;
  return p;
}

using Fluid = std::variant<lattice::Lattice<double>, lattice::Lattice<float>>;
using FluidSpreader = std::variant<coupling::Spreader<double>, coupling::Spreader<float>>;

lattice::Params lattice_params(const RunSetup& s, const LatticeUnits& u) {
  lattice::Params p;
  p.nx = p.ny = p.nz = u.n;
  p.tau = u.tau;
  p.collision = s.collision;
  p.wall_speed = s.shear ? u.wall_speed : 0.0;  // shear off: walls at rest, the fluid still
  p.force_field = true;
  p.threads = s.threads;
  return p;
}

Fluid make_fluid(const RunSetup& s, const LatticeUnits& u) {
  if (s.single) return Fluid(std::in_place_type<lattice::Lattice<float>>, lattice_params(s, u));
  return Fluid(std::in_place_type<lattice::Lattice<double>>, lattice_params(s, u));
}
FluidSpreader make_spreader(const RunSetup& s) {
  if (s.single) return FluidSpreader(std::in_place_type<coupling::Spreader<float>>, s.kernel);
  return FluidSpreader(std::in_place_type<coupling::Spreader<double>>, s.kernel);
}
}  // namespace

Simulation::Simulation(const RunSetup& s)
    : setup_(s),
      units_(derive(s.flow)),
      cell_(build_cell(s)),
      membrane_(cell_.mesh, membrane_params(s, units_)),
      lat_(make_fluid(s, units_)),
      spreader_(make_spreader(s)) {
  std::visit([](auto& l) { l.init_shear(); }, lat_);
  // The cell sits at the box centre, where u = gammadot y is zero (or y0 above it).
  const double c = 0.5 * (units_.n - 1);
  X_ = cell_.mesh.nodes.colwise() + Eigen::Vector3d(c, c + s.y0, c);
  V0_ = membrane::volume(cell_.mesh.nodes, cell_.mesh.triangles);
  A0_ = membrane::area(cell_.mesh.nodes, cell_.mesh.triangles);
  F_.setZero(3, X_.cols());  // stays zero when no membrane term is on
  compile();
  set_schedule(Schedule::measure);
}

EffectSet Simulation::effects() const {
  EffectSet e;
  set(e, Effect::shear, setup_.shear);
  set(e, Effect::elasticity, membrane_.elasticity() != nullptr);
  set(e, Effect::bending, membrane_.bending() != nullptr);
  set(e, Effect::area_constraint, membrane_.has_area_penalty());
  set(e, Effect::volume_constraint, membrane_.has_volume_penalty());
  return e;
}

// The stage list from the effects; a stage kept across a live change keeps its time.
void Simulation::compile() {
  std::vector<Stage> next = compile_stages(effects());
  for (Stage& n : next)
    for (const Stage& o : stages_)
      if (o.name == n.name) n.seconds = o.seconds;
  stages_ = std::move(next);
  first_force_stage_triangles_ = membrane_.has_triangle_terms();
  last_force_stage_ = membrane_.bending() ? StageKind::bending
                      : membrane_.has_triangle_terms() ? StageKind::triangle_terms
                                                       : StageKind::spread;
  if (last_force_stage_ == StageKind::spread) F_.setZero(3, X_.cols());  // no term: no force
}

StepTimes Simulation::times() const {
  StepTimes t;
  t.step = step_seconds_;
  for (const Stage& s : stages_) switch (s.kind) {
      case StageKind::triangle_terms:
      case StageKind::bending: t.membrane += s.seconds; break;
      case StageKind::spread: t.spread += s.seconds; break;
      case StageKind::lattice: t.lattice += s.seconds; break;
      case StageKind::interpolate: t.interpolate += s.seconds; break;
      case StageKind::move: t.move += s.seconds; break;
    }
  return t;
}

template <class F>
void Simulation::visit_coupling(F&& f) {
  std::visit(
      [&](auto& lat) {
        using T = typename std::decay_t<decltype(lat)>::value_type;
        f(lat, std::get<coupling::Spreader<T>>(spreader_));
      },
      lat_);
}

// One stage of the step. The membrane's stages work on the nodes as quads: the first converts
// them, the last writes the forces F_ (membrane.hpp), so the staged forces are those of
// Membrane::forces bit for bit.
void Simulation::run_stage(StageKind k) {
  switch (k) {
    case StageKind::triangle_terms:
      membrane_.begin_forces(X_);
      membrane_.add_triangle_terms();
      if (last_force_stage_ == k) membrane_.finish_forces(F_);
      break;
    case StageKind::bending:
      if (!first_force_stage_triangles_) membrane_.begin_forces(X_);
      membrane_.add_bending();
      membrane_.finish_forces(F_);
      break;
    case StageKind::spread:
      visit_coupling([&](auto& lat, auto& spreader) { spreader.spread(X_, F_, lat); });
      break;
    case StageKind::lattice:
      // The lattice step keeps the velocity its collisions used in the force's rows: the Guo
      // velocity of the state before the step, with the force just spread (reference notes
      // 6.6, step 3). Interpolating it after the step moves the nodes exactly as interpolating
      // before would, without reading the populations of the membrane's cells a second time.
      std::visit([](auto& l) { l.step(); }, lat_);
      t_star_ += units_.gammadot;
      break;
    case StageKind::interpolate: {
      visit_coupling([&](const auto& lat, const auto& spreader) { coupling::interpolate_kept(lat, spreader, U_); });
      // A node faster than a lattice spacing per step (or not finite) means the explicit
      // coupling has blown up; stop before the nodes move.
      Eigen::Index worst = 0;
      const double umax = U_.cols() ? U_.colwise().lpNorm<Eigen::Infinity>().maxCoeff(&worst) : 0.0;
      if (!(umax <= 1.0)) throw Instability(steps() - 1, static_cast<int>(worst), umax);  // the step just run
      break;
    }
    case StageKind::move: X_ += U_; break;
  }
}

namespace {
// The measurement of Schedule::measure: warm-up steps, then batches alternating between the two.
constexpr long trial_warmup = 16, trial_batch = 8, trial_end = trial_warmup + 8 * trial_batch;
}  // namespace

void Simulation::set_schedule(Schedule s) {
  can_overlap_ = std::visit([](const auto& l) { return l.threads(); }, lat_) > 1;
  schedule_ = s;
  measuring_ = s == Schedule::measure;
  trial_step_ = 0;
  trial_seconds_[0] = trial_seconds_[1] = 0.0;
}

bool Simulation::overlapped() const {
  if (!can_overlap_) return false;
  if (schedule_ != Schedule::measure) return schedule_ == Schedule::overlapped;
  return trial_step_ >= trial_warmup && (trial_step_ - trial_warmup) / trial_batch % 2 == 1;
}

void Simulation::step() {
  const bool over = overlapped();
  const auto t0 = std::chrono::steady_clock::now();
  if (over) step_overlapped();
  else step_in_sequence();
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  step_seconds_ += dt;
  if (schedule_ == Schedule::measure && can_overlap_) {
    if (trial_step_ >= trial_warmup) trial_seconds_[over ? 1 : 0] += dt;
    if (++trial_step_ == trial_end)
      schedule_ = trial_seconds_[1] < trial_seconds_[0] ? Schedule::overlapped : Schedule::in_sequence;
  }
}

void Simulation::step_in_sequence() {
  // One clock reading per stage boundary: each stage ends where the next starts.
  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  for (Stage& s : stages_) {
    run_stage(s.kind);
    const auto t1 = clock::now();
    s.seconds += std::chrono::duration<double>(t1 - t0).count();
    t0 = t1;
  }
}

// The force stages and spreading on thread 0, beside the other threads' unforced rows; after a
// barrier (the force field is complete) every thread takes forced rows. Which rows are forced
// is known before the forces: plan_rows takes it from the node positions. The stages after the
// lattice run as in sequence.
void Simulation::step_overlapped() {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  std::size_t k = 0;
  while (stages_[k].kind != StageKind::lattice) ++k;
  const std::size_t lattice_stage = k;
  std::exception_ptr failed;
  visit_coupling([&](auto& lat, auto& spreader) {
    typename std::decay_t<decltype(lat)>::SharedStep shared;
    spreader.plan_rows(X_, lat);
    lat.begin_shared_step(shared, lat.threads());
#pragma omp parallel num_threads(lat.threads())
    {
      const int me = omp_get_thread_num();
      if (me == 0) {
        // An exception may not leave the region: kept, and thrown after it.
        try {
          auto a = clock::now();
          for (std::size_t i = 0; i < lattice_stage; ++i) {
            if (stages_[i].kind == StageKind::spread) spreader.spread_planned(X_, F_, lat);
            else run_stage(stages_[i].kind);
            const auto b = clock::now();
            stages_[i].seconds += std::chrono::duration<double>(b - a).count();
            a = b;
          }
        } catch (...) {
          failed = std::current_exception();
        }
      }
      lat.sweep_part(shared, lattice::RowPart::unforced, me);
#pragma omp barrier
      lat.sweep_part(shared, lattice::RowPart::forced, me);
    }
    lat.end_shared_step(shared);
  });
  if (failed) std::rethrow_exception(failed);
  t_star_ += units_.gammadot;
  auto t1 = clock::now();
  stages_[lattice_stage].seconds += std::chrono::duration<double>(t1 - t0).count();
  for (std::size_t i = lattice_stage + 1; i < stages_.size(); ++i) {
    run_stage(stages_[i].kind);
    const auto t2 = clock::now();
    stages_[i].seconds += std::chrono::duration<double>(t2 - t1).count();
    t1 = t2;
  }
}

void Simulation::run_to(double t) {
  while (t_star_ < t - 1e-9 * units_.gammadot) step();
}

void Simulation::retune(const RunSetup& s) {
  const RunSetup& o = setup_;
  const bool same_geometry = s.flow.radius == o.flow.radius && s.flow.box == o.flow.box && s.flow.tau == o.flow.tau &&
                             s.cell.shape == o.cell.shape && s.cell.aspect == o.cell.aspect &&
                             s.cell.level == o.cell.level && s.cell.theta0_deg == o.cell.theta0_deg && s.y0 == o.y0 &&
                             s.kernel == o.kernel && s.collision == o.collision;
  if (!same_geometry)
    throw std::invalid_argument("this change needs a restart of the cell (mesh, shape, theta0, box, resolution, tau, "
                                "kernel or collision differ)");
  const LatticeUnits u = derive(s.flow);
  if (s.single != o.single) throw std::invalid_argument("a change of domain.precision needs a restart of the cell");
  std::visit([&](auto& l) { l.set_wall_speed(s.shear ? u.wall_speed : 0.0); }, lat_);  // validates the Mach number first
  units_ = u;
  setup_ = s;
  // New moduli in place where the same terms stay on (a change of G or bending); a term that
  // comes or goes is built from the mesh.
  const membrane::MembraneParams mp = membrane_params(s, units_);
  if (!membrane_.retune(mp)) membrane_ = membrane::Membrane(cell_.mesh, mp);
  compile();
  if (measuring_) set_schedule(Schedule::measure);  // other terms, another balance
}

Diagnostics Simulation::diagnostics() const {
  Diagnostics d;
  d.t_star = t_star();
  const Eigen::Vector3d centroid = X_.rowwise().mean();
  d.section = shear_plane_section(X_, cell_.mesh.triangles, centroid.z());
  d.ellipsoid = inertia_ellipsoid(X_, cell_.mesh.triangles);
  // Not measured when the scene turns the marker off: NaN in the results, and the regime says so.
  d.marker_angle_deg = setup_.marker ? angle_deg(X_(0, cell_.marker), X_(1, cell_.marker), d.section.cx, d.section.cy)
                                     : std::nan("");
  d.volume_rel = membrane::volume(X_, cell_.mesh.triangles) / V0_;
  d.area_rel = membrane::area(X_, cell_.mesh.triangles) / A0_;
  d.energy = membrane_.energy(X_);
  d.min_angle_deg = membrane::quality(X_, cell_.mesh.triangles).min_angle_deg;
  d.lattice_mass = visit_lattice([](const auto& l) { return l.mass(); });
  return d;
}

}  // namespace rbcx::sim

namespace rbcx::sim {

State Simulation::state() const {
  State s;
  s.steps = steps();
  s.t_star = t_star_;
  s.X = X_;
  visit_lattice([&](const auto& l) { s.populations.assign(l.state(), l.state() + l.state_size()); });
  return s;
}

void Simulation::restore(const State& s) {
  if (s.X.cols() != X_.cols()) throw std::invalid_argument("checkpoint has " + std::to_string(s.X.cols()) +
                                                           " membrane nodes, this setup " + std::to_string(X_.cols()));
  std::visit(
      [&](auto& l) {
        // Single-precision populations went into the checkpoint as doubles: exactly back.
        using T = typename std::decay_t<decltype(l)>::value_type;
        const std::vector<T> raw(s.populations.begin(), s.populations.end());
        l.restore_state(raw.data(), raw.size(), s.steps, s.population_layout);
      },
      lat_);
  X_ = s.X;
  t_star_ = s.t_star;
}

}  // namespace rbcx::sim
