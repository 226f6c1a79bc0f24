// The SIMD layer: the one place where the engine touches Highway. Compiled once per instruction set by
// Highway's foreach_target (hence the toggled guard instead of #pragma once); everything here lives in
// gd::HWY_NAMESPACE (gd::N_AVX3, gd::N_AVX2, ...). Its scalar twin is scalar_ops.hpp: the contact law
// (contact_law.inl) is written against the operation names both provide.
#if defined(GRAINDRAG_ENGINE_SIMD_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef GRAINDRAG_ENGINE_SIMD_INL_H_
#undef GRAINDRAG_ENGINE_SIMD_INL_H_
#else
#define GRAINDRAG_ENGINE_SIMD_INL_H_
#endif

#include <hwy/highway.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "engine/contact_law.hpp"
#include "engine/grain_record.hpp"

HWY_BEFORE_NAMESPACE();
namespace gd {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// a b + c and c - a b rounded once, as std::fma in the scalar twin: the FMA instructions where the target has
// them, std::fma lane by lane where it does not (Highway's would round twice there).
template <class VV>
HWY_INLINE VV Fma(VV a, VV b, VV c) {
#if HWY_NATIVE_FMA
  return hn::MulAdd(a, b, c);
#else
  using DD = hn::DFromV<VV>;
  using T = hn::TFromD<DD>;
  const DD d;
  HWY_ALIGN T x[hn::MaxLanes(DD())], y[hn::MaxLanes(DD())], z[hn::MaxLanes(DD())];
  hn::Store(a, d, x), hn::Store(b, d, y), hn::Store(c, d, z);
  for (std::size_t l = 0; l < hn::MaxLanes(DD()); ++l) x[l] = std::fma(x[l], y[l], z[l]);
  return hn::Load(d, x);
#endif
}
template <class VV>
HWY_INLINE VV Fnma(VV a, VV b, VV c) {
#if HWY_NATIVE_FMA
  return hn::NegMulAdd(a, b, c);
#else
  return Fma(hn::Neg(a), b, c);
#endif
}

// The evaluators, instantiated with this target's instruction set, for its vectors.
template <class R>
concept LawNumber = !std::floating_point<R>;
#include "engine/contact_law.inl"
#include "engine/kick.inl"

namespace simd {

using D = hn::ScalableTag<double>;  // a full vector of doubles: 8 lanes on AVX-512, 4 on AVX2, 2 on SSE4
using V = hn::Vec<D>;
using M = hn::Mask<D>;
inline constexpr std::size_t lanes = hn::MaxLanes(D());

inline V set(double v) { return hn::Set(D(), v); }
inline V zero() { return hn::Zero(D()); }

inline LawTerms<V> terms(const ContactLaw& law, double dt) { return make_terms<V>(law, dt, set); }

// A field of the first `count` of `lanes` consecutive grains (the other lanes read `fill`), and back.
inline V load_first(const double* p, std::size_t count, double fill) {
  HWY_ALIGN double buf[lanes];
  for (std::size_t l = 0; l < lanes; ++l) buf[l] = l < count ? p[l] : fill;
  return hn::Load(D(), buf);
}
inline V load(const double* p) { return hn::Load(D(), p); }  // aligned
inline void store(V v, double* p) { hn::Store(v, D(), p); }
inline void store_first(V v, double* p, std::size_t count) {
  HWY_ALIGN double buf[lanes];
  hn::Store(v, D(), buf);
  for (std::size_t l = 0; l < count; ++l) p[l] = buf[l];
}
inline bool any(M m) { return !hn::AllFalse(D(), m); }
// Bit l set where lane l of m is (lanes <= 8).
inline unsigned lane_bits(M m) {
  std::uint8_t bits[8] = {};
  hn::StoreMaskBits(D(), m, bits);
  return bits[0];
}

// What the law reads of `lanes` grains, one vector per field (load_records: lane l holds grain slot[l]).
struct Records {
  V x, y, vx, vy, rim_speed, radius, inv_mass, inv_rim_inertia;
};
// Which fields a store writes: all, or those that change as the grains move (x, y, vx, vy, rim_speed; the radius may be
// rewritten with its own value), the others standing as last written (Records' inv_mass, inv_rim_inertia unread).
enum class Fields { All, Moving };

// The records of grains slot[0 .. lanes): one aligned load of a pair of fields per record, and an
// in-register transpose (pairs of records interleaved), which beats eight gathers by 2x (docs/performance.md).
#if HWY_TARGET == HWY_SCALAR  // one lane: nothing to transpose
inline Records load_records(const GrainRecord* rec, const std::int32_t* slot) {
  const GrainRecord& r = rec[slot[0]];
  return {set(r.x),         set(r.y),      set(r.vx),       set(r.vy),
          set(r.rim_speed), set(r.radius), set(r.inv_mass), set(r.inv_rim_inertia)};
}
template <Fields F = Fields::All>
inline void store_records(const Records& g, GrainRecord* rec) {
  rec->x = hn::GetLane(g.x), rec->y = hn::GetLane(g.y), rec->vx = hn::GetLane(g.vx), rec->vy = hn::GetLane(g.vy);
  rec->rim_speed = hn::GetLane(g.rim_speed), rec->radius = hn::GetLane(g.radius);
  if constexpr (F == Fields::All) rec->inv_mass = hn::GetLane(g.inv_mass), rec->inv_rim_inertia = hn::GetLane(g.inv_rim_inertia);
}
#else
// Fields f, f + 1 of the records slot[0], slot[2], slot[4], ... side by side: lanes 2k, 2k + 1 hold those
// of record slot[2k].
template <class DD>
HWY_INLINE hn::Vec<DD> pairs_of_fields(DD dd, const GrainRecord* rec, const std::int32_t* slot, std::size_t f) {
  constexpr std::size_t n = hn::MaxLanes(DD());
  if constexpr (n == 2) {
    return hn::Load(dd, &rec[slot[0]].x + f);
  } else {
    const hn::Half<DD> dh;
    return hn::Combine(dd, pairs_of_fields(dh, rec, slot + n / 2, f), pairs_of_fields(dh, rec, slot, f));
  }
}
inline Records load_records(const GrainRecord* rec, const std::int32_t* slot) {
  const D d;
  V v[record_fields];
  for (std::size_t f = 0; f < record_fields; f += 2) {
    const V even = pairs_of_fields(d, rec, slot, f), odd = pairs_of_fields(d, rec, slot + 1, f);
    v[f] = hn::InterleaveLower(d, even, odd);
    v[f + 1] = hn::InterleaveUpper(d, even, odd);
  }
  return {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
}

// The inverse of load_records for consecutive records: lane r of every field goes to rec[r].
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
// AVX-512: an 8 x 8 transpose in registers (the pairs, their halves gathered, then each record's four pairs) and one
// full-line store per record, instead of 32 stores of a pair of fields (docs/performance.md, "The next half kick in
// the kernel").
template <Fields F = Fields::All>
inline void store_records(const Records& g, GrainRecord* rec) {
  const __m512d v[record_fields] = {g.x.raw, g.y.raw, g.vx.raw, g.vy.raw, g.rim_speed.raw, g.radius.raw,
                                    g.inv_mass.raw, g.inv_rim_inertia.raw};
  __m512d pair[8], half[8];  // pair[2k + odd]: fields 2k, 2k + 1 of the even (odd) records, one per 128 bits
  for (int k = 0; k < 4; ++k)
    pair[2 * k] = _mm512_unpacklo_pd(v[2 * k], v[2 * k + 1]), pair[2 * k + 1] = _mm512_unpackhi_pd(v[2 * k], v[2 * k + 1]);
  // half[4 odd + 2 k]: records 0 and 4 (even) or 1 and 5 (odd) of fields 4k .. 4k + 3; + 1: records 2 and 6 (3 and 7).
  for (int odd = 0; odd < 2; ++odd)
    for (int k = 0; k < 2; ++k) {
      half[4 * odd + 2 * k] = _mm512_shuffle_f64x2(pair[4 * k + odd], pair[4 * k + 2 + odd], 0x88);
      half[4 * odd + 2 * k + 1] = _mm512_shuffle_f64x2(pair[4 * k + odd], pair[4 * k + 2 + odd], 0xDD);
    }
  const auto put = [](GrainRecord* r, __m512d fields) {
    if constexpr (F == Fields::All)
      _mm512_store_pd(&r->x, fields);
    else
      _mm512_mask_store_pd(&r->x, 0x1F, fields);
  };
  for (int odd = 0; odd < 2; ++odd) {
    put(rec + odd, _mm512_shuffle_f64x2(half[4 * odd], half[4 * odd + 2], 0x88));
    put(rec + 4 + odd, _mm512_shuffle_f64x2(half[4 * odd], half[4 * odd + 2], 0xDD));
    put(rec + 2 + odd, _mm512_shuffle_f64x2(half[4 * odd + 1], half[4 * odd + 3], 0x88));
    put(rec + 6 + odd, _mm512_shuffle_f64x2(half[4 * odd + 1], half[4 * odd + 3], 0xDD));
  }
}
#else
// A vector of pairs of fields holds records 0, 2, 4, ... (lower interleave) or 1, 3, 5, ... (upper), one per 128 bits.
template <class DD>
HWY_INLINE void store_pairs_of_fields(DD dd, hn::Vec<DD> v, GrainRecord* rec, std::size_t f) {
  constexpr std::size_t n = hn::MaxLanes(DD());
  if constexpr (n == 2) {
    hn::Store(v, dd, &rec[0].x + f);
  } else {
    const hn::Half<DD> dh;
    store_pairs_of_fields(dh, hn::LowerHalf(dh, v), rec, f);
    store_pairs_of_fields(dh, hn::UpperHalf(dh, v), rec + n / 2, f);
  }
}
template <Fields F = Fields::All>
inline void store_records(const Records& g, GrainRecord* rec) {
  const D d;
  const V v[record_fields] = {g.x, g.y, g.vx, g.vy, g.rim_speed, g.radius, g.inv_mass, g.inv_rim_inertia};
  for (std::size_t f = 0; f < (F == Fields::All ? record_fields : 6); f += 2) {
    store_pairs_of_fields(d, hn::InterleaveLower(d, v[f], v[f + 1]), rec, f);
    store_pairs_of_fields(d, hn::InterleaveUpper(d, v[f], v[f + 1]), rec + 1, f);
  }
}
#endif
#endif

// Precision::Float: a full vector of floats holds two rows of neighbours of a part's grains (rows r and r + 1 in
// its lower and upper half), or one on a target of one lane.
using DF = hn::ScalableTag<float>;
using VF = hn::Vec<DF>;
inline constexpr std::size_t float_rows = hn::MaxLanes(DF()) / lanes;
static_assert(float_rows == 1 || float_rows == 2);

struct FloatFields {
  VF x, y, vx, vy, rim_speed, radius, inv_mass, inv_rim_inertia;
};

#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2
// The first two stages of an 8 x 8 transpose of floats: 4 x 4 transposes within each 128-bit lane, alike on 256
// and 512 bits (the last stage, across lanes, is each width's own).
HWY_INLINE __m256 unpack_lo(__m256 a, __m256 b) { return _mm256_unpacklo_ps(a, b); }
HWY_INLINE __m256 unpack_hi(__m256 a, __m256 b) { return _mm256_unpackhi_ps(a, b); }
template <int imm>
HWY_INLINE __m256 shuffle(__m256 a, __m256 b) { return _mm256_shuffle_ps(a, b, imm); }
#if HWY_TARGET <= HWY_AVX3
HWY_INLINE __m512 unpack_lo(__m512 a, __m512 b) { return _mm512_unpacklo_ps(a, b); }
HWY_INLINE __m512 unpack_hi(__m512 a, __m512 b) { return _mm512_unpackhi_ps(a, b); }
template <int imm>
HWY_INLINE __m512 shuffle(__m512 a, __m512 b) { return _mm512_shuffle_ps(a, b, imm); }
#endif
template <class R>
HWY_INLINE void transpose_4x4_lanes(const R* z, R* u) {
  R t[8];
  for (int k = 0; k < 8; k += 2) t[k] = unpack_lo(z[k], z[k + 1]), t[k + 1] = unpack_hi(z[k], z[k + 1]);
  for (int k = 0; k < 8; k += 4) {
    u[k] = shuffle<0x44>(t[k], t[k + 2]);
    u[k + 1] = shuffle<0xEE>(t[k], t[k + 2]);
    u[k + 2] = shuffle<0x44>(t[k + 1], t[k + 3]);
    u[k + 3] = shuffle<0xEE>(t[k + 1], t[k + 3]);
  }
}

// Eight rows of 8 floats to eight columns (its own inverse): records to fields and back.
struct Transposed8x8 {
  __m256 v[8];
};
HWY_INLINE Transposed8x8 transpose8x8(const __m256* z) {
  __m256 u[8];
  transpose_4x4_lanes(z, u);
  Transposed8x8 out;
  for (int k = 0; k < 4; ++k) {
    out.v[k] = _mm256_permute2f128_ps(u[k], u[k + 4], 0x20);
    out.v[k + 4] = _mm256_permute2f128_ps(u[k], u[k + 4], 0x31);
  }
  return out;
}
#endif

// The float records of grains lo[0 .. lanes) and (two rows) hi[0 .. lanes), one vector per field. Any exact
// load gives the same bits; AVX-512 takes the records as 256-bit rows and transposes them in registers.
inline FloatFields load_float_records(const FloatRecord* rec, const std::int32_t* lo, const std::int32_t* hi) {
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
  __m512 z[8];
  for (int m = 0; m < 8; ++m)
    z[m] = _mm512_insertf32x8(_mm512_castps256_ps512(_mm256_load_ps(&rec[lo[m]].x)), _mm256_load_ps(&rec[hi[m]].x), 1);
  __m512 u[8];
  transpose_4x4_lanes(z, u);
  const __m512i first = _mm512_setr_epi32(0, 1, 2, 3, 16, 17, 18, 19, 8, 9, 10, 11, 24, 25, 26, 27);
  const __m512i second = _mm512_setr_epi32(4, 5, 6, 7, 20, 21, 22, 23, 12, 13, 14, 15, 28, 29, 30, 31);
  VF f[8];
  for (int m = 0; m < 4; ++m) {
    f[m] = VF{_mm512_permutex2var_ps(u[m], first, u[m + 4])};
    f[m + 4] = VF{_mm512_permutex2var_ps(u[m], second, u[m + 4])};
  }
  return {f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7]};
#elif HWY_ARCH_X86 && HWY_TARGET == HWY_AVX2
  __m256 z[8];
  for (int m = 0; m < 8; ++m) z[m] = _mm256_load_ps(&rec[m < 4 ? lo[m] : hi[m - 4]].x);
  const Transposed8x8 f = transpose8x8(z);
  return {VF{f.v[0]}, VF{f.v[1]}, VF{f.v[2]}, VF{f.v[3]}, VF{f.v[4]}, VF{f.v[5]}, VF{f.v[6]}, VF{f.v[7]}};
#else
  constexpr std::size_t n = hn::MaxLanes(DF());
  HWY_ALIGN float buf[8][n];
  for (std::size_t l = 0; l < n; ++l) {
    const float* r = &rec[l < lanes ? lo[l] : hi[l - lanes]].x;
    for (std::size_t f = 0; f < 8; ++f) buf[f][l] = r[f];
  }
  const DF df;
  return {hn::Load(df, buf[0]), hn::Load(df, buf[1]), hn::Load(df, buf[2]), hn::Load(df, buf[3]),
          hn::Load(df, buf[4]), hn::Load(df, buf[5]), hn::Load(df, buf[6]), hn::Load(df, buf[7])};
#endif
}

// The inverse for consecutive grains: the float records of Precision::Float, positions relative to the
// corners (float_record_of's operations). AVX-512: the demoted fields transposed 8 x 8 in registers.
template <Fields F = Fields::All>
inline void store_float_records(const Records& g, const double* corner_x, const double* corner_y, FloatRecord* rec) {
  const D d;
  const hn::Rebind<float, D> df;
  const hn::Vec<decltype(df)> f[8] = {
      hn::DemoteTo(df, g.x - hn::LoadU(d, corner_x)), hn::DemoteTo(df, g.y - hn::LoadU(d, corner_y)),
      hn::DemoteTo(df, g.vx),     hn::DemoteTo(df, g.vy), hn::DemoteTo(df, g.rim_speed), hn::DemoteTo(df, g.radius),
      hn::DemoteTo(df, g.inv_mass), hn::DemoteTo(df, g.inv_rim_inertia)};
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
  const __m256 fields[8] = {f[0].raw, f[1].raw, f[2].raw, f[3].raw, f[4].raw, f[5].raw, f[6].raw, f[7].raw};
  const Transposed8x8 r = transpose8x8(fields);
  for (int k = 0; k < 8; ++k) {
    if constexpr (F == Fields::All)
      _mm256_store_ps(&rec[k].x, r.v[k]);
    else
      _mm256_mask_store_ps(&rec[k].x, 0x1F, r.v[k]);
  }
#elif HWY_ARCH_X86 && HWY_TARGET == HWY_AVX2
  // Four grains: fields 0-3 and 4-7 transposed 4 x 4 apart, then each record's halves joined.
  __m128 a0 = f[0].raw, a1 = f[1].raw, a2 = f[2].raw, a3 = f[3].raw;
  __m128 b0 = f[4].raw, b1 = f[5].raw, b2 = f[6].raw, b3 = f[7].raw;
  _MM_TRANSPOSE4_PS(a0, a1, a2, a3);
  _MM_TRANSPOSE4_PS(b0, b1, b2, b3);
  const __m128 a[4] = {a0, a1, a2, a3}, b[4] = {b0, b1, b2, b3};
  for (int k = 0; k < 4; ++k) {
    if constexpr (F == Fields::All) {
      _mm256_store_ps(&rec[k].x, _mm256_set_m128(b[k], a[k]));
    } else {  // fields 0-3, then the rim speed and the radius
      _mm_store_ps(&rec[k].x, a[k]);
      _mm_storel_pi(reinterpret_cast<__m64*>(&rec[k].rim_speed), b[k]);
    }
  }
#else
  HWY_ALIGN float buf[8][lanes];
  for (std::size_t k = 0; k < 8; ++k) hn::Store(f[k], df, buf[k]);
  for (std::size_t l = 0; l < lanes; ++l) {
    float* r = &rec[l].x;
    for (std::size_t k = 0; k < (F == Fields::All ? 8 : 6); ++k) r[k] = buf[k][l];
  }
#endif
}

// table[code] (16 entries) for the codes lo[0 .. lanes) and (two rows) hi[0 .. lanes): the pairs' cell offsets.
inline VF offsets(const float* table, const std::uint8_t* lo, const std::uint8_t* hi) {
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
  const __m128i codes = _mm_unpacklo_epi64(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(lo)),
                                           _mm_loadl_epi64(reinterpret_cast<const __m128i*>(hi)));
  return VF{_mm512_permutexvar_ps(_mm512_cvtepu8_epi32(codes), _mm512_loadu_ps(table))};
#elif HWY_ARCH_X86 && HWY_TARGET == HWY_AVX2
  // The permute reaches 8 entries; code 8 (the last) is blended in.
  std::int32_t l4, h4;
  std::memcpy(&l4, lo, 4), std::memcpy(&h4, hi, 4);
  const __m256i codes = _mm256_cvtepu8_epi32(_mm_setr_epi32(l4, h4, 0, 0));
  const __m256 low = _mm256_permutevar8x32_ps(_mm256_loadu_ps(table), codes);
  const __m256 last = _mm256_castsi256_ps(_mm256_cmpeq_epi32(codes, _mm256_set1_epi32(8)));
  return VF{_mm256_blendv_ps(low, _mm256_set1_ps(table[8]), last)};
#else
  constexpr std::size_t n = hn::MaxLanes(DF());
  HWY_ALIGN float buf[n];
  for (std::size_t l = 0; l < n; ++l) buf[l] = table[l < lanes ? lo[l] : hi[l - lanes]];
  return hn::Load(DF(), buf);
#endif
}

}  // namespace simd
}  // namespace HWY_NAMESPACE
}  // namespace gd
HWY_AFTER_NAMESPACE();

#endif  // GRAINDRAG_ENGINE_SIMD_INL_H_
