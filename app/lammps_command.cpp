#include "app/lammps_command.hpp"

#include <algorithm>
#include <cstdio>
#include <fmt/format.h>

#include "app/exit_codes.hpp"
#include "app/guarded.hpp"
#include "config/error.hpp"
#include "config/load.hpp"
#include "io/atomic.hpp"
#include "io/h5.hpp"
#include "replica/schema.hpp"
#include "store/bed_file.hpp"
#include "store/frame_file.hpp"
#include "store/lammps_data.hpp"
#include "store/lammps_deck.hpp"

namespace gd::app {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace {

namespace fs = std::filesystem;

cfg::Config config_of(const fs::path& file) {
  return store::read_input(file, "a bed or a result written by graindrag", [&] {
    const io::h5::File f = io::h5::File::open(file.string());
    if (!f.root().exists("config"))
      throw store::Mismatch(file.string() + " is not a bed or a result written by graindrag (no /config)");
    return cfg::parse_stored(replica_schema(), f.root().read_string("config"), file.string() + ":/config");
  });
}

bool is_bed(const fs::path& file) {
  return store::read_input(file, "a bed or a result written by graindrag",
                           [&] { return io::h5::File::open(file.string()).root().exists("bed/grains"); });
}

}  // namespace

int export_lammps_command(const ExportLammpsArgs& a) {
  return guarded([&] {
    const cfg::Config config = config_of(a.file);
    const ReplicaSpec spec = to_spec(config, a.file.string() + ":/config");
    Particles grains;
    double intruder_x = spec.start_x, intruder_y = spec.intruder_height();
    std::uint64_t steps = spec.drag_steps();
    std::string name = a.file.stem().string(), source = a.file.filename().string();
    if (is_bed(a.file)) {
      if (a.frame) throw cfg::Error("--frame", "", a.file.string() + " is a bed: it has no frames");
      Bed bed = store::read_bed(a.file, config);
      if (!bed.intruder)
        throw cfg::Error(a.file.string(), "bed.shared",
                         "a shared bed (bed.shared = true), settled without an intruder: export a bed made from it, "
                         "which holds its intruder (a sweep's beds/bNNNN.h5)");
      grains = std::move(bed.grains);
      intruder_x = bed.intruder->x;
      intruder_y = bed.intruder->y;
    } else {
      const std::size_t frames = store::frame_count(a.file);
      if (frames == 0)
        throw cfg::Error(a.file.string(), "",
                         "a result without snapshots: nothing to export (set snapshots.times or snapshots.interval)");
      if (!a.frame || *a.frame >= frames)
        throw cfg::Error("--frame", "", fmt::format("{} is a result with {} snapshot frames: give --frame 0 .. {}",
                                                    a.file.string(), frames, frames - 1));
      const store::FrameGrains f = store::read_frame(a.file, *a.frame, spec);
      if (f.step < 0 || static_cast<std::uint64_t>(f.step) >= steps)
        throw cfg::Error("--frame", "", fmt::format("frame {} is at drag step {}, the end of the drag", *a.frame, f.step));
      grains = f.grains;
      intruder_x = f.intruder_x;
      intruder_y = f.intruder_y;
      steps -= static_cast<std::uint64_t>(f.step);
      name += fmt::format("-frame{}", *a.frame);
      source += fmt::format(", snapshot frame {} (drag time {} s)", *a.frame, f.time);
    }
    if (fs::exists(a.out) && !fs::is_directory(a.out))
      throw cfg::Error("--out", "", a.out.string() + " exists and is not a directory");
    // Its parent must exist: a typo is not made into a tree.
    const fs::path parent = a.out.has_parent_path() ? a.out.parent_path() : ".";
    if (!fs::exists(a.out) && !fs::is_directory(parent))
      throw cfg::Error("--out", "", fmt::format("{}: directory {} does not exist", a.out.string(), parent.string()));

    std::vector<int> type_of;
    store::LammpsScene scene{name + ".data", source, store::lammps_types(grains, type_of), intruder_x, intruder_y,
                             steps, store::reference_overlap(grains)};
    double top = intruder_y + spec.intruder_diameter, d_max = 0;
    for (std::size_t i = 0; i < grains.size(); ++i) {
      top = std::max(top, grains.y[i] + grains.radius[i]);
      d_max = std::max(d_max, 2 * grains.radius[i]);
    }
    const store::LammpsBox box{0.0, spec.bed.width, 0.0, top, -d_max, d_max};
    const fs::path data = a.out / scene.data_file, deck = a.out / (name + ".in");
    // Both texts before either file (and the directory), so that a scene LAMMPS cannot run leaves nothing behind.
    const std::string deck_text = store::lammps_deck_text(spec, scene);
    fs::create_directory(a.out);
    io::write_text_atomically(
        data, store::lammps_data_text(grains, type_of, static_cast<int>(scene.types.size()), box,
                                      "LAMMPS data file written by graindrag export-lammps from " + source));
    io::write_text_atomically(deck, deck_text);
    std::printf("LAMMPS data file %s and input deck %s (%zu grains, %zu atom types, %llu steps)\n", data.string().c_str(),
                deck.string().c_str(), grains.size(), scene.types.size(), static_cast<unsigned long long>(steps));
    std::printf("run it: cd %s && lmp -in %s (docs/lammps.md)\n", a.out.string().c_str(), deck.filename().string().c_str());
    return kOk;
  });
}

}  // namespace gd::app
