// A probe, not a kernel of the engine: how fast the grain-grain kernel would be in float (issue 9's knob
// "float arithmetic in the force kernel with positions kept accurate"), measured before one is built.
// AVX-512 only (the file is compiled for it: call nothing here before FloatProbe::supported()), pairs only (no walls, intruder or kick), on the drag scene's lanes. It evaluates the
// engine's own law source (contact_law.inl) on 16 float lanes: two rows of a block at once, each grain
// summing its even and odd rows apart. A record is 8 floats (32 bytes, half the double record): position
// relative to the grain's cell corner, velocities, radius, inverse mass and inertia; each lane entry also
// carries the cell offset between the two grains (one of 9), so that a separation is a difference of small
// numbers plus a multiple of the cell size (tests/test_precision.cpp: 2e-4 of a contact's overlap).
// It reports its speed and how far its forces are from the double kernel's (docs/accuracy.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <vector>

#include <immintrin.h>

#include "bench/probe_float.hpp"
#include "engine/contact_law.hpp"
#include "engine/lane_list.hpp"

namespace gd::bench::f32 {

using V = __m512;  // GCC's vector type: + - * / and comparisons are built in (a comparison gives a lane mask)

template <class R>
concept LawNumber = std::same_as<R, V>;

// The operations contact_law.inl uses, for 16 floats (the scalar twin's names).
inline V Sqrt(V v) { return _mm512_sqrt_ps(v); }
inline V Max(V a, V b) { return _mm512_max_ps(a, b); }
inline V Min(V a, V b) { return _mm512_min_ps(a, b); }
inline V Abs(V v) { return _mm512_abs_ps(v); }
inline V Neg(V v) { return _mm512_xor_ps(v, _mm512_set1_ps(-0.0f)); }
inline V CopySign(V magnitude, V sign) {
  const V s = _mm512_set1_ps(-0.0f);
  return _mm512_or_ps(_mm512_andnot_ps(s, magnitude), _mm512_and_ps(s, sign));
}
template <class M>
inline V IfThenElseZero(M mask, V yes) { return _mm512_and_ps(reinterpret_cast<V>(mask), yes); }

#include "engine/contact_law.inl"

struct alignas(32) Record {
  float x, y, vx, vy, omega, radius, inv_mass, inv_inertia;
};

// Fields f of records rec[slot[0 .. 16)): eight 8 x 8 transposes, two at once (lanes 0-7 and 8-15).
struct Fields {
  V f[8];
};
inline Fields load_records(const Record* rec, const std::int32_t* slot) {
  V z[8];
  for (int m = 0; m < 8; ++m)
    z[m] = _mm512_insertf32x8(_mm512_castps256_ps512(_mm256_load_ps(&rec[slot[m]].x)),
                              _mm256_load_ps(&rec[slot[m + 8]].x), 1);
  V t[8], u[8];
  for (int m = 0; m < 8; m += 2) t[m] = _mm512_unpacklo_ps(z[m], z[m + 1]), t[m + 1] = _mm512_unpackhi_ps(z[m], z[m + 1]);
  for (int m = 0; m < 8; m += 4) {
    u[m] = _mm512_shuffle_ps(t[m], t[m + 2], 0x44);
    u[m + 1] = _mm512_shuffle_ps(t[m], t[m + 2], 0xEE);
    u[m + 2] = _mm512_shuffle_ps(t[m + 1], t[m + 3], 0x44);
    u[m + 3] = _mm512_shuffle_ps(t[m + 1], t[m + 3], 0xEE);
  }
  const __m512i lo = _mm512_setr_epi32(0, 1, 2, 3, 16, 17, 18, 19, 8, 9, 10, 11, 24, 25, 26, 27);
  const __m512i hi = _mm512_setr_epi32(4, 5, 6, 7, 20, 21, 22, 23, 12, 13, 14, 15, 28, 29, 30, 31);
  Fields out;
  for (int m = 0; m < 4; ++m) {
    out.f[m] = _mm512_permutex2var_ps(u[m], lo, u[m + 4]);
    out.f[m + 4] = _mm512_permutex2var_ps(u[m], hi, u[m + 4]);
  }
  return out;
}

struct Kernel {
  const Record* rec;
  const std::int32_t* slots;
  const std::uint8_t* codes;  // per lane entry: the cell offset, (dcx + 1) + 3 (dcy + 1)
  const LaneList* lanes;
  std::uint32_t sentinel;
  float cell;
  float* fx;
  float* fy;
  float* torque;
};

void evaluate(const Kernel& a, const ContactLaw& law, double dt) {
  const LawTerms<V> k = make_terms<V>(law, dt, [](double v) { return _mm512_set1_ps(static_cast<float>(v)); });
  const V mu = _mm512_set1_ps(static_cast<float>(law.mu_pp));
  // The 9 cell offsets (x_i - x_j from the cells alone), looked up by code.
  alignas(64) float ox[16] = {}, oy[16] = {};
  for (int c = 0; c < 9; ++c) ox[c] = static_cast<float>(c % 3 - 1) * a.cell, oy[c] = static_cast<float>(c / 3 - 1) * a.cell;
  const V off_x = _mm512_load_ps(ox), off_y = _mm512_load_ps(oy);
  alignas(64) std::int32_t pad[16];
  alignas(64) std::uint8_t pad_code[16];
  std::fill(pad + 8, pad + 16, static_cast<std::int32_t>(a.sentinel));
  std::fill(pad_code + 8, pad_code + 16, std::uint8_t{4});
  for (std::size_t b = 0; b < a.lanes->blocks(); ++b) {
    // The block's own grains, in both halves.
    alignas(64) std::int32_t own[16];
    for (int l = 0; l < 16; ++l) own[l] = static_cast<std::int32_t>(std::min<std::size_t>(b * 8 + l % 8, a.sentinel));
    const Fields i = load_records(a.rec, own);
    V sx = _mm512_setzero_ps(), sy = sx, st = sx, worst = sx;
    const std::uint32_t rows = a.lanes->rows(b);
    const std::int32_t* slot = a.lanes->row(b);
    const std::uint8_t* code = a.codes + (slot - a.slots);
    for (std::uint32_t r = 0; r < rows; r += 2, slot += 16, code += 16) {
      const std::int32_t* s = slot;
      const std::uint8_t* c = code;
      if (r + 1 == rows) {  // an odd last row: the other half evaluates the sentinel
        std::copy(slot, slot + 8, pad);
        std::copy(code, code + 8, pad_code);
        s = pad, c = pad_code;
      }
      const Fields j = load_records(a.rec, s);
      const __m512i idx = _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(c)));
      const V dx = (i.f[0] - j.f[0]) + _mm512_permutexvar_ps(idx, off_x);
      const V dy = (i.f[1] - j.f[1]) + _mm512_permutexvar_ps(idx, off_y);
      const V a_sum = i.f[5] + j.f[5];
      const BodyForce<V> f = grain_grain<FrictionModel::SlipCap>(k, mu, dx, dy, i.f[2] - j.f[2], i.f[3] - j.f[3], i.f[5],
                                                                 j.f[5], i.f[4], j.f[4], i.f[6], j.f[6], i.f[7], j.f[7]);
      sx = sx + f.fx, sy = sy + f.fy, st = st + f.torque;
      worst = Max(worst, (a_sum - Sqrt(dx * dx + dy * dy)) / a_sum);
    }
    // Each grain's even rows plus its odd rows.
    auto fold = [](V v) { return _mm256_add_ps(_mm512_castps512_ps256(v), _mm512_extractf32x8_ps(v, 1)); };
    alignas(32) float w[8];
    _mm256_store_ps(w, fold(worst));  // kept live, as the engine's kernel keeps the worst overlap
    const std::size_t base = b * 8;
    if (base + 8 <= a.sentinel) {
      _mm256_storeu_ps(a.fx + base, fold(sx));
      _mm256_storeu_ps(a.fy + base, fold(sy));
      _mm256_storeu_ps(a.torque + base, fold(st));
    }
    benchmark::DoNotOptimize(w);
  }
}

}  // namespace gd::bench::f32

namespace gd::bench {

FloatProbe::FloatProbe(const Particles& p, const NeighbourList& nl, const LaneList& lanes) : lanes_(&lanes) {
  const std::size_t n = p.size();
  // The grid of the list build (NeighbourList::build): cells of 2 a_max + skin from the grains' lower corner.
  const double cell = 2.0 * *std::max_element(p.radius.begin(), p.radius.end()) + nl.skin();
  const double x0 = *std::min_element(p.x.begin(), p.x.end()), y0 = *std::min_element(p.y.begin(), p.y.end());
  std::vector<int> cx(n + 1), cy(n + 1);
  records_.resize((n + 1) * 8);
  for (std::size_t i = 0; i < n; ++i) {
    cx[i] = nl.cells().cell_x(p.x[i]), cy[i] = nl.cells().cell_y(p.y[i]);
    const float r[8] = {static_cast<float>(p.x[i] - (x0 + cx[i] * cell)), static_cast<float>(p.y[i] - (y0 + cy[i] * cell)),
                        static_cast<float>(p.vx[i]), static_cast<float>(p.vy[i]), static_cast<float>(p.omega[i]),
                        static_cast<float>(p.radius[i]), static_cast<float>(p.inv_mass[i]), static_cast<float>(p.inv_inertia[i])};
    std::copy(r, r + 8, records_.begin() + static_cast<std::ptrdiff_t>(i * 8));
  }
  const float sentinel[8] = {-1e15f, -1e15f, 0, 0, 0, 0, 0, 0};  // never touches; its square stays finite
  std::copy(sentinel, sentinel + 8, records_.begin() + static_cast<std::ptrdiff_t>(n * 8));
  slots_ = lanes.row(0);
  codes_.resize(lanes.padded_slots());
  for (std::size_t b = 0; b < lanes.blocks(); ++b)
    for (std::uint32_t r = 0; r < lanes.rows(b); ++r)
      for (std::size_t l = 0; l < LaneList::lanes; ++l) {
        const std::size_t i = std::min(n, b * LaneList::lanes + l);
        const auto j = static_cast<std::size_t>(lanes.row(b)[r * LaneList::lanes + l]);
        const std::size_t e = static_cast<std::size_t>(lanes.row(b) - slots_) + r * LaneList::lanes + l;
        codes_[e] = (i == n || j == n) ? 4 : static_cast<std::uint8_t>((cx[i] - cx[j] + 1) + 3 * (cy[i] - cy[j] + 1));
      }
  cell_ = static_cast<float>(cell);
  fx_.assign(n + 8, 0.0f), fy_.assign(n + 8, 0.0f), torque_.assign(n + 8, 0.0f);
}

void FloatProbe::evaluate(const ContactLaw& law, double dt) {
  const f32::Kernel k{reinterpret_cast<const f32::Record*>(records_.data()),
                      slots_,
                      codes_.data(),
                      lanes_,
                      static_cast<std::uint32_t>(fx_.size() - 8),
                      cell_,
                      fx_.data(),
                      fy_.data(),
                      torque_.data()};
  f32::evaluate(k, law, dt);
}

bool FloatProbe::supported() { return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq"); }

}  // namespace gd::bench
