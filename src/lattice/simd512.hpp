#pragma once
// A 512-bit vector of doubles or floats that the one-cell collision (collide.hpp) accepts as its
// number type: the same template then relaxes 8 (double) or 16 (float) cells at once, and the
// odd AA step can feed it populations shifted by one cell along x without a misaligned load
// (see sweep_kernel.cpp). Only included where the compiler targets AVX-512.
#include <immintrin.h>

#include <cstdint>

namespace rbcx::lattice::simd {

template <class T>
struct Vec;

template <>
struct Vec<double> {
  static constexpr int lanes = 8;
  using mask = __mmask8;
  __m512d v;
  Vec() = default;
  Vec(__m512d x) : v(x) {}                    // NOLINT: implicit on purpose
  Vec(double s) : v(_mm512_set1_pd(s)) {}     // NOLINT: scalars broadcast, as T(1) in collide
  static Vec load(const double* p) { return _mm512_load_pd(p); }
  static Vec loadu(const double* p) { return _mm512_loadu_pd(p); }
  static Vec loadu(mask m, const double* p) { return _mm512_maskz_loadu_pd(m, p); }
  void storeu(double* p) const { _mm512_storeu_pd(p, v); }
  void storeu(mask m, double* p) const { _mm512_mask_storeu_pd(p, m, v); }
  // The all-lanes masked form: GCC 12 warns (falsely) that the unmasked one's filler is
  // uninitialised.
  // (a, b) -> lanes 1..7 of a, then lane 0 of b: the values one cell further along x.
  static Vec next(Vec a, Vec b) {
    return _mm512_castsi512_pd(_mm512_maskz_alignr_epi64(0xFF, _mm512_castpd_si512(b.v), _mm512_castpd_si512(a.v), 1));
  }
  // (a, b) -> lane 7 of a, then lanes 0..6 of b: the values one cell back along x.
  static Vec prev(Vec a, Vec b) {
    return _mm512_castsi512_pd(_mm512_maskz_alignr_epi64(0xFF, _mm512_castpd_si512(b.v), _mm512_castpd_si512(a.v), 7));
  }
  // Lanes of b where m is set, of a elsewhere.
  static Vec blend(mask m, Vec a, Vec b) { return _mm512_mask_blend_pd(m, a.v, b.v); }
  friend Vec operator+(Vec a, Vec b) { return _mm512_add_pd(a.v, b.v); }
  friend Vec operator-(Vec a, Vec b) { return _mm512_sub_pd(a.v, b.v); }
  friend Vec operator*(Vec a, Vec b) { return _mm512_mul_pd(a.v, b.v); }
  friend Vec operator/(Vec a, Vec b) { return _mm512_div_pd(a.v, b.v); }
  friend Vec operator-(Vec a) { return _mm512_sub_pd(_mm512_setzero_pd(), a.v); }
};

template <>
struct Vec<float> {
  static constexpr int lanes = 16;
  using mask = __mmask16;
  __m512 v;
  Vec() = default;
  Vec(__m512 x) : v(x) {}                  // NOLINT
  Vec(float s) : v(_mm512_set1_ps(s)) {}   // NOLINT
  static Vec load(const float* p) { return _mm512_load_ps(p); }
  static Vec loadu(const float* p) { return _mm512_loadu_ps(p); }
  static Vec loadu(mask m, const float* p) { return _mm512_maskz_loadu_ps(m, p); }
  void storeu(float* p) const { _mm512_storeu_ps(p, v); }
  void storeu(mask m, float* p) const { _mm512_mask_storeu_ps(p, m, v); }
  static Vec next(Vec a, Vec b) {
    return _mm512_castsi512_ps(_mm512_maskz_alignr_epi32(0xFFFF, _mm512_castps_si512(b.v), _mm512_castps_si512(a.v), 1));
  }
  static Vec prev(Vec a, Vec b) {
    return _mm512_castsi512_ps(_mm512_maskz_alignr_epi32(0xFFFF, _mm512_castps_si512(b.v), _mm512_castps_si512(a.v), 15));
  }
  static Vec blend(mask m, Vec a, Vec b) { return _mm512_mask_blend_ps(m, a.v, b.v); }
  friend Vec operator+(Vec a, Vec b) { return _mm512_add_ps(a.v, b.v); }
  friend Vec operator-(Vec a, Vec b) { return _mm512_sub_ps(a.v, b.v); }
  friend Vec operator*(Vec a, Vec b) { return _mm512_mul_ps(a.v, b.v); }
  friend Vec operator/(Vec a, Vec b) { return _mm512_div_ps(a.v, b.v); }
  friend Vec operator-(Vec a) { return _mm512_sub_ps(_mm512_setzero_ps(), a.v); }
};

template <class T>
inline Vec<T>& operator+=(Vec<T>& a, Vec<T> b) { return a = a + b; }
template <class T>
inline Vec<T>& operator-=(Vec<T>& a, Vec<T> b) { return a = a - b; }

// The first n lanes.
template <class T>
inline typename Vec<T>::mask first_lanes(int n) {
  return static_cast<typename Vec<T>::mask>((std::uint32_t(1) << n) - 1u);
}

// Lane k alone.
template <class T>
inline typename Vec<T>::mask lane(int k) {
  return static_cast<typename Vec<T>::mask>(std::uint32_t(1) << k);
}

}  // namespace rbcx::lattice::simd
