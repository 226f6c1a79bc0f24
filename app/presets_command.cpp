#include "app/presets_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/exit_codes.hpp"

namespace gd::app {

int presets_command() {
  namespace fs = std::filesystem;
  const fs::path dir = GRAINDRAG_CONFIG_DIR;
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  if (ec || files.empty()) {
    std::fprintf(stderr, "graindrag presets: no presets in %s\n", dir.string().c_str());
    return kFailed;
  }
  std::sort(files.begin(), files.end());
  std::size_t width = 0;
  for (const fs::path& f : files) width = std::max(width, f.string().size());
  for (const fs::path& f : files) {
    std::ifstream in(f);
    std::string line, about;
    bool sweep = false;
    while (std::getline(in, line)) {
      if (about.empty() && line.starts_with("#")) about = line.substr(line.find_first_not_of("# "));
      sweep = sweep || line.starts_with("[[grid]]") || line.starts_with("[axes]") || line.starts_with("of =");
    }
    std::printf("%-*s %-7s %s\n", static_cast<int>(width), f.string().c_str(), sweep ? "sweep" : "replica",
                about.c_str());
  }
  return kOk;
}

}  // namespace gd::app
