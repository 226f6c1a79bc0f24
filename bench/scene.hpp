#pragma once
// The benchmark scenes: the paper's settled beds (31276 grains, surface ~30 cm; 46900 grains, ~45 cm) with
// the circular intruder (d_I = 2.54 cm) at x = 1.5 d_I, 7.5 cm below the surface. Settled by the engine
// itself under gravity until at rest, once, and cached in the build directory (settling takes minutes).
#include <cstddef>
#include <string>

#include "engine/system.hpp"

namespace gd::bench {

struct Scene {
  Particles grains;
  Intruder intruder;    // at rest, as settled
  SystemParams params;  // the paper's, in the container of 1 m
  double settle_time = 0.0;  // simulated seconds it took to come to rest
};

// The config's defaults (replica/keys.cpp): the paper's parameters, in its container of 1 m.
SystemParams paper_params();

// The settled bed of n grains (31276 or 46900), from the cache or settled now (and cached).
const Scene& settled_bed(std::size_t n);

// The drag phase: the settled bed with the intruder moving at `speed` (1.03 m/s unless said), advanced by
// `warmup` steps so that the flow around the intruder (and the rate of list rebuilds it causes) is developed.
System drag_system(std::size_t n, const SystemParams& params, int warmup, double speed = 1.03);

// Where the cached beds live.
std::string cache_dir();

}  // namespace gd::bench
