#pragma once
// One cell's collision, written once for BGK and TRT and both force schemes.
//
// Populations are stored shifted, h_i = f_i - w_i (rho0 = 1), so single precision keeps its
// digits for the small deviations that carry the flow. The cell is relaxed pair by pair
// (i, opposite i): the even part h+ with omega+ = 1/tau, the odd part h- with omega-; BGK is the
// special case omega- = omega+ (then the update equals seed eq. 1 term by term).
//
// Equilibrium, seed eq. 3 with c = 1, split into even and odd parts:
//   heq+_i = w_i [ (rho - 1) + rho (9/2 (c_i.u)^2 - 3/2 u.u) ],   heq-_i = 3 w_i rho c_i.u
// Guo forcing (Guo, Zheng & Shi 2002), S_i = w_i [ 3 (c_i - u).F + 9 (c_i.u)(c_i.F) ], added as
// (1 - omega+/2) S+ + (1 - omega-/2) S-, with u = (sum c h + F/2) / rho in heq and S.
// Luo forcing (seed section 2.1): S_i = 3 w_i c_i.F (odd only), u = sum c h / rho.
#include <utility>

#include "lattice/d3q19.hpp"
#include "lattice/params.hpp"

namespace rbcx::lattice {

template <class T>
struct Rates {
  T omega_plus;   // 1 / tau
  T omega_minus;  // 1 / tau-  (= omega_plus for BGK)
  T src_plus;     // Guo: 1 - omega+/2; Luo: 0 (no even source)
  T src_minus;    // Guo: 1 - omega-/2; Luo: 1
  T half_omega_plus;
  T half_omega_minus;
};

template <class T>
Rates<T> make_rates(const Params& p) {
  const double op = 1.0 / p.tau, om = 1.0 / tau_minus(p);
  const bool guo = p.forcing == Forcing::guo;
  return {T(op), T(om), T(guo ? 1.0 - 0.5 * op : 0.0), T(guo ? 1.0 - 0.5 * om : 1.0), T(0.5 * op), T(0.5 * om)};
}

namespace detail {
// +v or -v for a lattice velocity component of +1 / -1.
template <int A, class T>
[[gnu::always_inline]] inline T signed_term(T v) {
  if constexpr (A > 0) return v;
  else return -v;
}

// c_I . (x, y, z) with the zero components left out: x * 0 cannot be folded away in IEEE
// arithmetic, so spelling out the non-zero terms saves a third of the collision's flops.
template <int I, class T>
[[gnu::always_inline]] inline T cdot(T x, T y, T z) {
  constexpr int a = d3q19::c[I][0], b = d3q19::c[I][1], d = d3q19::c[I][2];
  if constexpr (a != 0 && b != 0) return signed_term<a>(x) + signed_term<b>(y);
  else if constexpr (a != 0 && d != 0) return signed_term<a>(x) + signed_term<d>(z);
  else if constexpr (b != 0 && d != 0) return signed_term<b>(y) + signed_term<d>(z);
  else if constexpr (a != 0) return signed_term<a>(x);
  else if constexpr (b != 0) return signed_term<b>(y);
  else return signed_term<d>(z);
}

// Adds c_I,axis * v to acc when that component is non-zero.
template <int I, int Axis, class T>
[[gnu::always_inline]] inline void add_component(T& acc, T v) {
  constexpr int a = d3q19::c[I][Axis];
  if constexpr (a > 0) acc += v;
  else if constexpr (a < 0) acc -= v;
}

// Per-cell factors of one weight class (w = 1/18 or 1/36), hoisted out of the pair loop. With
// the Guo source folded into the equilibrium's terms, a pair (i, j = opposite i) needs
//   omega+ (heq+ - h+) + S+ = k0 + (c_i.u)(c_i.a) - (omega+/2)(h_i + h_j)
//   omega- (heq- - h-) + S- = c_i.v              - (omega-/2)(h_i - h_j)
// where, from heq+ = W [drho + rho (9/2 (c.u)^2 - 3/2 u.u)], heq- = 3 W rho c.u and the Guo
// terms S+ = src+ W [9 (c.u)(c.F) - 3 u.F], S- = src- 3 W c.F (this file's header):
//   k0 = omega+ W (drho - rho 3/2 u.u) - src+ 3 W u.F,  a = 9/2 omega+ W rho u + 9 src+ W F,
//   v = 3 omega- W rho u + 3 src- W F.
// A dot product with a lattice vector is additions only, so a pair costs about 12 flops with
// or without force.
// Without force a = ea u and v = ov u, and the pair uses the two slopes instead.
template <class T>
struct ClassFactors {
  T k0, ea, ov, ax, ay, az, vx, vy, vz;
};

template <class T, bool HasForce>
[[gnu::always_inline]] inline ClassFactors<T> class_factors(double wc, T drho, T rho, T ux, T uy, T uz, T usq,
                                                            T fx, T fy, T fz, T uF, const Rates<T>& r) {
  const T W = T(wc);
  const T ea = r.omega_plus * T(4.5 * wc) * rho;  // slope of (c.u)^2
  const T ov = r.omega_minus * T(3 * wc) * rho;
  ClassFactors<T> k{r.omega_plus * W * (drho - rho * usq), ea, ov, T(0), T(0), T(0), T(0), T(0), T(0)};
  if constexpr (HasForce) {
    const T sa = r.src_plus * T(9 * wc), sv = r.src_minus * T(3 * wc);
    k.k0 = k.k0 - r.src_plus * T(3 * wc) * uF;
    k.ax = ea * ux + sa * fx;
    k.ay = ea * uy + sa * fy;
    k.az = ea * uz + sa * fz;
    k.vx = ov * ux + sv * fx;
    k.vy = ov * uy + sv * fy;
    k.vz = ov * uz + sv * fz;
  }
  return k;
}

// Relaxation of the pair (I, I+1) = (2K+1, 2K+2).
template <int K, bool HasForce, class T>
[[gnu::always_inline]] inline void relax_pair(T* h, T ux, T uy, T uz, const ClassFactors<T>& k, const Rates<T>& r) {
  constexpr int i = 2 * K + 1, j = i + 1;
  const T cu = cdot<i>(ux, uy, uz);
  T dp, dm;
  if constexpr (HasForce) {
    dp = k.k0 + cu * cdot<i>(k.ax, k.ay, k.az) - r.half_omega_plus * (h[i] + h[j]);
    dm = cdot<i>(k.vx, k.vy, k.vz) - r.half_omega_minus * (h[i] - h[j]);
  } else {
    dp = k.k0 + k.ea * cu * cu - r.half_omega_plus * (h[i] + h[j]);
    dm = k.ov * cu - r.half_omega_minus * (h[i] - h[j]);
  }
  h[i] = h[i] + (dp + dm);
  h[j] = h[j] + (dp - dm);
}

// Pairs 0-2 are the axis directions (w = 1/18), pairs 3-8 the diagonals (w = 1/36).
template <bool Axis, int K, bool HasForce, class T>
[[gnu::always_inline]] inline void relax_pair_of_class(T* h, T ux, T uy, T uz, const ClassFactors<T>& k,
                                                       const Rates<T>& r) {
  if constexpr ((K < 3) == Axis) relax_pair<K, HasForce, T>(h, ux, uy, uz, k, r);
}

// The velocity a collision used: the Guo velocity (sum c h + F/2) / rho, or sum c h / rho (Luo);
// the immersed boundary interpolates it (reference notes 6.6), so the sweep can hand it out.
template <class T>
struct CellVelocity {
  T x, y, z;
};

template <class T, Forcing Fm, bool HasForce, int... K>
[[gnu::always_inline]] inline CellVelocity<T> collide_impl(T* h, T fx, T fy, T fz, const Rates<T>& r,
                                                std::integer_sequence<int, K...>) {
  // Moments from pair sums and differences: c_j = -c_i within a pair.
  T drho = h[0];
  T jx = T(0), jy = T(0), jz = T(0);
  (
      [&] {
        constexpr int i = 2 * K + 1;
        drho += h[i] + h[i + 1];
        const T m = h[i] - h[i + 1];
        add_component<i, 0>(jx, m);
        add_component<i, 1>(jy, m);
        add_component<i, 2>(jz, m);
      }(),
      ...);
  const T rho = T(1) + drho;
  const T inv_rho = T(1) / rho;
  T ux = jx * inv_rho, uy = jy * inv_rho, uz = jz * inv_rho;
  if constexpr (HasForce && Fm == Forcing::guo) {
    ux += T(0.5) * fx * inv_rho;
    uy += T(0.5) * fy * inv_rho;
    uz += T(0.5) * fz * inv_rho;
  }
  const T usq = T(1.5) * (ux * ux + uy * uy + uz * uz);
  T uF = T(0);
  if constexpr (HasForce) uF = ux * fx + uy * fy + uz * fz;

  // Rest population: even only.
  {
    const T heq = T(d3q19::w[0]) * (drho - rho * usq);
    T d = -r.omega_plus * (h[0] - heq);
    if constexpr (HasForce && Fm == Forcing::guo) d -= r.src_plus * T(3.0 * d3q19::w[0]) * uF;
    h[0] += d;
  }
  // One class's factors at a time: fewer vectors live at once.
  const ClassFactors<T> axis = class_factors<T, HasForce>(d3q19::w[1], drho, rho, ux, uy, uz, usq, fx, fy, fz, uF, r);
  (relax_pair_of_class<true, K, HasForce, T>(h, ux, uy, uz, axis, r), ...);
  const ClassFactors<T> diag = class_factors<T, HasForce>(d3q19::w[7], drho, rho, ux, uy, uz, usq, fx, fy, fz, uF, r);
  (relax_pair_of_class<false, K, HasForce, T>(h, ux, uy, uz, diag, r), ...);
  return {ux, uy, uz};
}
}  // namespace detail

// Relaxes the 19 shifted populations of one cell in place; (fx, fy, fz) is the body-force
// density at the cell (ignored unless HasForce). Returns the velocity of the pre-collision state.
template <class T, Forcing Fm, bool HasForce>
[[gnu::always_inline]] inline detail::CellVelocity<T> collide(T* h, T fx, T fy, T fz, const Rates<T>& r) {
  return detail::collide_impl<T, Fm, HasForce>(h, fx, fy, fz, r, std::make_integer_sequence<int, 9>{});
}

}  // namespace rbcx::lattice
