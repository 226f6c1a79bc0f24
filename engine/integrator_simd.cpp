// The start of a step (kick_drift_pack, integrator.hpp) in vectors, compiled per SIMD target by Highway.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "engine/integrator_simd.cpp"
#include <hwy/foreach_target.h>  // must precede highway.h

#include "engine/integrator.hpp"
#include "engine/lane_list.hpp"
#include "engine/simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace gd {
namespace HWY_NAMESPACE {
namespace {

using namespace simd;

// The half kick (kick.inl) then drift of the grains [i, i + lanes of dd), as integrator.cpp's loops
// (with sleeping grains, the new velocities times `mobile`: 1 leaves an awake grain's bits as they are); without
// Kick, the drift alone (the force kernel kicked them: SimdForces::evaluate's kick_next).
template <class V>
struct Drifted {
  V x, y, vx, vy, omega, d2;  // d2: squared displacement from (x0, y0)
};
template <bool Sleeping, bool Kick, class DD>
HWY_INLINE Drifted<hn::Vec<DD>> kick_drift(DD dd, Particles& p, double dt, double g, const double* x0,
                                           const double* y0, const double* mobile, std::size_t i) {
  const auto h = hn::Set(dd, 0.5 * dt), step = hn::Set(dd, dt), gravity = hn::Set(dd, g);
  const auto load = [&](const AlignedVector<double>& field) { return hn::LoadU(dd, field.data() + i); };
  Kicked<hn::Vec<DD>> v{load(p.vx), load(p.vy), load(p.omega)};
  if constexpr (Kick) {
    v = half_kicked(v.vx, v.vy, v.omega, load(p.fx), load(p.fy), load(p.torque), load(p.inv_mass), load(p.inv_inertia),
                    h, gravity);
    if constexpr (Sleeping) {
      const auto m = hn::LoadU(dd, mobile + i);
      v.vx = m * v.vx, v.vy = m * v.vy, v.omega = m * v.omega;
    }
  }
  const auto [vx, vy, w] = v;
  const auto x = hn::LoadU(dd, p.x.data() + i) + step * vx, y = hn::LoadU(dd, p.y.data() + i) + step * vy;
  if constexpr (Kick) {
    hn::StoreU(vx, dd, p.vx.data() + i);
    hn::StoreU(vy, dd, p.vy.data() + i);
    hn::StoreU(w, dd, p.omega.data() + i);
  }
  hn::StoreU(x, dd, p.x.data() + i);
  hn::StoreU(y, dd, p.y.data() + i);
  const auto dx = x - hn::LoadU(dd, x0 + i), dy = y - hn::LoadU(dd, y0 + i);
  return {x, y, vx, vy, w, dx * dx + dy * dy};
}

// Blocks of LaneList::lanes grains without an awake grain are skipped (nothing in them moves; their records
// stand); every vector lies in one block.
template <bool Sleeping, bool Kick = true>
Motion kick_drift_pack_blocks(Particles& p, double dt, double g, const double* x0, const double* y0,
                              GrainRecord* records, std::size_t begin, std::size_t end, const double* mobile,
                              const std::uint8_t* awake_blocks, const FloatRecordsOut& floats) {
  const D d;
  V max_d2 = zero(), sum_d2 = zero();
  std::size_t i = begin;
  for (; i + lanes <= end; i += lanes) {
    if (Sleeping && !awake_blocks[i / LaneList::lanes]) continue;
    const Drifted<V> m = kick_drift<Sleeping, Kick>(d, p, dt, g, x0, y0, mobile, i);
    max_d2 = hn::Max(max_d2, m.d2);
    sum_d2 = sum_d2 + m.d2;
    // The drift alone leaves the records' constant fields as they stand (two arrays fewer to read).
    constexpr Fields written = Kick ? Fields::All : Fields::Moving;
    const V radius = hn::LoadU(d, p.radius.data() + i);
    const V inv_mass = Kick ? hn::LoadU(d, p.inv_mass.data() + i) : zero();
    const V inv_rim = Kick ? inv_rim_inertia(radius, hn::LoadU(d, p.inv_inertia.data() + i)) : zero();
    const Records r{m.x, m.y, m.vx, m.vy, rim_speed(radius, m.omega), radius, inv_mass, inv_rim};
    if (records) store_records<written>(r, records + i);
    if (floats.records) store_float_records<written>(r, floats.corner_x + i, floats.corner_y + i, floats.records + i);
  }
  Motion m{hn::GetLane(hn::MaxOfLanes(d, max_d2)), hn::GetLane(hn::SumOfLanes(d, sum_d2)), 0.0};
  for (const hn::CappedTag<double, 1> one; i < end; ++i) {  // the last few grains, one at a time
    if (Sleeping && !awake_blocks[i / LaneList::lanes]) continue;
    const double d2 = hn::GetLane(kick_drift<Sleeping, Kick>(one, p, dt, g, x0, y0, mobile, i).d2);
    m.max_d2 = std::max(m.max_d2, d2);
    m.sum_d2 += d2;
    if (records) records[i] = record_of(p, i);
    if (floats.records) floats.records[i] = float_record_of(p, floats.corner_x, floats.corner_y, i);
  }
  return m;
}

Motion kick_drift_pack_range(Particles& p, double dt, double g, const double* x0, const double* y0,
                             GrainRecord* records, std::size_t begin, std::size_t end, const double* mobile,
                             const std::uint8_t* awake_blocks, const FloatRecordsOut& floats) {
  return mobile ? kick_drift_pack_blocks<true>(p, dt, g, x0, y0, records, begin, end, mobile, awake_blocks, floats)
                : kick_drift_pack_blocks<false>(p, dt, g, x0, y0, records, begin, end, nullptr, nullptr, floats);
}

Motion drift_pack_range(Particles& p, double dt, const double* x0, const double* y0, GrainRecord* records,
                        std::size_t begin, std::size_t end, const FloatRecordsOut& floats) {
  return kick_drift_pack_blocks<false, false>(p, dt, 0.0, x0, y0, records, begin, end, nullptr, nullptr, floats);
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace gd
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace gd {

HWY_EXPORT(kick_drift_pack_range);
HWY_EXPORT(drift_pack_range);

Motion kick_drift_pack(Particles& p, double dt, double g, const double* x0, const double* y0, GrainRecord* records,
                       std::size_t begin, std::size_t end, const double* mobile, const std::uint8_t* awake_blocks,
                       const FloatRecordsOut& floats) {
  return HWY_DYNAMIC_DISPATCH(kick_drift_pack_range)(p, dt, g, x0, y0, records, begin, end, mobile, awake_blocks,
                                                     floats);
}

Motion drift_pack(Particles& p, double dt, const double* x0, const double* y0, GrainRecord* records, std::size_t begin,
                  std::size_t end, const FloatRecordsOut& floats) {
  return HWY_DYNAMIC_DISPATCH(drift_pack_range)(p, dt, x0, y0, records, begin, end, floats);
}

}  // namespace gd
#endif
