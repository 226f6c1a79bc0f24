#include "store/bed_file.hpp"

#include "config/load.hpp"
#include "config/value.hpp"
#include "io/atomic.hpp"
#include "io/h5.hpp"
#include "io/provenance.hpp"
#include "replica/result_schema.hpp"
#include "replica/schema.hpp"
#include "store/contents_check.hpp"
#include "store/particles_io.hpp"
#include "store/settle_io.hpp"

namespace gd::store {

using namespace gd::replica;  // the replica this file reads, writes or runs

void write_bed(const std::filesystem::path& path, const Bed& bed, const cfg::Config& config) {
  io::write_atomically(path, [&](const std::filesystem::path& tmp) {
    io::h5::File f = io::h5::File::create(tmp.string());
    const io::h5::Group root = f.root();
    io::write_provenance(root, io::current_provenance(), config.to_toml(), spec_of(config).seed);
    write_particles(root.group("bed/grains"), bed.grains);
    if (bed.intruder) write_intruder(root.group("bed/intruder"), *bed.intruder);
    write_settle(root.group(result::group::settle), bed.settle);
    f.close();
  });
}

Bed read_bed(const std::filesystem::path& path, const cfg::Config& run_config) {
  return read_input(path, "a bed written by graindrag settle", [&] {
    const io::h5::File f = io::h5::File::open(path.string());
    const io::h5::Group root = f.root();
    if (!root.exists("bed/grains") || !root.exists("config"))
      throw Mismatch(path.string() + " is not a bed written by graindrag settle");
    const cfg::Config made = cfg::parse_stored(replica_schema(), root.read_string("config"), path.string() + ":/config");
    const bool shared = !root.exists("bed/intruder");  // a shared bed (bed.shared): any intruder may take it
    const std::string key = first_bed_difference(made, run_config, shared);
    if (!key.empty())
      throw Mismatch(path.string() + " was settled with " + key + " = " + cfg::to_toml(made.value(key)) +
                     ", but this run has " + key + " = " + cfg::to_toml(run_config.value(key)) +
                     ": settle a bed for this run (graindrag settle CONFIG --out BED)");
    Bed b;
    b.grains = read_particles(root.open_group("bed/grains"));
    if (!shared) b.intruder = read_intruder(root.open_group("bed/intruder"));
    b.settle = read_settle(root.open_group(result::group::settle));
    const ReplicaSpec run = spec_of(run_config);
    check_contents(path, b.grains, b.intruder, &b.settle, run.bed.width, run.system.max_overlap);
    return b;
  });
}

}  // namespace gd::store
