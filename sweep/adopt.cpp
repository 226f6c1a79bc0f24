#include "sweep/adopt.hpp"

#include "io/atomic.hpp"
#include "io/h5.hpp"
#include "store/replica_file.hpp"

namespace gd::sweep {

namespace fs = std::filesystem;

std::size_t adopt_results(const Layout& layout, const PlanTable& table, const fs::path& from,
                          const cfg::Schema& schema) {
  std::size_t adopted = 0;
  for (const PlannedReplica& r : table.replicas) {
    const fs::path source = from / (r.id + ".h5");
    if (store::is_complete_result(layout.result(r.id)) || !store::is_complete_result(source)) continue;
    try {
      const io::h5::File f = io::h5::File::open(source.string());
      if (!computed_with(schema, f.root().read_string("config"), r)) continue;
    } catch (const io::h5::Error&) {
      continue;  // not a graindrag result: not adopted (the replica runs)
    }
    io::write_atomically(layout.result(r.id),
                         [&](const fs::path& tmp) { fs::copy_file(source, tmp, fs::copy_options::overwrite_existing); });
    ++adopted;
  }
  return adopted;
}

}  // namespace gd::sweep
