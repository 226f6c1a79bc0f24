#include "sweep/adopt.hpp"

#include "io/atomic.hpp"
#include "io/h5.hpp"
#include "sweep/result_read.hpp"

namespace gd::sweep {

namespace fs = std::filesystem;

std::size_t adopt_results(const Layout& layout, const PlanTable& table, const fs::path& from) {
  std::size_t adopted = 0;
  for (const PlannedReplica& r : table.replicas) {
    const fs::path source = from / (r.id + ".h5");
    // A source that is not a whole result of r is not adopted: the replica runs.
    if (is_result_of(layout.result(r.id), r) || !is_result_of(source, r)) continue;
    io::write_atomically(layout.result(r.id),
                         [&](const fs::path& tmp) { fs::copy_file(source, tmp, fs::copy_options::overwrite_existing); });
    ++adopted;
  }
  return adopted;
}

}  // namespace gd::sweep
