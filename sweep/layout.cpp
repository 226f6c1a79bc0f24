#include "sweep/layout.hpp"

#include <algorithm>
#include <array>
#include <string_view>

#include "io/atomic.hpp"

namespace gd::sweep {

namespace fs = std::filesystem;

namespace {
constexpr std::array<std::string_view, 6> kSubdirectories{"beds",   "checkpoints", "results",
                                                          "failed", "locks",       "journal"};
}

void Layout::create_directories() const {
  for (std::string_view sub : kSubdirectories) fs::create_directories(dir_ / sub);
}

bool Layout::has_foreign_entries() const {
  const std::array<fs::path, 5> files{manifest(), base(), table_csv(), table_h5(), logs()};
  for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    const bool ours =
        std::any_of(files.begin(), files.end(),
                    [&](const fs::path& f) { return name == f.filename() || io::is_temporary_of(f, name); }) ||
        std::find(kSubdirectories.begin(), kSubdirectories.end(), name) != kSubdirectories.end();
    if (!ours) return true;
  }
  return false;
}

void Layout::remove_dead_writers_temporaries() const {
  for (const fs::path& f : {manifest(), base(), table_csv(), table_h5()}) io::remove_temporaries_of_dead_writers(f);
}

void remove_stale_temporaries(const fs::path& target) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(target.parent_path(), ec))
    if (io::is_temporary_of(target, e.path().filename().string())) fs::remove(e.path(), ec);
}

}  // namespace gd::sweep
