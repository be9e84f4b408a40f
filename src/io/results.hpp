#pragma once
// The results file of a run (HDF5). Names are an interface, documented in the README:
//   root attributes  G, Re, C, theta0_deg, mesh_level, mesh_nodes, R_lattice, tau,
//                    lattice_shape (nx, ny, nz), steps, wall_seconds, threads, scene_toml,
//                    rbcx_version; added: marker_node, regime, regime_period, regime_amplitude_deg
//   /timeseries/{t_star, D_xy, theta_deg, marker_angle_deg, volume_rel, area_rel}   (1-D, equal
//                    length, appended and flushed at every output so a killed run keeps them),
//                    and added beside them: energy_{elastic,bending,area,volume}, min_angle_deg,
//                    lattice_mass, wall_seconds
//   /mesh/triangles (Nt x 3, int), /mesh/reference (Nn x 3)
//   /snapshots/t_star (Ns), /snapshots/positions (Ns x Nn x 3): positions in units of R
//                    relative to the box centre, t* = gammadot t
//   /snapshots/velocity_slice (Ns x ny x nx x 2), when the effect "flow_field" is on: (ux, uy) in
//                    units of gammadot R in the plane z = 0 through the box centre; attributes
//                    x0_R (coordinate of cell 0, relative to the centre, in R; the same in y) and
//                    spacing_R (one lattice spacing in R)
//   /regime_cycles/{t_start, period, D_mean, D_amplitude, inclination_amplitude_deg} (1-D, one
//                    row per whole period the classifier measured, sim::Cycle; added)
// The file is written as PATH.partial and renamed to PATH when the run ends (also on Ctrl-C),
// so an older complete file is never replaced by half a new one.
#include <hdf5.h>

#include <string>
#include <utility>
#include <vector>

#include "membrane/mesh.hpp"

namespace rbcx::io {

struct RunInfo {
  double G = 0, Re = 0, C = 0, theta0_deg = 0;
  int mesh_level = 0, mesh_nodes = 0;
  double R_lattice = 0, tau = 0;
  int lattice_shape[3] = {0, 0, 0};
  int threads = 1;
  int marker_node = -1;  // added attribute: the marker's node index (renderers show it)
  std::string scene_toml, rbcx_version;
  // Velocity slices stored with the snapshots: cells per row and column (0: none).
  int slice_nx = 0, slice_ny = 0;
  double slice_x0_R = 0, slice_spacing_R = 0;
};

// One output row. The first six are the documented /timeseries; the rest are added series
// (energy per membrane term in lattice units, smallest triangle angle, total lattice mass,
// wall-clock seconds since the start of the run).
struct Sample {
  double t_star, D_xy, theta_deg, marker_angle_deg, volume_rel, area_rel;
  double energy_elastic = 0, energy_bending = 0, energy_area = 0, energy_volume = 0;
  double min_angle_deg = 0, lattice_mass = 0, wall_seconds = 0;
  double axis_deg = 0;  // the disc's long axis, its normal followed (sim/orientation.hpp)
};
inline constexpr int sample_fields = 14;

class ResultsWriter {
 public:
  // Creates PATH.partial with the root attributes and the mesh. Throws std::runtime_error.
  ResultsWriter(const std::string& path, const RunInfo& info, const membrane::Mesh& reference_in_R);
  // Reopens the results of an interrupted run to continue it (rbcx run --resume): PATH.partial if
  // a killed run left one, else a copy of PATH as PATH.partial; every series is cut back to
  // `samples` rows and the snapshots to `snapshots`, the counts of the checkpoint resumed from.
  ResultsWriter(const std::string& path, long samples, long snapshots);
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  void append(const Sample& s);
  // positions_in_R: 3 x Nn, in units of R relative to the box centre; slice: ny x nx x 2 values
  // in units of gammadot R, given exactly when RunInfo asked for slices.
  void snapshot(double t_star, const membrane::Points& positions_in_R, const double* slice = nullptr);
  void progress(long steps, double wall_seconds);
  // Extra root attributes (additions to the documented set, e.g. the detected regime).
  void attribute(const std::string& name, double value);
  void attribute(const std::string& name, const std::string& value);
  // A table of equal-length columns as 1-D datasets /GROUP/NAME (the group made if missing, a
  // column of the same name written before replaced), e.g. the regime's cycles.
  void columns(const std::string& group, const std::vector<std::pair<std::string, std::vector<double>>>& cols);
  // Flushes, closes and renames PATH.partial to PATH. Idempotent.
  void finish();

  long samples() const { return n_samples_; }
  long snapshots() const { return n_snapshots_; }

 private:
  std::string path_, partial_;
  hid_t file_ = -1;
  hid_t series_[sample_fields];
  hid_t snap_t_ = -1, snap_x_ = -1, snap_u_ = -1;
  hsize_t slice_tail_[3] = {0, 0, 0};
  long n_samples_ = 0, n_snapshots_ = 0;
  int nodes_ = 0;
  bool finished_ = false;
};

// The XDMF file next to a results file: ParaView's default reader opens it as a time series
// of the membrane (triangles and the snapshot positions, by reference into the HDF5 file).
void write_xdmf(const std::string& xdmf_path, const std::string& h5_name, int nodes, int triangles,
                const std::vector<double>& t_star);

// Reads /snapshots/t_star of a finished results file (for XDMF and renderers).
std::vector<double> read_snapshot_times(const std::string& h5_path);

}  // namespace rbcx::io
