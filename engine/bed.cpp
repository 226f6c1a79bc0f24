#include "engine/bed.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/rng.hpp"

namespace gd {

namespace {

double grain_area(const BedSpec& s) {
  const std::size_t large = static_cast<std::size_t>(std::llround(static_cast<double>(s.grains) * s.fraction_large));
  const double a_small = std::numbers::pi * 0.25 * s.d_small * s.d_small;
  const double a_large = std::numbers::pi * 0.25 * s.d_large * s.d_large;
  return static_cast<double>(s.grains - large) * a_small + static_cast<double>(large) * a_large;
}

}  // namespace

double inertia_factor(Inertia i) { return i == Inertia::Disk ? 0.5 : 0.4; }

double expected_surface_height(const BedSpec& spec) {
  return grain_area(spec) / (spec.packing_fraction * spec.width);
}

Particles generate_bed(const BedSpec& spec, std::uint64_t seed, std::optional<Exclusion> exclusion) {
  Rng rng(seed);
  const std::size_t n = spec.grains;
  const std::size_t large = static_cast<std::size_t>(std::llround(static_cast<double>(n) * spec.fraction_large));

  // Species in random order (Fisher-Yates).
  std::vector<char> is_large(n, 0);
  for (std::size_t i = 0; i < large; ++i) is_large[i] = 1;
  for (std::size_t i = n; i > 1; --i) std::swap(is_large[i - 1], is_large[rng.below(i)]);

  double area = grain_area(spec);
  if (exclusion) area += std::numbers::pi * exclusion->radius * exclusion->radius;
  const double height = area / (spec.generation_fraction * spec.width);
  const double a_max = 0.5 * std::max(spec.d_small, spec.d_large);

  // A grid of cells no smaller than the largest diameter: a grain can only overlap grains in the 3x3 cells
  // around its own.
  const double cell = 2.0 * a_max;
  const int nx = std::max(1, static_cast<int>(spec.width / cell));
  const int ny = std::max(1, static_cast<int>(height / cell) + 1);
  const double cw = spec.width / nx;
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(nx) * ny);

  Particles p;
  constexpr int max_attempts = 1000000;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = is_large[k] ? spec.d_large : spec.d_small;
    const double m = is_large[k] ? spec.m_large : spec.m_small;
    const double a = 0.5 * d;
    bool placed = false;
    for (int attempt = 0; attempt < max_attempts && !placed; ++attempt) {
      const double x = rng.uniform(a, spec.width - a);
      const double y = rng.uniform(a, height - a);
      if (exclusion) {
        const double dx = x - exclusion->x, dy = y - exclusion->y, c = exclusion->radius + a;
        if (dx * dx + dy * dy < c * c) continue;
      }
      const int cx = std::min(nx - 1, static_cast<int>(x / cw)), cy = std::min(ny - 1, static_cast<int>(y / cell));
      bool free = true;
      for (int gy = std::max(0, cy - 1); gy <= std::min(ny - 1, cy + 1) && free; ++gy)
        for (int gx = std::max(0, cx - 1); gx <= std::min(nx - 1, cx + 1) && free; ++gx)
          for (const std::uint32_t j : grid[static_cast<std::size_t>(gy) * nx + gx]) {
            const double dx = x - p.x[j], dy = y - p.y[j], c = a + p.radius[j];
            if (dx * dx + dy * dy < c * c) {
              free = false;
              break;
            }
          }
      if (!free) continue;
      grid[static_cast<std::size_t>(cy) * nx + cx].push_back(static_cast<std::uint32_t>(p.size()));
      p.add(x, y, a, m, inertia_factor(spec.inertia) * m * a * a);
      placed = true;
    }
    if (!placed)
      throw std::runtime_error("cannot place grain " + std::to_string(k) + " of " + std::to_string(n) +
                               " without overlap: lower bed.generation_fraction (now " +
                               std::to_string(spec.generation_fraction) + ")");
  }
  return p;
}

std::size_t clear_intruder_site(Particles& p, Shape shape, double R, double x, double y) {
  std::vector<std::uint32_t> kept;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (closest_point(shape, R, p.x[i] - x, p.y[i] - y).s >= p.radius[i]) kept.push_back(static_cast<std::uint32_t>(i));
  const std::size_t removed = p.size() - kept.size();
  p.permute(kept);
  // The kept ids in increasing order get 0, 1, ...: rank[old id] is the new one.
  std::vector<std::uint32_t> ids(p.id.begin(), p.id.end());
  std::sort(ids.begin(), ids.end());
  std::vector<std::uint32_t> rank(ids.empty() ? 0 : ids.back() + 1);
  for (std::size_t k = 0; k < ids.size(); ++k) rank[ids[k]] = static_cast<std::uint32_t>(k);
  for (std::uint32_t& id : p.id) id = rank[id];
  return removed;
}

}  // namespace gd
