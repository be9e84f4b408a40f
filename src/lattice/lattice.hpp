#pragma once
// The D3Q19 fluid: storage, boundaries and the fused stream-collide step.
//
// Layout: structure of arrays, one array per direction, x fastest; every x-row starts a cache
// line and holds just its nx cells (padded to whole lines when nx is not a multiple of one):
// the sweep wraps x itself at the row's two ends (see sweep_kernel.cpp), so a step moves no
// line but the cells' own (issue 19: ghost cells at x = -1 and x = nx cost every row two extra
// lines, 12.5% of the traffic in double at 128^3). Streaming is in place by
// the AA pattern (Bailey et al. 2009): an even step reads and writes a cell's own 19 slots
// (writing each post-collision value into the opposite slot), an odd step reads from the
// neighbours' opposite slots and writes to the neighbours' own slots. Both steps touch exactly
// 19 loads and 19 stores per cell, with no second lattice and no write-allocate traffic.
//
// Boundaries: periodic in x and z (and in y when walls are off). The y walls sit half-way
// between cells (y = -1/2 and y = ny - 1/2) and use bounce-back with Ladd's moving-wall term
//   f_ibar(x, t+1) = f_i*(x, t) - 6 w_i rho0 c_i.u_wall      (c_i pointing into the wall),
// with the top wall at +wall_speed along x and the bottom one at -wall_speed.
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "lattice/d3q19.hpp"
#include "lattice/params.hpp"
#include "lattice/sweep.hpp"

namespace rbcx::lattice {

struct Macro {
  double rho;
  double u[3];  // Guo: (sum c f + F/2) / rho, the second-order velocity; Luo: sum c f / rho
};

template <class T>
class Lattice {
 public:
  using value_type = T;  // the precision of populations and force field
  explicit Lattice(const Params& p);  // validates p; populations start at rest (rho = 1)
  Lattice(Lattice&&) noexcept = default;
  Lattice& operator=(Lattice&&) noexcept = default;

  const Params& params() const { return p_; }
  std::size_t cells() const { return n_; }
  long steps() const { return steps_; }
  int threads() const { return threads_; }  // of its own parallel sweeps
  // From the next sweep on, `n` threads (at least 1). Every cell is relaxed alike by whichever
  // thread, so the bits do not depend on it: a run may lend cores away for a while.
  void set_threads(int n) { threads_ = n > 1 ? n : 1; }
  // The raw state for checkpoints: the populations in their storage layout (parity and padding
  // included) and the step count. Layout 2 is this one; layout 1, with a ghost cell at each end
  // of every row (checkpoints written before issue 19's change), is converted on restore.
  // restore_state throws std::invalid_argument if the size does not match this lattice's in
  // the layout named, or the layout is unknown.
  static constexpr int state_layout = 2;
  std::size_t state_size() const { return static_cast<std::size_t>(d3q19::Q) * stride_; }
  const T* state() const { return f_.get(); }
  void restore_state(const T* data, std::size_t n, long steps, int layout = state_layout);
  // Shear rate of the wall-driven Couette flow, 2 U / ny (walls ny apart).
  // Changes the wall speed from the next step on (a live change of the shear rate); validated
  // like Params::wall_speed, throws std::invalid_argument.
  void set_wall_speed(double u);
  double wall_speed() const { return p_.wall_speed; }
  double shear_rate() const { return p_.walls ? 2.0 * p_.wall_speed / p_.ny : 0.0; }
  // y of a cell centre measured from the channel centre (the seed's y in u = gammadot y).
  double y_centred(int y) const { return y - 0.5 * (p_.ny - 1); }

  // Populations at rest (rho = 1, u = 0).
  void init_rest();
  // Steady Couette state u = (gammadot y, 0, 0): equilibrium plus its first-order
  // non-equilibrium part -3 tau w_i rho c_ix c_iy gammadot, so a run starts at steady flow.
  void init_shear();
  // Equilibrium at rho = 1 with the velocity u(x, y, z) returns (lattice units).
  template <class F>
  void init_velocity(F&& u);

  // Body-force density (lattice units), one array per component; needs Params::force_field.
  bool has_force() const { return static_cast<bool>(force_); }
  T* force(int component);
  const T* force(int component) const;
  void set_uniform_force(double fx, double fy, double fz);
  void clear_force();
  // Promise that the force is zero outside rows y in [y0, y1], z in [z0, z1] (z taken modulo
  // nz, y clipped to the box): those rows then take the unforced update, which does not read
  // the force arrays. The immersed boundary's force lives in the cell's block, a few percent of
  // the box. Until the next call; set_uniform_force and clear_force reset it to every row.
  void set_force_rows(int y0, int y1, int z0, int z1);
  // The velocity that the last step's collisions used in the rows set_force_rows named (the
  // Guo velocity (sum c f + F/2) / rho of the state before that step, as macro() gave it then):
  // three rows of values from x = 0, u_x, then u_y at + row_pitch(), then u_z; null for other
  // rows, or when no step has run since set_force_rows. The immersed boundary interpolates it
  // instead of reading 19 populations per cell again.
  const T* kept_velocity_row(int y, int z) const {  // inline: the interpolation asks per row
    if (!velocity_kept_ || y < 0 || y >= p_.ny || z < 0 || z >= p_.nz) return nullptr;
    const int s = row_slot_[static_cast<std::size_t>(y) + static_cast<std::size_t>(p_.ny) * z];
    return s < 0 ? nullptr : velocity_.data() + 3 * pitch_ * static_cast<std::size_t>(s);
  }
  std::size_t row_pitch() const { return pitch_; }

  void step();
  // One step shared by the threads of an enclosing parallel region, in two parts: the coupled
  // step relaxes the rows the force field leaves at zero while one thread computes the
  // membrane's forces and spreads them, then the forced rows. begin_shared_step on one thread
  // before the region (after set_force_rows), sweep_part on every thread of it (each row is
  // relaxed once, by whichever thread), end_shared_step on one thread after it. The same
  // populations and kept velocity as step(), bit for bit (rows are independent).
  struct SharedStep {
    SweepArgs<T> args;
    PlaneQueue planes[2];  // per part: unforced, forced
  };
  void begin_shared_step(SharedStep& s, int threads);
  void sweep_part(SharedStep& s, RowPart part, int me);
  void end_shared_step(const SharedStep& s);
  void run(long n) {
    for (long s = 0; s < n; ++s) step();
  }

  // Storage index of cell (x, y, z), 0 <= x < nx.
  std::size_t index(int x, int y, int z) const {
    return static_cast<std::size_t>(x) + pitch_ * (static_cast<std::size_t>(y) + static_cast<std::size_t>(p_.ny) * z);
  }
  // The 19 populations f_i (not shifted) that the next collision at this cell will read.
  void populations(int x, int y, int z, double f[d3q19::Q]) const;
  // The same as h_i = f_i - w_i, the stored (shifted) form.
  void shifted_populations(int x, int y, int z, double h[d3q19::Q]) const;
  Macro macro(int x, int y, int z) const;
  double mass() const;                      // sum over cells of rho
  std::array<double, 3> momentum() const;   // sum over cells of sum_i c_i f_i

  // Bytes one cell update moves at the least: 19 loads + 19 stores (+ the force field).
  std::size_t bytes_per_update() const {
    return 2 * d3q19::Q * sizeof(T) + (has_force() ? 3 * sizeof(T) : 0);
  }

 private:
  SweepArgs<T> sweep_args();  // the next step's arguments
  struct Free {
    void operator()(T* p) const;
  };
  using Buffer = std::unique_ptr<T[], Free>;
  static Buffer allocate(std::size_t count);

  T* pop(int i) { return f_.get() + static_cast<std::size_t>(i) * stride_; }
  const T* pop(int i) const { return f_.get() + static_cast<std::size_t>(i) * stride_; }
  void set_cell(int x, int y, int z, const double f[d3q19::Q]);
  void restore_layout1(const T* data, std::size_t n, long steps);  // steps: the state's parity

  Params p_;
  std::size_t n_ = 0;       // cells
  std::size_t stored_ = 0;  // storage elements per direction: rows of pitch_
  // Rows start cache-line aligned at x = 0 and are pitch_ elements long (nx rounded up to whole
  // lines), so aligned vector loads never split cache lines.
  std::size_t pitch_ = 0;
  std::ptrdiff_t upwind_[d3q19::Q] = {};  // index offset of x + c_i from x (no wrap)
  std::size_t stride_ = 0;  // elements between direction arrays (padded against cache aliasing)
  Buffer f_;                // 19 * stride_ shifted populations h_i = f_i - w_i
  Buffer force_;            // 3 * stride_ force density, or empty
  std::vector<int> row_slot_;  // per row: -1 = no force, else its slot in velocity_; empty =
                               // every row may carry force
  std::vector<T> velocity_;    // 3 rows of pitch_ per slot: see kept_velocity_row
  bool velocity_kept_ = false;
  long steps_ = 0;
  int threads_ = 1;
};

template <class T>
template <class F>
void Lattice<T>::init_velocity(F&& u) {
  using namespace d3q19;
  steps_ = 0;
  velocity_kept_ = false;
  for (int z = 0; z < p_.nz; ++z)
    for (int y = 0; y < p_.ny; ++y)
      for (int x = 0; x < p_.nx; ++x) {
        const std::array<double, 3> v = u(x, y, z);
        const double usq = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        double f[Q];
        for (int i = 0; i < Q; ++i) {
          const double cu = c[i][0] * v[0] + c[i][1] * v[1] + c[i][2] * v[2];
          f[i] = w[i] * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * usq);
        }
        set_cell(x, y, z, f);
      }
}

extern template class Lattice<double>;
extern template class Lattice<float>;

}  // namespace rbcx::lattice
