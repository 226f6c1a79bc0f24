#include "replica/surface.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gd::replica {

double free_surface_height(const Particles& p, double width, double column_width) {
  const double margin = std::min(0.05, 0.25 * width);
  const int n = std::max(1, static_cast<int>((width - 2 * margin) / column_width));
  const double w = (width - 2 * margin) / n;
  std::vector<double> top(n, -HUGE_VAL);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double c = std::floor((p.x[i] - margin) / w);
    if (c < 0 || c >= n) continue;
    double& t = top[static_cast<std::size_t>(c)];
    t = std::max(t, p.y[i] + p.radius[i]);
  }
  std::erase_if(top, [](double t) { return t == -HUGE_VAL; });
  if (top.empty()) return 0.0;
  std::nth_element(top.begin(), top.begin() + top.size() / 2, top.end());
  return top[top.size() / 2];
}

}  // namespace gd::replica
