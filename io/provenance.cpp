#include "io/provenance.hpp"

#include <array>
#include <sys/utsname.h>

#include <ctime>
#include <fstream>

namespace gd::io {

// The commit the binary is built from: the build directory's commit.cpp, written by io/commit.cmake.
extern const char* const kCommit;

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(':');
    if (line.starts_with("model name") && colon != std::string::npos) {
      const auto begin = line.find_first_not_of(" \t", colon + 1);
      return begin == std::string::npos ? "unknown" : line.substr(begin);
    }
  }
  return "unknown";
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[sizeof "2024-05-01T12:00:00Z"];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace

std::string host_name() {
  utsname u{};
  return uname(&u) == 0 ? u.nodename : "unknown";
}

std::string_view project_version() { return GRAINDRAG_VERSION; }

Provenance current_provenance() { return {GRAINDRAG_VERSION, kCommit, cpu_model(), now_utc(), host_name()}; }

void write_provenance(h5::Group root, const Provenance& p, std::string_view resolved_config_toml, std::uint64_t seed) {
  const h5::Group g = root.group("/provenance");
  g.set_attr("version", p.version);
  g.set_attr("commit", p.commit);
  g.set_attr("cpu_model", p.cpu_model);
  g.set_attr("date_utc", p.date_utc);
  g.set_attr("host", p.host);
  g.set_attr("seed", seed);
  const std::array<h5::Group::NamedUnit, 1> units{{{"seed", "1"}}};
  g.set_units(units);
  root.write_string("/config", resolved_config_toml);
}

}  // namespace gd::io
