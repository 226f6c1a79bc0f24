#include "store/frame_file.hpp"

#include <fmt/format.h>

#include "io/h5.hpp"
#include "store/mismatch.hpp"

namespace gd::store {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace {
constexpr const char* kKind = "a result written by graindrag run with snapshots";
}

std::size_t frame_count(const std::filesystem::path& result) {
  return read_input(result, kKind, [&]() -> std::size_t {
    const io::h5::File f = io::h5::File::open(result.string());
    if (!f.root().exists("particles/all/position")) return 0;
    return f.root().open_group("particles/all/position").read<double>("time").size();
  });
}

FrameGrains read_frame(const std::filesystem::path& result, std::size_t index, const ReplicaSpec& spec) {
  return read_input(result, kKind, [&] {
    const io::h5::File f = io::h5::File::open(result.string());
    const io::h5::Group all = f.root().open_group("particles/all");
    io::h5::Dims dims;
    const std::vector<double> position = all.open_group("position").read<double>("value", &dims);
    const std::vector<double> velocity = all.open_group("velocity").read<double>("value");
    const std::vector<double> radius = all.open_group("radius").read<double>("value");
    const std::vector<double> times = all.open_group("position").read<double>("time");
    const std::vector<std::int64_t> steps = all.open_group("position").read<std::int64_t>("step");
    const std::vector<double> omega =
        all.exists("omega") ? all.open_group("omega").read<double>("value") : std::vector<double>(radius.size(), 0.0);
    std::vector<double> intruder;
    if (f.root().exists("particles/intruder/position"))
      intruder = f.root().open_group("particles/intruder/position").read<double>("value");
    else
      for (const double t : times)
        intruder.insert(intruder.end(), {spec.start_x + spec.drag.speed * t, spec.intruder_height()});
    if (dims.size() != 3 || dims[2] != 2 || index >= dims[0] || times.size() != dims[0] || steps.size() != dims[0] ||
        velocity.size() != position.size() || radius.size() != dims[0] * dims[1] || omega.size() != radius.size() ||
        intruder.size() != 2 * dims[0])
      throw Mismatch(fmt::format("{}: /particles/all does not hold frame {} as graindrag writes it", result.string(), index));
    const std::size_t n = dims[1];
    const double factor = inertia_factor(spec.bed.inertia);
    FrameGrains out{{}, times[index], steps[index], intruder[2 * index], intruder[2 * index + 1]};
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = index * n + i;
      const double a = radius[at];
      const double m = a == 0.5 * spec.bed.d_small ? spec.bed.m_small : a == 0.5 * spec.bed.d_large ? spec.bed.m_large : 0.0;
      if (m == 0.0)
        throw Mismatch(fmt::format("{}: grain {} of frame {} has radius {} m, neither bed.d_small/2 nor bed.d_large/2 "
                                   "of the file's config", result.string(), i, index, a));
      out.grains.add(position[2 * at], position[2 * at + 1], a, m, factor * m * a * a);
      out.grains.vx.back() = velocity[2 * at];
      out.grains.vy.back() = velocity[2 * at + 1];
      out.grains.omega.back() = omega[at];
    }
    return out;
  });
}

}  // namespace gd::store
