#include "lattice/lattice.hpp"

#include <omp.h>
#include <sys/mman.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <vector>

#include "lattice/collide.hpp"
#include "lattice/sweep.hpp"

namespace rbcx::lattice {

using namespace d3q19;

namespace {
inline int wrap(int a, int n) { return a < 0 ? a + n : (a >= n ? a - n : a); }
}  // namespace

template <class T>
void Lattice<T>::Free::operator()(T* p) const {
  std::free(p);
}

// 2 MiB-aligned and marked for transparent huge pages: a step walks 19 + 3 streams at once,
// and with 4 KiB pages the TLB misses of so many streams cost a good part of the bandwidth.
template <class T>
typename Lattice<T>::Buffer Lattice<T>::allocate(std::size_t count) {
  constexpr std::size_t huge = std::size_t(2) << 20;
  const std::size_t bytes = (count * sizeof(T) + huge - 1) / huge * huge;
  void* p = std::aligned_alloc(huge, bytes);
  if (!p) throw std::bad_alloc();
  madvise(p, bytes, MADV_HUGEPAGE);  // advice only: without THP the buffer still works
  return Buffer(static_cast<T*>(p));
}

template <class T>
Lattice<T>::Lattice(const Params& p) : p_(p) {
  validate(p_);
  n_ = static_cast<std::size_t>(p_.nx) * p_.ny * p_.nz;
  // Direction arrays start 192 bytes apart modulo 4 KiB, so the 38 streams of a step do not
  // fall into the same cache sets.
  const std::size_t page = 4096 / sizeof(T);
  const std::size_t line = 64 / sizeof(T);
  pitch_ = (static_cast<std::size_t>(p_.nx) + line - 1) / line * line;
  stored_ = pitch_ * p_.ny * p_.nz;
  for (int i = 0; i < Q; ++i)
    upwind_[i] = static_cast<std::ptrdiff_t>(c[i][0]) +
                 static_cast<std::ptrdiff_t>(pitch_) * (c[i][1] + static_cast<std::ptrdiff_t>(p_.ny) * c[i][2]);
  stride_ = (stored_ + page - 1) / page * page + 192 / sizeof(T);
  threads_ = p_.threads > 0 ? p_.threads : omp_get_max_threads();
  f_ = allocate(Q * stride_);
  if (p_.force_field) {
    force_ = allocate(3 * stride_);
    clear_force();
  }
  init_rest();
}

template <class T>
void Lattice<T>::init_rest() {
  steps_ = 0;
  // First touch in the same static schedule as the step, so pages sit near their thread.
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (int i = 0; i < Q; ++i) std::memset(pop(i), 0, stride_ * sizeof(T));
}

template <class T>
void Lattice<T>::init_shear() {
  const double g = shear_rate();
  const double tau = p_.tau;
  steps_ = 0;
  for (int z = 0; z < p_.nz; ++z)
    for (int y = 0; y < p_.ny; ++y) {
      const double ux = g * y_centred(y);
      for (int x = 0; x < p_.nx; ++x) {
        double f[Q];
        for (int i = 0; i < Q; ++i) {
          const double cu = c[i][0] * ux;
          f[i] = w[i] * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * ux * ux) -
                 3.0 * tau * w[i] * c[i][0] * c[i][1] * g;
        }
        set_cell(x, y, z, f);
      }
    }
}

template <class T>
void Lattice<T>::set_cell(int x, int y, int z, const double f[Q]) {
  // The natural layout is the one the next (even) step reads: steps_ is 0 here.
  for (int i = 0; i < Q; ++i) pop(i)[index(x, y, z)] = T(f[i] - w[i]);
}

template <class T>
T* Lattice<T>::force(int component) {
  if (!force_) throw std::logic_error("lattice: force field requested but Params::force_field is off");
  return force_.get() + static_cast<std::size_t>(component) * stride_;
}

template <class T>
const T* Lattice<T>::force(int component) const {
  return const_cast<Lattice*>(this)->force(component);
}

template <class T>
void Lattice<T>::set_uniform_force(double fx, double fy, double fz) {
  const double v[3] = {fx, fy, fz};
  for (int a = 0; a < 3; ++a) {
    T* F = force(a);
    for (std::size_t k = 0; k < stored_; ++k) F[k] = T(v[a]);
  }
  row_slot_.clear();
  velocity_kept_ = false;
}

template <class T>
void Lattice<T>::clear_force() {
  std::memset(force_.get(), 0, 3 * stride_ * sizeof(T));
  row_slot_.clear();
  velocity_kept_ = false;
}

template <class T>
void Lattice<T>::set_force_rows(int y0, int y1, int z0, int z1) {
  row_slot_.assign(static_cast<std::size_t>(p_.ny) * p_.nz, -1);
  if (z1 - z0 + 1 >= p_.nz) z0 = 0, z1 = p_.nz - 1;
  y0 = std::max(y0, 0);
  y1 = std::min(y1, p_.ny - 1);
  int slots = 0;
  for (int zu = z0; zu <= z1; ++zu) {
    const int z = ((zu % p_.nz) + p_.nz) % p_.nz;
    for (int y = y0; y <= y1; ++y) row_slot_[static_cast<std::size_t>(y) + static_cast<std::size_t>(p_.ny) * z] = slots++;
  }
  velocity_.resize(3 * pitch_ * static_cast<std::size_t>(slots));
  velocity_kept_ = false;
}

template <class T>
void Lattice<T>::shifted_populations(int x, int y, int z, double h[Q]) const {
  const std::size_t idx = index(x, y, z);
  if (steps_ % 2 == 0) {
    for (int i = 0; i < Q; ++i) h[i] = pop(i)[idx];
    return;
  }
  // After an even step the value that will arrive along c_i sits in the opposite slot of the
  // upwind cell (x and z wrapped), or, off a wall, in this cell's own slot i (bounced, plus
  // Ladd's term). Away from the walls and the x and z wraps that is a fixed offset.
  if (x > 0 && x < p_.nx - 1 && y > 0 && y < p_.ny - 1 && z > 0 && z < p_.nz - 1) {
    for (int i = 0; i < Q; ++i) h[i] = pop(opposite(i))[idx - upwind_[i]];
    return;
  }
  for (int i = 0; i < Q; ++i) {
    const int ys = y - c[i][1];
    if (p_.walls && (ys < 0 || ys >= p_.ny)) {
      const double uw = ys < 0 ? -p_.wall_speed : p_.wall_speed;
      h[i] = pop(i)[idx] + 6.0 * w[i] * c[i][0] * uw;
    } else {
      const std::size_t s = index(wrap(x - c[i][0], p_.nx), wrap(ys, p_.ny), wrap(z - c[i][2], p_.nz));
      h[i] = pop(opposite(i))[s];
    }
  }
}

template <class T>
void Lattice<T>::populations(int x, int y, int z, double f[Q]) const {
  shifted_populations(x, y, z, f);
  for (int i = 0; i < Q; ++i) f[i] += w[i];
}

// Moments from the shifted populations: sum_i w_i = 1 and sum_i w_i c_i = 0 exactly, so
// rho = 1 + sum h and j = sum c h, without the roundoff of the O(1) weights.
template <class T>
Macro Lattice<T>::macro(int x, int y, int z) const {
  double h[Q];
  shifted_populations(x, y, z, h);
  Macro m{1.0, {0.0, 0.0, 0.0}};
  double drho = 0.0;
  for (int i = 0; i < Q; ++i) {
    drho += h[i];
    for (int a = 0; a < 3; ++a) m.u[a] += c[i][a] * h[i];
  }
  m.rho = 1.0 + drho;
  if (force_ && p_.forcing == Forcing::guo) {
    const std::size_t idx = index(x, y, z);
    for (int a = 0; a < 3; ++a) m.u[a] += 0.5 * force(a)[idx];
  }
  for (int a = 0; a < 3; ++a) m.u[a] /= m.rho;
  return m;
}

// Total mass without visiting cells one by one: every stored slot of a cell is read by exactly
// one cell at the next collision (wall bounces read their own cell's slot, and their Ladd terms
// cancel between +x and -x), so the sum of all slots is the sum of rho. Row sums are added in
// order, so the result does not depend on the thread count.
template <class T>
double Lattice<T>::mass() const {
  const int rows = p_.ny * p_.nz;
  std::vector<double> row_sum(static_cast<std::size_t>(rows), 0.0);
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (int r = 0; r < rows; ++r) {
    const int y = r % p_.ny, z = r / p_.ny;
    const std::size_t base = index(0, y, z);
    double s = 0.0;
    for (int i = 0; i < Q; ++i) {
      const T* a = pop(i) + base;
      for (int x = 0; x < p_.nx; ++x) s += a[x];
    }
    row_sum[r] = s;
  }
  double dm = 0.0;
  for (double v : row_sum) dm += v;
  return static_cast<double>(n_) + dm;
}

template <class T>
std::array<double, 3> Lattice<T>::momentum() const {
  std::array<double, 3> j{0.0, 0.0, 0.0};
  double h[Q];
  for (int z = 0; z < p_.nz; ++z)
    for (int y = 0; y < p_.ny; ++y)
      for (int x = 0; x < p_.nx; ++x) {
        shifted_populations(x, y, z, h);
        for (int i = 0; i < Q; ++i)
          for (int a = 0; a < 3; ++a) j[a] += c[i][a] * h[i];
      }
  return j;
}

template <class T>
void Lattice<T>::restore_state(const T* data, std::size_t n, long steps, int layout) {
  if (layout != 1 && layout != state_layout)
    throw std::invalid_argument("lattice state layout " + std::to_string(layout) + " is unknown (this rbcx reads 1 and " +
                                std::to_string(state_layout) + ")");
  if (steps < 0) throw std::invalid_argument("lattice state at step " + std::to_string(steps) + " (must be >= 0)");
  if (layout == state_layout) {
    if (n != state_size())
      throw std::invalid_argument("lattice state of " + std::to_string(n) + " values does not fit this lattice (" +
                                  std::to_string(state_size()) + ")");
    std::copy_n(data, n, f_.get());
  } else {
    restore_layout1(data, n, steps);
  }
  steps_ = steps;
  velocity_kept_ = false;
}

// Layout 1 (rbcx before issue 19's change): rows began one cache line in, with a ghost cell at
// x = -1 just before x = 0 and one at x = nx, pitch1 = nx + 2 rounded up past the first line.
// After an odd step (steps even and > 0) the values streamed across the x boundary were still
// in the ghosts: slot i of the edge cell with c_ix = +1 (x = 0) at x = nx, with c_ix = -1
// (x = nx - 1) at x = -1, unless a wall bounce refilled it in place. After an even step the
// ghosts held copies of the real slots, which layout 2 reads across x itself.
template <class T>
void Lattice<T>::restore_layout1(const T* data, std::size_t n, long steps) {
  const std::size_t page = 4096 / sizeof(T);
  const std::size_t line = 64 / sizeof(T);
  const std::size_t first1 = line;
  const std::size_t pitch1 = (first1 + p_.nx + 1 + line - 1) / line * line;
  const std::size_t stored1 = pitch1 * p_.ny * p_.nz;
  const std::size_t stride1 = (stored1 + page - 1) / page * page + 192 / sizeof(T);
  if (n != Q * stride1)
    throw std::invalid_argument("lattice state of " + std::to_string(n) + " values (layout 1) does not fit this lattice (" +
                                std::to_string(Q * stride1) + ")");
  auto index1 = [&](int x, int y, int z) {
    return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(first1) + x) +
           pitch1 * (static_cast<std::size_t>(y) + static_cast<std::size_t>(p_.ny) * z);
  };
  const bool ghosts_hold_values = steps % 2 == 0;
  std::fill_n(f_.get(), state_size(), T(0));
  for (int i = 0; i < Q; ++i) {
    const T* in = data + static_cast<std::size_t>(i) * stride1;
    T* out = pop(i);
    for (int z = 0; z < p_.nz; ++z)
      for (int y = 0; y < p_.ny; ++y) {
        const int ys = y - c[i][1];
        const bool bounced = p_.walls && (ys < 0 || ys >= p_.ny);
        for (int x = 0; x < p_.nx; ++x) {
          int xs = x;
          if (ghosts_hold_values && !bounced) {
            if (c[i][0] == 1 && x == 0) xs = p_.nx;
            if (c[i][0] == -1 && x == p_.nx - 1) xs = -1;
          }
          out[index(x, y, z)] = in[index1(xs, y, z)];
        }
      }
  }
}

template <class T>
void Lattice<T>::set_wall_speed(double u) {
  Params q = p_;
  q.wall_speed = u;
  validate(q);
  p_ = q;
}

template <class T>
SweepArgs<T> Lattice<T>::sweep_args() {
  SweepArgs<T> a;
  a.f = f_.get();
  a.force = force_ ? force_.get() : nullptr;
  a.row_slot = row_slot_.empty() ? nullptr : row_slot_.data();
  a.velocity = row_slot_.empty() ? nullptr : velocity_.data();
  a.stride = stride_;
  a.pitch = pitch_;
  a.nx = p_.nx;
  a.ny = p_.ny;
  a.nz = p_.nz;
  a.walls = p_.walls;
  a.wall_speed = p_.wall_speed;
  a.forcing = p_.forcing;
  a.rates = make_rates<T>(p_);
  a.threads = threads_;
  a.odd = steps_ % 2 == 1;
  return a;
}

template <class T>
void Lattice<T>::step() {
  if (threads_ > 1 && !omp_in_parallel()) {
    SharedStep s;
    begin_shared_step(s, threads_);
#pragma omp parallel num_threads(threads_)
    sweep_part(s, RowPart::all, omp_get_thread_num());
    end_shared_step(s);
    return;
  }
  const SweepArgs<T> a = sweep_args();
  sweep(a);
  velocity_kept_ = a.velocity != nullptr && a.force != nullptr;
  ++steps_;
}

template <class T>
void Lattice<T>::begin_shared_step(SharedStep& s, int threads) {
  s.args = sweep_args();
  for (PlaneQueue& q : s.planes) q.reset(p_.nz, threads);
}

template <class T>
void Lattice<T>::sweep_part(SharedStep& s, RowPart part, int me) {
  SweepArgs<T> a = s.args;
  a.part = part;
  a.planes = &s.planes[part == RowPart::forced ? 1 : 0];
  a.me = me;
  sweep(a);
}

template <class T>
void Lattice<T>::end_shared_step(const SharedStep& s) {
  velocity_kept_ = s.args.velocity != nullptr && s.args.force != nullptr;
  ++steps_;
}

template class Lattice<double>;
template class Lattice<float>;

}  // namespace rbcx::lattice
