#include "store/contents_check.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "engine/neighbour_list.hpp"
#include "store/mismatch.hpp"

namespace gd::store {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace {
std::string grain(const Particles& p, std::size_t i) { return "grain " + std::to_string(p.id[i]); }
}  // namespace

void damaged(const std::filesystem::path& path, const std::string& what) {
  throw Mismatch(path.string() + ": " + what + ": the file is damaged or was not written by graindrag");
}

void no_intruder(const std::filesystem::path& path) { damaged(path, "it holds no intruder"); }

void check_contents(const std::filesystem::path& path, const Particles& p, const std::optional<Intruder>& in,
                    const SettleReport* settle, double width, double max_overlap) {
  const std::size_t n = p.size();
  if (n == 0) damaged(path, "it holds no grains");
  std::vector<char> seen(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (p.id[i] >= n || seen[p.id[i]]) damaged(path, "grain ids are not 0 .. " + std::to_string(n - 1) + " each once");
    seen[p.id[i]] = 1;
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& [name, v] : {std::pair{"radius", p.radius[i]}, {"mass", p.mass[i]}, {"inertia", p.inertia[i]}})
      if (!(std::isfinite(v) && v > 0)) damaged(path, grain(p, i) + " has " + name + " " + std::to_string(v));
    for (const auto& [name, v] : {std::pair{"x", p.x[i]}, {"y", p.y[i]}, {"vx", p.vx[i]}, {"vy", p.vy[i]},
                                  {"omega", p.omega[i]}, {"fx", p.fx[i]}, {"fy", p.fy[i]}, {"torque", p.torque[i]}})
      if (!std::isfinite(v)) damaged(path, grain(p, i) + " has a non-finite " + name);
    if (p.x[i] < 0 || p.x[i] > width || p.y[i] < 0)
      damaged(path, grain(p, i) + " is outside the container (x = " + std::to_string(p.x[i]) +
                    " m, y = " + std::to_string(p.y[i]) + " m, bed.width = " + std::to_string(width) + " m)");
  }
  if (in && !(std::isfinite(in->x) && std::isfinite(in->y) && std::isfinite(in->vx) && std::isfinite(in->vy) &&
              std::isfinite(in->radius) && in->radius > 0))
    damaged(path, "the intruder's position, velocity or radius is not finite and positive");
  if (settle && !(std::isfinite(settle->surface_height) && settle->surface_height > 0))
    damaged(path, "the surface height is not finite and positive");
  NeighbourList nl(0.0);
  nl.build(p, nullptr);
  for (std::size_t i = 0; i < n; ++i)
    for (const std::uint32_t* e = nl.begin(i); e != nl.end(i); ++e) {
      const std::uint32_t j = *e;
      const double a = p.radius[i] + p.radius[j];
      const double overlap = (a - std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j])) / a;
      if (overlap > max_overlap)
        damaged(path, grain(p, i) + " and " + grain(p, j) + " overlap by " + std::to_string(overlap) +
                      " of their radii's sum (safety.max_overlap = " + std::to_string(max_overlap) + ")");
    }
}

}  // namespace gd::store
