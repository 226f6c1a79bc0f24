#include "sweep/result_read.hpp"

#include <stdexcept>

#include "replica/keys.hpp"

namespace gd::sweep {

namespace fs = std::filesystem;
namespace result = replica::result;
namespace rf = result::fields;

Result read_result(const fs::path& file, const PlannedReplica& planned) {
  const auto damaged = [&](const std::string& what) {
    throw std::runtime_error(file.string() + ": " + what + " (a damaged result: the sweep runs its replica again)");
  };
  const io::h5::File f = io::h5::File::open(file.string());
  const io::h5::Group root = f.root();
  if (!root.exists("config") || !root.exists("provenance")) damaged("no config or provenance");
  if (!computed_with(replica::replica_schema(), root.read_string("config"), planned))
    throw std::runtime_error(file.string() + " was computed with another config than the manifest's " + planned.id);
  Result r;
  const io::h5::Group summary = root.open_group(result::group::summary);
  for (std::size_t q = 0; q < kQuantities.size(); ++q) r.values[q] = summary.attr_f64(kQuantities[q].source.name);
  const io::h5::Group profiles = root.open_group(result::group::profiles);
  for (std::size_t p = 0; p < kProfiles.size(); ++p) {
    r.profiles[p] = profiles.read<double>(kProfiles[p].name);
    if (r.profiles[p].empty() || r.profiles[p].size() != r.profiles[0].size())
      damaged("profiles/" + std::string(kProfiles[p].name) + " does not have one value per bin of profiles/phi");
  }
  r.has_fields = root.exists(result::group::fields);
  if (r.has_fields) {
    const io::h5::Group fields = root.open_group(result::group::fields);
    r.x = fields.read<double>(rf::x.name);
    r.y = fields.read<double>(rf::y.name);
    // Counts are integers since the H5MD notation came in, doubles before.
    for (std::size_t k = 0; k < kFields.size(); ++k) {
      io::h5::Dims grid;
      r.fields[k] = fields.read_reals(kFields[k].name, &grid);
      if (k == 0) r.grid = grid;
      if (grid != r.grid || grid.size() != 2 || grid[0] != r.y.size() || grid[1] != r.x.size())
        damaged("fields/" + std::string(kFields[k].name) + " is not on the grid of fields/y by fields/x");
    }
    r.vx = fields.read<double>(rf::vx.name);
    r.vy = fields.read<double>(rf::vy.name);
    if (r.vx.size() != r.fields[0].size() || r.vy.size() != r.fields[0].size())
      damaged("fields/vx or fields/vy is not on the grid of fields/y by fields/x");
  }
  const io::h5::Group provenance = root.open_group("provenance");
  r.build = provenance.attr_str("version") + " " + provenance.attr_str("commit");
  return r;
}

std::optional<Result> whole_result(const fs::path& file, const PlannedReplica& planned) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  try {
    return read_result(file, planned);
  } catch (const std::runtime_error&) {  // io::h5::Error included: not an HDF5 file, or not one of ours
    return std::nullopt;
  }
}

}  // namespace gd::sweep
