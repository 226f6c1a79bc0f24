#include "layout.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <string_view>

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
  for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    const bool ours = name == "manifest.tsv" || name == "base.toml" || name == "results.csv" || name == "results.h5" ||
                      name.starts_with(".manifest.tsv.tmp.") || name.starts_with(".base.toml.tmp.") ||
                      name.starts_with(".results.csv.tmp.") || name.starts_with(".results.h5.tmp.") ||
                      std::find(kSubdirectories.begin(), kSubdirectories.end(), name) != kSubdirectories.end();
    if (!ours) return true;
  }
  return false;
}

void remove_stale_temporaries(const fs::path& target) {
  const std::string prefix = fmt::format(".{}.tmp.", target.filename().string());
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(target.parent_path(), ec))
    if (e.path().filename().string().starts_with(prefix)) fs::remove(e.path(), ec);
}

}  // namespace gd::sweep
