#include "replica/statistics.hpp"

#include <cmath>
#include <vector>

namespace gd::replica {

namespace {
double mean_of(std::span<const double> v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}
double naive_sem(std::span<const double> v) {
  const double mean = mean_of(v);
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double n = static_cast<double>(v.size());
  return std::sqrt(ss / (n * (n - 1.0)));
}
}  // namespace

MeanSem mean_sem(std::span<const double> samples) {
  const double nan = std::nan("");
  if (samples.empty()) return {nan, nan};
  return {mean_of(samples), samples.size() < 2 ? nan : naive_sem(samples)};
}

MeanSem block_average(std::span<const double> samples) {
  MeanSem out;
  if (samples.empty()) return out;
  out.mean = mean_of(samples);
  if (samples.size() < 2) return out;

  std::vector<double> sems;
  std::vector<double> level(samples.begin(), samples.end());
  while (level.size() >= 8) {
    sems.push_back(naive_sem(level));
    std::vector<double> next(level.size() / 2);
    for (std::size_t k = 0; k < next.size(); ++k) next[k] = 0.5 * (level[2 * k] + level[2 * k + 1]);
    // An odd sample left over is dropped from the higher levels; the mean reported uses every sample.
    level.swap(next);
  }
  if (sems.empty()) {
    out.sem = naive_sem(level);  // still the samples themselves
    return out;
  }
  for (std::size_t k = 0; k + 1 < sems.size(); ++k) {
    const double n_k = std::floor(static_cast<double>(samples.size()) / std::ldexp(1.0, static_cast<int>(k)));
    if (n_k < 16) break;
    if (sems[k + 1] <= sems[k] * (1.0 + 1.0 / std::sqrt(2.0 * (n_k - 1.0)))) {
      out.sem = sems[k];
      out.level = static_cast<int>(k);
      return out;
    }
  }
  for (std::size_t k = 0; k < sems.size(); ++k)
    if (sems[k] >= out.sem) out.sem = sems[k], out.level = static_cast<int>(k);
  return out;
}

}  // namespace gd::replica
