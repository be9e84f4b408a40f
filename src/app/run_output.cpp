#include "app/run_output.hpp"

#include <omp.h>

#include <algorithm>
#include <filesystem>

#include "io/checkpoint.hpp"
#include "io/results_reader.hpp"
#include "run/snapshot_of.hpp"

namespace rbcx::app {

void RunOutput::describe(const scene::Scene& sc, const sim::Simulation& run) {
  const std::filesystem::path p(h5_);
  xdmf_ = (p.parent_path() / (p.stem().string() + ".xdmf")).string();
  slices_ = sim::has(sc.effects, sim::Effect::flow_field);
  nodes_ = run.cell().mesh.size();
  triangles_ = static_cast<int>(run.cell().mesh.triangles.size());
}

RunOutput::RunOutput(const std::string& h5, const scene::Scene& sc, const sim::Simulation& run, long samples,
                     long snapshots)
    : h5_(h5), scene_(sc) {
  describe(sc, run);
  writer_ = std::make_unique<io::ResultsWriter>(h5, samples, snapshots);
}

RunOutput::RunOutput(const std::string& h5, const scene::Scene& sc, const sim::Simulation& run)
    : h5_(h5), scene_(sc) {
  describe(sc, run);
  const sim::LatticeUnits& u = run.units();
  io::RunInfo info;
  info.G = sc.G;
  info.Re = sc.Re;
  info.C = sc.C;
  info.theta0_deg = sc.theta0_deg;
  info.mesh_level = sc.mesh_level;
  info.mesh_nodes = run.cell().mesh.size();
  info.R_lattice = sc.resolution;
  info.tau = u.tau;
  info.lattice_shape[0] = info.lattice_shape[1] = info.lattice_shape[2] = u.n;
  info.threads = omp_get_max_threads();
  info.marker_node = sim::has(sc.effects, sim::Effect::marker) ? run.cell().marker : -1;
  info.scene_toml = scene::to_toml(sc);
  info.rbcx_version = RBCX_VERSION;
  if (slices_) {
    info.slice_nx = info.slice_ny = u.n;
    info.slice_x0_R = -0.5 * (u.n - 1) / sc.resolution;
    info.slice_spacing_R = 1.0 / sc.resolution;
  }
  membrane::Mesh ref = run.cell().mesh;
  ref.nodes /= sc.resolution;
  writer_ = std::make_unique<io::ResultsWriter>(h5, info, ref);
}

double RunOutput::wall() const {
  return deterministic_ ? 0.0 : std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void RunOutput::sample(const sim::Simulation& run, const sim::Diagnostics& d, bool snapshot) {
  io::Sample row{d.t_star, d.section.D_xy, d.section.theta_deg, d.marker_angle_deg, d.volume_rel, d.area_rel};
  row.energy_elastic = d.energy.elastic;
  row.energy_bending = d.energy.bending;
  row.energy_area = d.energy.area;
  row.energy_volume = d.energy.volume;
  row.min_angle_deg = d.min_angle_deg;
  row.lattice_mass = d.lattice_mass;
  row.wall_seconds = wall();
  row.axis_deg = d.axis_deg;
  writer_->append(row);
  if (!snapshot) return;
  // The one snapshot maker (run/snapshot_of.hpp): positions in R about the box centre, the slice
  // in gammadot R.
  const view::Snapshot snap = run::snapshot_of(run, scene_, d, slices_);
  if (!slices_) {
    writer_->snapshot(d.t_star, snap.positions);
    return;
  }
  ++slices_written_;
  writer_->snapshot(d.t_star, snap.positions, snap.flow.u.data());
}

void RunOutput::progress(const sim::Simulation& run) { writer_->progress(run.steps(), wall()); }

void RunOutput::status(const run::Outcome& o) {
  static constexpr const char* names[] = {"running", "done", "until", "stopped", "failed"};
  writer_->attribute("status", std::string(names[static_cast<int>(o.end)]));
  writer_->attribute("status_reason", o.reason);
}

void RunOutput::finish(const sim::Regime& regime) {
  if (finished_) return;
  finished_ = true;
  writer_->attribute("regime", sim::name(regime.motion));
  writer_->attribute("regime_period", regime.period);
  writer_->attribute("regime_amplitude_deg", regime.amplitude_deg);
  writer_->attribute("tank_treading_period", regime.tank_treading_period);
  writer_->attribute("mean_inclination_deg", regime.mean_deg);
  writer_->attribute("D_mean", regime.D_mean);
  writer_->attribute("D_amplitude", regime.D_amplitude);
  writer_->attribute("regime_needs_t_star", regime.needs_t);
  writer_->attribute("regime_why", regime.why);
  writer_->attribute("regime_since_t_star", regime.since_t);
  // The regime's cycles, one row each (sim::Cycle).
  std::vector<double> t0, period, D_mean, D_amp, incl;
  for (const sim::Cycle& c : regime.cycles) {
    t0.push_back(c.t_start);
    period.push_back(c.period);
    D_mean.push_back(c.D_mean);
    D_amp.push_back(c.D_amplitude);
    incl.push_back(c.inclination_amplitude_deg);
  }
  writer_->columns("regime_cycles", {{"t_start", t0},
                                     {"period", period},
                                     {"D_mean", D_mean},
                                     {"D_amplitude", D_amp},
                                     {"inclination_amplitude_deg", incl}});
  writer_->finish();
  io::write_xdmf(xdmf_, std::filesystem::path(h5_).filename().string(), nodes_, triangles_, io::read_snapshot_times(h5_));
}

run::Series series_so_far(const std::string& h5, long samples) {
  const std::string from = std::filesystem::exists(h5 + ".partial") ? h5 + ".partial" : h5;
  const io::ResultsReader r(from);
  run::Series s{r.series("t_star"), r.series("theta_deg"), r.series("marker_angle_deg"), r.series("D_xy"),
                r.series("axis_deg")};
  for (auto* v : {&s.t, &s.theta, &s.marker, &s.D, &s.axis})
    v->resize(std::min<std::size_t>(v->size(), static_cast<std::size_t>(samples)));
  return s;
}

void ResultsObserver::begin(const run::Runner& r) {
  if (out_) return;  // resumed: the file goes on
  out_ = std::make_unique<RunOutput>(name_(cells_++), r.scene(), r.simulation());
  out_->set_deterministic(deterministic_);
}

void ResultsObserver::output(const run::Runner& r, const sim::Diagnostics& d, bool snapshot) {
  out_->sample(r.simulation(), d, snapshot);
  out_->progress(r.simulation());
}

void ResultsObserver::end(const run::Runner& r, const run::Outcome& o) {
  if (!out_) return;
  out_->progress(r.simulation());
  out_->status(o);
  out_->finish(r.regime());
  slices_ += out_->slices();
  out_.reset();
}

void Checkpointer::write(const run::Runner& r, const sim::SavedState& st, long samples, long snapshots) {
  const auto t0 = clock::now();
  io::Checkpoint c;
  c.scene_toml = scene::to_toml(r.scene());
  c.rbcx_version = RBCX_VERSION;
  c.steps = st.steps;
  c.t_star = st.t_star;
  c.positions = st.X;
  c.populations = st.populations;
  c.population_layout = st.population_layout;
  c.samples = samples;
  c.snapshots = snapshots;
  io::write_checkpoint(path_, c);
  last_seconds_ = std::chrono::duration<double>(clock::now() - t0).count();
  last_mb_ = static_cast<double>(std::filesystem::file_size(path_)) / 1e6;
  ++written_;
}

}  // namespace rbcx::app
