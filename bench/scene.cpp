#include "bench/scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <vector>

#include "engine/bed.hpp"
#include "replica/schema.hpp"

namespace gd::bench {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace {

BedSpec spec_for(std::size_t n) {
  BedSpec s = default_spec().bed;
  s.grains = n;
  return s;
}


// At rest as the replica layer judges it with the config's defaults (settle.ke_per_grain, settle.median_speed,
// settle.max_speed).
bool at_rest(const Particles& p) {
  const SettleSpec& rest = default_spec().settle;
  std::vector<double> v(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) v[i] = std::hypot(p.vx[i], p.vy[i]);
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return p.kinetic_energy() / static_cast<double>(p.size()) < rest.ke_per_grain && *mid < rest.median_speed &&
         *std::max_element(v.begin(), v.end()) < rest.max_speed;
}

Scene settle(std::size_t n) {
  const BedSpec spec = spec_for(n);
  Scene s;
  s.params = paper_params();
  const ReplicaSpec& paper = default_spec();
  s.intruder.radius = 0.5 * paper.intruder_diameter;
  s.intruder.x = paper.start_x;
  s.intruder.y = expected_surface_height(spec) - paper.depth;
  SystemParams fast = s.params;
  fast.sort_grains = true;
  System sys(generate_bed(spec, 1, Exclusion{s.intruder.x, s.intruder.y, s.intruder.radius}), s.intruder, fast);
  std::fprintf(stderr, "settling the %zu-grain bed (cached in %s) ...\n", n, cache_dir().c_str());
  while (sys.time() < 1.0 || !at_rest(sys.grains())) {
    for (int k = 0; k < 500; ++k) sys.step();
    if (sys.time() > 5.0) throw std::runtime_error("the benchmark bed did not come to rest in 5 s");
  }
  s.grains = sys.grains();
  s.settle_time = sys.time();
  std::fprintf(stderr, "at rest after %.2f s\n", s.settle_time);
  return s;
}

// The cache: a raw dump of the arrays, valid for the build that wrote it (same layout, same engine).
constexpr std::uint64_t magic = 0x67726169'6e626564ULL;  // "grainbed"

template <class T>
void put(std::ofstream& f, const T& v) { f.write(reinterpret_cast<const char*>(&v), sizeof v); }
template <class T>
void get(std::ifstream& f, T& v) { f.read(reinterpret_cast<char*>(&v), sizeof v); }

template <class V>
auto arrays(V& p) {
  return std::array{&p.x, &p.y, &p.vx, &p.vy, &p.omega, &p.fx, &p.fy, &p.torque, &p.radius, &p.inv_mass,
                    &p.inv_inertia, &p.mass, &p.inertia};
}

void save(const Scene& s, const std::string& path) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream f(path + ".tmp", std::ios::binary);
  put(f, magic);
  put(f, static_cast<std::uint64_t>(s.grains.size()));
  put(f, s.intruder);
  put(f, s.settle_time);
  for (auto* a : arrays(s.grains)) f.write(reinterpret_cast<const char*>(a->data()), std::streamsize(a->size() * 8));
  f.write(reinterpret_cast<const char*>(s.grains.id.data()), std::streamsize(s.grains.id.size() * 4));
  f.close();
  std::filesystem::rename(path + ".tmp", path);
}

bool load(Scene& s, const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::uint64_t m = 0, n = 0;
  get(f, m);
  get(f, n);
  if (!f || m != magic) return false;
  get(f, s.intruder);
  get(f, s.settle_time);
  for (auto* a : arrays(s.grains)) {
    a->resize(n);
    f.read(reinterpret_cast<char*>(a->data()), std::streamsize(n * 8));
  }
  s.grains.id.resize(n);
  f.read(reinterpret_cast<char*>(s.grains.id.data()), std::streamsize(n * 4));
  s.params = paper_params();
  return static_cast<bool>(f);
}

}  // namespace

SystemParams paper_params() { return default_spec().system; }

std::string cache_dir() { return GRAINDRAG_BENCH_CACHE; }

const Scene& settled_bed(std::size_t n) {
  static std::map<std::size_t, Scene> beds;
  if (auto it = beds.find(n); it != beds.end()) return it->second;
  const std::string path = cache_dir() + "/bed-" + std::to_string(n) + ".bin";
  Scene s;
  if (!load(s, path)) {
    s = settle(n);
    save(s, path);
  }
  return beds.emplace(n, std::move(s)).first->second;
}

System drag_system(std::size_t n, const SystemParams& params, int warmup, double speed) {
  const Scene& s = settled_bed(n);
  Intruder in = s.intruder;
  in.vx = speed;
  System sys(s.grains, in, params);
  for (int k = 0; k < warmup; ++k) sys.step();
  return sys;
}

}  // namespace gd::bench
