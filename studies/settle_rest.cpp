// How fast, and how completely, a column of grains comes to rest under each friction regularisation:
// the measurement behind the choice of friction.cap_fraction in docs/model.md.
//   study_settle_rest GRAINS WIDTH MODEL ETA SECONDS   (MODEL: slip-cap | viscous | sign)
// Prints, every 0.175 s: time, kinetic energy per grain, median and max speed, the median displacement
// since the previous line, the floor load over the weight, how many grains spin at > 1e-4 m/s, and the
// packing fraction below the free surface (replica/surface.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/bed.hpp"
#include "engine/system.hpp"
#include "replica/schema.hpp"
#include "replica/surface.hpp"

using namespace gd::replica;  // the replica this program runs

int main(int argc, char** argv) {
  using namespace gd;
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s GRAINS WIDTH MODEL ETA SECONDS\n", argv[0]);
    return 2;
  }
  BedSpec spec = default_spec().bed;
  spec.grains = std::strtoul(argv[1], nullptr, 10);
  spec.width = std::atof(argv[2]);
  const std::string model = argv[3];
  SystemParams params = default_spec().system;
  params.box.width = spec.width;
  params.law.friction = model == "sign" ? FrictionModel::Sign : model == "viscous" ? FrictionModel::Viscous
                                                                                    : FrictionModel::SlipCap;
  params.law.cap_fraction = std::atof(argv[4]);
  const double seconds = std::atof(argv[5]);
  System sys(generate_bed(spec, 1, std::nullopt), std::nullopt, params);
  double weight = 0;
  for (double m : sys.grains().mass) weight += m * params.g;
  std::vector<double> x0, y0;
  double area = 0;
  for (double a : sys.grains().radius) area += 3.141592653589793 * a * a;
  std::printf("# %s grains=%zu width=%g eta=%g dt=%g\n# t ke/grain median max moved floor/W spinning phi\n",
              model.c_str(), spec.grains, spec.width, params.law.cap_fraction, params.dt);
  const long every = 10000;
  for (long s = 1; s * params.dt <= seconds; ++s) {
    sys.step();
    if (s % every) continue;
    const Particles& g = sys.grains();
    std::vector<double> v, moved;
    int spinning = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      v.push_back(std::hypot(g.vx[i], g.vy[i]));
      spinning += std::fabs(g.omega[i]) * g.radius[i] > 1e-4;
      if (!x0.empty()) moved.push_back(std::hypot(g.x[i] - x0[i], g.y[i] - y0[i]));
    }
    std::sort(v.begin(), v.end());
    std::sort(moved.begin(), moved.end());
    x0.assign(g.x.begin(), g.x.end());
    y0.assign(g.y.begin(), g.y.end());
    const double surface = free_surface_height(g, spec.width, spec.d_large);
    std::printf("%.3f %.3e %.3e %.3e %.3e %.6f %d %.4f\n", sys.time(), g.kinetic_energy() / g.size(),
                v[v.size() / 2], v.back(), moved.empty() ? 0.0 : moved[moved.size() / 2],
                sys.forces().floor.y / weight, spinning, area / (surface * spec.width));
    std::fflush(stdout);
  }
}
