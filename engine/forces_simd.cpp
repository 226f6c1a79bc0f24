// The SIMD force kernel, compiled once per target by Highway (foreach_target re-includes this file).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "engine/forces_simd.cpp"
#include <hwy/foreach_target.h>  // must precede highway.h

#include <algorithm>
#include <stdexcept>

#include "engine/forces_simd.hpp"
#include "engine/integrator.hpp"
#include "engine/simd-inl.h"

#ifndef GRAINDRAG_FORCES_SIMD_SHARED_
#define GRAINDRAG_FORCES_SIMD_SHARED_
namespace gd {
namespace {
// What one task of the kernel hands back: its worst overlaps, pairs and walls apart, so that they can be
// combined in the reference's order (all pairs, then all walls).
struct Worst {
  double overlap = 0.0;
  std::uint32_t slot = 0;
  void note(double o, std::uint32_t s) {
    if (o > overlap) overlap = o, slot = s;
  }
};
struct TaskWorst {
  Worst pairs, walls;
};
struct KernelArgs {
  const ForceSetup* setup;
  Particles* p;
  const GrainRecord* records;
  const LaneList* lanes;
  WallForces* walls;
  const std::uint8_t* intruder_block;
  const std::uint8_t* near_walls;    // per block, bit w: a grain of it may touch wall w (SimdForces::find_near_walls)
  const SimdForces::HalfKick* kick;  // nullptr: forces only
  const double* mobile;              // sleeping grains: 0 keeps a sleeper still at the kick; nullptr: none sleep
  const std::uint8_t* active;        // sleeping grains: per block, evaluate it; nullptr: every block
  const FloatRecord* float_records;  // Precision::Float: the records in float, and per lane entry its cell offset
  const std::uint8_t* codes;
  FloatFrame frame;
  bool kick_next;  // and the next step's half kick (SimdForces::evaluate)
};
}  // namespace
}  // namespace gd
#endif

HWY_BEFORE_NAMESPACE();
namespace gd {
namespace HWY_NAMESPACE {
namespace {

using namespace simd;

// The constants of one evaluation, broadcast once (the float ones for Precision::Float).
struct Broadcast {
  LawTerms<V> k;
  V mu_pp, mu_pw, width, two, half_dt, g;
  LawTerms<VF> k_float;
  VF mu_pp_float;
  float offset_x[16], offset_y[16];  // by cell-offset code (FloatFrame: 0 .. 8 used)
};

// Grains i against their neighbours j, lane by lane: the force on i and r / (sum of radii), the law's own
// ratio (the same operations on the same operands: the compiler computes it once).
struct PairForce {
  BodyForce<V> force;
  V closeness;
};
template <FrictionModel FM>
HWY_INLINE PairForce pair_force(const LawTerms<V>& k, V mu, const Records& i, const Records& j) {
  const V dx = i.x - j.x, dy = i.y - j.y;
  return {grain_grain<FM>(k, mu, dx, dy, i.vx - j.vx, i.vy - j.vy, i.radius, j.radius, i.rim_speed, j.rim_speed,
                          i.inv_mass, j.inv_mass, i.inv_rim_inertia, j.inv_rim_inertia),
          closeness(dx, dy, i.radius, j.radius)};
}

// A grain's sums over its neighbours, in list order, as the reference adds them, and its closest pair's
// r / (sum of radii) (worst_pair_overlap makes the overlap of it).
struct Sums {
  V fx, fy, torque, closest;
  void add(V f_x, V f_y, V tau, V closeness) {
    fx = fx + f_x;
    fy = fy + f_y;
    torque = torque + tau;
    closest = Min(closest, closeness);
  }
};

// The grain-grain sums of the part's grains i, in list order.
template <FrictionModel FM>
HWY_INLINE Sums double_pairs(const KernelArgs& a, const Broadcast& c, const Records& i, std::size_t b, std::size_t part) {
  Sums s{zero(), zero(), zero(), c.k.one};
  const std::int32_t* slot = a.lanes->row(b) + part * lanes;
  const std::uint32_t rows = a.lanes->rows(b);
  for (std::uint32_t row = 0; row < rows; ++row, slot += LaneList::lanes) {
    const PairForce f = pair_force<FM>(c.k, c.mu_pp, i, load_records(a.records, slot));
    s.add(f.force.fx, f.force.fy, f.force.torque, f.closeness);
  }
  return s;
}

// A grain's float sums of its even and its odd rows, added, in double: with two rows per vector, the halves of
// `even` (`odd` is zero); with one (a target of one lane), the two vectors.
#if HWY_TARGET == HWY_SCALAR
HWY_INLINE V even_plus_odd(VF even, VF odd) { return hn::PromoteTo(D(), even + odd); }
HWY_INLINE V smallest_of_rows(VF v) { return hn::PromoteTo(D(), v); }
#else
HWY_INLINE V even_plus_odd(VF even, VF) {
  const hn::Half<DF> dh;
  return hn::PromoteTo(D(), hn::LowerHalf(dh, even) + hn::UpperHalf(dh, even));
}
HWY_INLINE V smallest_of_rows(VF v) {
  const hn::Half<DF> dh;
  return hn::PromoteTo(D(), Min(hn::LowerHalf(dh, v), hn::UpperHalf(dh, v)));
}
#endif

// The same in float (grain_grain_float in forces_reference.cpp): two rows per vector, each grain's even and odd
// rows summed apart and then added, the positions relative to the grains' cells.
template <FrictionModel FM>
HWY_INLINE Sums float_pairs(const KernelArgs& a, const Broadcast& c, std::size_t b, std::size_t part, std::size_t base,
                            std::size_t count) {
  const DF df;
  const auto n = static_cast<std::int32_t>(a.p->size());
  HWY_ALIGN std::int32_t own[lanes], pad_slot[lanes];
  std::uint8_t pad_code[lanes];
  for (std::size_t l = 0; l < lanes; ++l)
    own[l] = l < count ? static_cast<std::int32_t>(base + l) : n + 1, pad_slot[l] = n, pad_code[l] = FloatFrame::code(0, 0);
  const FloatFields i = load_float_records(a.float_records, own, own);
  VF sx[2] = {hn::Zero(df), hn::Zero(df)}, sy[2] = {sx[0], sx[0]}, st[2] = {sx[0], sx[0]}, closest = c.k_float.one;
  const std::int32_t* slot = a.lanes->row(b) + part * lanes;
  const std::uint8_t* code = a.codes + (slot - a.lanes->table());
  const std::uint32_t rows = a.lanes->rows(b);
  for (std::uint32_t row = 0; row < rows; row += float_rows) {
    const bool second = float_rows == 2 && row + 1 < rows;
    const std::int32_t* hi = second ? slot + LaneList::lanes : pad_slot;
    const std::uint8_t* hi_code = second ? code + LaneList::lanes : pad_code;
    const FloatFields j = load_float_records(a.float_records, slot, hi);
    const VF dx = (i.x - j.x) + offsets(c.offset_x, code, hi_code);
    const VF dy = (i.y - j.y) + offsets(c.offset_y, code, hi_code);
    const BodyForce<VF> f = grain_grain<FM>(c.k_float, c.mu_pp_float, dx, dy, i.vx - j.vx, i.vy - j.vy, i.radius, j.radius,
                                            i.rim_speed, j.rim_speed, i.inv_mass, j.inv_mass, i.inv_rim_inertia,
                                            j.inv_rim_inertia);
    const std::size_t parity = float_rows == 2 ? 0 : row % 2;
    sx[parity] = sx[parity] + f.fx;
    sy[parity] = sy[parity] + f.fy;
    st[parity] = st[parity] + f.torque;
    closest = Min(closest, closeness(dx, dy, i.radius, j.radius));
    slot += float_rows * LaneList::lanes;
    code += float_rows * LaneList::lanes;
  }
  return {even_plus_odd(sx[0], sx[1]), even_plus_odd(sy[0], sy[1]), even_plus_odd(st[0], st[1]), smallest_of_rows(closest)};
}

// Grains [base, base + lanes) of block b (part `part` of it): their grain-grain sums, in list order, then
// the walls, in wall order; exactly the reference's operations, lane by lane.
template <Precision P, FrictionModel FM>
void grains_in_lanes(const KernelArgs& a, const Broadcast& c, std::size_t b, std::size_t part, TaskWorst& worst) {
  Particles& p = *a.p;
  const std::size_t base = b * LaneList::lanes + part * lanes;
  if (base >= p.size()) return;
  const std::size_t count = std::min(lanes, p.size() - base);
  // The grains' own state, straight from the arrays (they are consecutive, and their records are made from them
  // with the same operations); in the last, partly filled vector, lanes past the last grain hold a unit disk of unit
  // mass at the origin, never stored (with the padding's immovable neighbours a massless lane would make the slip
  // cap 0/0). The walls and the kick read omega and I themselves.
  auto field = [&](const double* f, double fill) {
    return count == lanes ? load(f + base) : load_first(f + base, count, fill);
  };
  const V radius = field(p.radius.data(), 1.0), omega = field(p.omega.data(), 0.0);
  const V inv_inertia = field(p.inv_inertia.data(), 0.0);
  const Records i{field(p.x.data(), 0.0),  field(p.y.data(), 0.0),         field(p.vx.data(), 0.0),
                  field(p.vy.data(), 0.0), rim_speed(radius, omega),       radius,
                  field(p.inv_mass.data(), 1.0), inv_rim_inertia(radius, inv_inertia)};

  const Sums s = [&] {
    if constexpr (P == Precision::Float)
      return float_pairs<FM>(a, c, b, part, base, count);
    else
      return double_pairs<FM>(a, c, i, b, part);
  }();
  V fx = s.fx, fy = s.fy, tau = s.torque, pair_worst = c.k.one - s.closest;  // worst_pair_overlap, lane by lane

  // Only lanes that touch a wall change (the others add +-0), so a block far from the walls skips them.
  // Each wall's force is kept per lane for the walls' loads, which are summed later in slot order.
  const M valid = hn::FirstN(D(), count);
  V wall_worst = zero();
  for (const Wall w : walls) {
    const auto wi = static_cast<std::size_t>(w);
    if (!(a.near_walls[b] >> wi & 1u)) continue;  // out of its reach until the next build
    const WallGap<V> g = wall_gap(w, i.x, i.y, c.width);
    const M touching = hn::And(g.dist < i.radius, valid);
    if (!any(touching)) continue;
    const BodyForce<V> f =
        grain_surface<FM>(c.k, c.mu_pw, set(g.nx), set(g.ny), g.dist, i.radius, i.vx, i.vy, i.radius, omega,
                          i.inv_mass, inv_inertia);
    fx = fx + f.fx;
    fy = fy + f.fy;
    tau = tau + f.torque;
    wall_worst = Max(wall_worst, IfThenElseZero(touching, (i.radius - g.dist) / (c.two * i.radius)));
    a.walls->touching[b * walls.size() + wi] |= static_cast<std::uint8_t>(lane_bits(touching) << (part * lanes));
    store(f.fx, a.walls->fx[wi].data() + base);
    store(f.fy, a.walls->fy[wi].data() + base);
  }

  auto put = [&](V v, AlignedVector<double>& f) {
    count == lanes ? store(v, f.data() + base) : store_first(v, f.data() + base, count);
  };
  // The end of the step, the half kick (kick.inl), unless the intruder's forces are still to come for these
  // grains: the blocks of its candidates are kicked after them (SimdForces::evaluate). With the next step's half
  // kick too, nothing reads the forces before the next evaluation overwrites them: they are not stored.
  const bool kicked = a.kick && !a.intruder_block[b];
  if (!(kicked && a.kick_next)) put(fx, p.fx), put(fy, p.fy), put(tau, p.torque);
  if (kicked) {
    auto [vx, vy, w] = half_kicked(i.vx, i.vy, omega, fx, fy, tau, i.inv_mass, inv_inertia, c.half_dt, c.g);
    if (a.mobile) {
      const V m = field(a.mobile, 0.0);
      vx = m * vx, vy = m * vy, w = m * w;
    }
    if (a.kick_next) {  // kick_drift_pack's half kick, on the same values: the same bits
      const Kicked<V> next = half_kicked(vx, vy, w, fx, fy, tau, i.inv_mass, inv_inertia, c.half_dt, c.g);
      vx = next.vx, vy = next.vy, w = next.omega;
    }
    put(vx, p.vx), put(vy, p.vy), put(w, p.omega);
  }
  // Lane by lane only when a lane beats the worst so far (rarely, once the task's first blocks are done); the
  // lanes past the last grain never do (no pair, no wall).
  if (!any(hn::Or(pair_worst > set(worst.pairs.overlap), wall_worst > set(worst.walls.overlap)))) return;
  HWY_ALIGN double pw[lanes], ww[lanes];
  store(pair_worst, pw);
  store(wall_worst, ww);
  for (std::size_t l = 0; l < count; ++l) {
    worst.pairs.note(pw[l], static_cast<std::uint32_t>(base + l));
    worst.walls.note(ww[l], static_cast<std::uint32_t>(base + l));
  }
}

void evaluate_blocks(const KernelArgs& a, std::size_t b0, std::size_t b1, TaskWorst& worst) {
  const ForceSetup& s = *a.setup;
  const DF df;
  Broadcast c{terms(s.law, s.dt),
              set(s.law.mu_pp),
              set(s.law.mu_pw),
              set(s.box.width),
              set(2.0),
              set(a.kick ? 0.5 * a.kick->dt : 0.0),
              set(a.kick ? a.kick->g : 0.0),
              make_terms<VF>(s.law, s.dt, [&](double v) { return hn::Set(df, static_cast<float>(v)); }),
              hn::Set(df, static_cast<float>(s.law.mu_pp)),
              {},
              {}};
  for (std::uint8_t code = 0; code < 9; ++code)
    c.offset_x[code] = a.frame.offset_x(code), c.offset_y[code] = a.frame.offset_y(code);
  auto blocks = [&](auto precision, auto fm) {
    for (std::size_t b = b0; b < b1; ++b) {
      // A block of sleepers with sleeping neighbours is skipped: its forces, and its walls' share of the loads,
      // stand as last evaluated (nothing around it has moved).
      if (a.active && !a.active[b]) continue;
      std::fill_n(a.walls->touching.begin() + b * walls.size(), walls.size(), 0);
      for (std::size_t part = 0; part < LaneList::lanes / lanes; ++part)
        grains_in_lanes<precision.value, fm.value>(a, c, b, part, worst);
    }
  };
  with_friction(s.law.friction, [&](auto fm) {
    if (s.law.precision == Precision::Float)
      blocks(std::integral_constant<Precision, Precision::Float>{}, fm);
    else
      blocks(std::integral_constant<Precision, Precision::Double>{}, fm);
  });
}

const char* target_name() { return hwy::TargetName(HWY_TARGET); }

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace gd
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace gd {

HWY_EXPORT(evaluate_blocks);
HWY_EXPORT(target_name);

void SimdForces::rebuild(const Particles& p, const NeighbourList& nl, Executor& exec, Precision precision,
                         bool records_current) {
  const auto n = static_cast<std::uint32_t>(p.size());
  lanes_.build(nl, n, exec);
  if (precision == Precision::Double && !(records_current && records_.size() == n + 1))
    pack_records(p, records_, exec);
  if (precision == Precision::Float) {  // each lane entry's cell offset (FloatFrame::code; the padding's: none)
    find_corners(nl.cells(), n, corners_, exec);
    const int* key = corners_.key.data();
    // Only the blocks the lanes wrote, if the other blocks have their codes from the last build: their lists, and so
    // their grains' and neighbours' cells, are as they were.
    const bool every = codes_.empty();
    codes_.resize(lanes_.stored_slots());
    const std::vector<std::uint32_t>& written = lanes_.written();
    const Split split = split_for(every ? lanes_.blocks() : written.size(), exec);
    exec.run(split.pieces, [&](std::size_t t) {
      for (std::size_t k = split.begin(t); k < split.end(t); ++k) {
        const std::size_t b = every ? k : written[k];
        const std::int32_t* slot = lanes_.row(b);
        std::uint8_t* code = codes_.data() + (slot - lanes_.table());
        // Branch-free (a branch on the padding would be mispredicted at the end of every shorter list): the padding's
        // key is read too (corners_.key has one for slot n), and its code selected away. Lanes past the last grain
        // hold only padding.
        int own[LaneList::lanes];
        for (std::size_t l = 0; l < LaneList::lanes; ++l) own[l] = b * LaneList::lanes + l < n ? key[b * LaneList::lanes + l] : 0;
        const std::size_t rows = lanes_.rows(b);
        for (std::size_t row = 0; row < rows; ++row, slot += LaneList::lanes, code += LaneList::lanes)
          for (std::size_t l = 0; l < LaneList::lanes; ++l) {
            const auto j = static_cast<std::uint32_t>(slot[l]);
            const std::uint8_t c = FloatFrame::code_of_keys(own[l], key[j]);
            code[l] = j < n ? c : FloatFrame::code(0, 0);
          }
      }
    });
    if (records_current && float_records_.size() == n + 2)
      move_float_records(p, corners_, float_records_, exec);
    else
      pack_float_records(p, corners_, float_records_, exec);
  } else {
    codes_.clear();
  }
  intruder_block_.assign(lanes_.blocks(), 0);
  for (const std::uint32_t i : nl.intruder_candidates()) intruder_block_[i / LaneList::lanes] = 1;
  walls_.resize(lanes_.blocks());
  near_walls_.clear();  // for the first evaluation to find (it knows the box)
}

// A grain at least its radius and half the skin from a wall at the build cannot touch it before the next one (no grain
// moves farther between builds: NeighbourList::stale); 1 nm covers the roundings of the displacement's measure.
void SimdForces::find_near_walls(const NeighbourList& nl, const Particles& p, double width, Executor& exec) {
  const std::size_t n = p.size(), blocks = lanes_.blocks();
  const double reach = 0.5 * nl.skin() + 1e-9;
  const double *const x = nl.built_x().data(), *const y = nl.built_y().data(), *const a = p.radius.data();
  near_walls_.resize(blocks);
  const Split split = split_for(blocks, exec);
  exec.run(split.pieces, [&](std::size_t t) {
    for (std::size_t b = split.begin(t); b < split.end(t); ++b) {
      unsigned near = 0;
      for (std::size_t i = b * LaneList::lanes; i < std::min(n, (b + 1) * LaneList::lanes); ++i)
        for (const Wall w : walls)
          if (wall_gap(w, x[i], y[i], width).dist < a[i] + reach) near |= 1u << static_cast<unsigned>(w);
      near_walls_[b] = static_cast<std::uint8_t>(near);
    }
  });
}

void WallForces::resize(std::size_t blocks) {
  touching.resize(blocks * walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) {
    fx[w].resize(blocks * LaneList::lanes);
    fy[w].resize(blocks * LaneList::lanes);
  }
}

void WallForces::add_loads(ForceResult& out) const {
  for (std::size_t b = 0; b * walls.size() < touching.size(); ++b) {
    const std::uint8_t* t = &touching[b * walls.size()];
    if (std::all_of(t, t + walls.size(), [](std::uint8_t bits) { return bits == 0; })) continue;
    for (std::size_t l = 0; l < LaneList::lanes; ++l)
      for (const Wall w : walls) {
        const auto wi = static_cast<std::size_t>(w);
        if (!(t[wi] >> l & 1u)) continue;
        wall_load(out, w).x += fx[wi][b * LaneList::lanes + l];
        wall_load(out, w).y += fy[wi][b * LaneList::lanes + l];
      }
  }
}

void SimdForces::evaluate(const ForceSetup& setup, Particles& p, const NeighbourList& nl, const Intruder* intruder,
                          ForceResult& out, Executor& exec, const HalfKick* then_kick, const Sleep* sleep,
                          bool kick_next) {
  if (kick_next && (!then_kick || sleep))
    throw std::logic_error("SimdForces: the next half kick follows the closing one, without sleeping grains");
  const std::size_t blocks = lanes_.blocks();
  const Split split = split_for(blocks, exec, 8);
  std::vector<TaskWorst> worst(split.pieces);
  const double* mobile = sleep ? sleep->state.mobile.data() : nullptr;
  const bool in_float = setup.law.precision == Precision::Float;
  if (in_float && codes_.size() != lanes_.stored_slots())
    throw std::logic_error("SimdForces: Precision::Float needs the lists rebuilt with it");
  if (near_walls_.size() != blocks) find_near_walls(nl, p, setup.box.width, exec);
  const KernelArgs args{&setup,
                        &p,
                        records_.data(),
                        &lanes_,
                        &walls_,
                        intruder_block_.data(),
                        near_walls_.data(),
                        then_kick,
                        mobile,
                        sleep ? sleep->active_blocks() : nullptr,
                        in_float ? float_records_.data() : nullptr,
                        codes_.data(),
                        FloatFrame(nl.cells()),
                        kick_next};
  exec.run(split.pieces, [&](std::size_t t) {
    HWY_DYNAMIC_DISPATCH(evaluate_blocks)(args, split.begin(t), split.end(t), worst[t]);
  });

  // Combined as the reference finds them: every pair in slot order, then every wall contact.
  out.worst_overlap = 0.0;
  out.worst_slot = 0;
  for (const TaskWorst& w : worst) note_overlap(out, w.pairs.overlap, w.pairs.slot);
  for (const TaskWorst& w : worst) note_overlap(out, w.walls.overlap, w.walls.slot);
  add_intruder_forces(setup, p, nl, intruder, out);
  if (then_kick)
    for (std::size_t b = 0; b < blocks; ++b)
      if (intruder_block_[b])
        for (int kick = 0; kick < (kick_next ? 2 : 1); ++kick)
          half_kick(p, then_kick->dt, then_kick->g, b * LaneList::lanes, std::min(p.size(), (b + 1) * LaneList::lanes),
                    mobile);
}

void SimdForces::add_wall_loads(ForceResult& out) const {
  out.floor = out.left = out.right = Vec2{};
  walls_.add_loads(out);
}

std::size_t SimdForces::bytes() const {
  std::size_t wall_bytes = walls_.touching.capacity();
  for (std::size_t w = 0; w < walls.size(); ++w)
    wall_bytes += (walls_.fx[w].capacity() + walls_.fy[w].capacity()) * sizeof(double);
  return lanes_.bytes() + records_.capacity() * sizeof(GrainRecord) + wall_bytes + intruder_block_.capacity() +
         near_walls_.capacity() +
         float_records_.capacity() * sizeof(FloatRecord) + codes_.capacity() +
         (corners_.x.capacity() + corners_.y.capacity()) * sizeof(double);
}

std::string simd_target() { return HWY_DYNAMIC_DISPATCH(target_name)(); }

std::vector<std::int64_t> simd_targets() { return hwy::SupportedAndGeneratedTargets(); }

void force_simd_target(std::int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
  hwy::GetChosenTarget().Update(hwy::SupportedTargets());
}

std::string simd_target_name(std::int64_t target) { return hwy::TargetName(target); }

}  // namespace gd
#endif
