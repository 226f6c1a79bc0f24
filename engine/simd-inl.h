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

#include <cstdint>

#include "engine/contact_law.hpp"
#include "engine/grain_record.hpp"

HWY_BEFORE_NAMESPACE();
namespace gd {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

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
  V x, y, vx, vy, omega, radius, inv_mass, inv_inertia;
};

// The records of grains slot[0 .. lanes): one aligned load of a pair of fields per record, and an
// in-register transpose (pairs of records interleaved), which beats eight gathers by 2x (docs/performance.md).
#if HWY_TARGET == HWY_SCALAR  // one lane: nothing to transpose
inline Records load_records(const GrainRecord* rec, const std::int32_t* slot) {
  const GrainRecord& r = rec[slot[0]];
  return {set(r.x), set(r.y), set(r.vx), set(r.vy), set(r.omega), set(r.radius), set(r.inv_mass), set(r.inv_inertia)};
}
inline void store_records(const Records& g, GrainRecord* rec) {
  *rec = {hn::GetLane(g.x),     hn::GetLane(g.y),      hn::GetLane(g.vx),       hn::GetLane(g.vy),
          hn::GetLane(g.omega), hn::GetLane(g.radius), hn::GetLane(g.inv_mass), hn::GetLane(g.inv_inertia)};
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

// The inverse of load_records for consecutive records: lane r of every field goes to rec[r]. A vector of
// pairs of fields holds records 0, 2, 4, ... (lower interleave) or 1, 3, 5, ... (upper), one per 128 bits.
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
inline void store_records(const Records& g, GrainRecord* rec) {
  const D d;
  const V v[record_fields] = {g.x, g.y, g.vx, g.vy, g.omega, g.radius, g.inv_mass, g.inv_inertia};
  for (std::size_t f = 0; f < record_fields; f += 2) {
    store_pairs_of_fields(d, hn::InterleaveLower(d, v[f], v[f + 1]), rec, f);
    store_pairs_of_fields(d, hn::InterleaveUpper(d, v[f], v[f + 1]), rec + 1, f);
  }
}
#endif

}  // namespace simd
}  // namespace HWY_NAMESPACE
}  // namespace gd
HWY_AFTER_NAMESPACE();

#endif  // GRAINDRAG_ENGINE_SIMD_INL_H_
