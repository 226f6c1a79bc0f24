#pragma once
// Where a result came from. Everything that changes from run to run of the same inputs (date, host) lives
// in the file's /provenance group, so two results can be compared bit for bit outside it.
#include <cstdint>
#include <string>
#include <string_view>

#include "io/h5.hpp"

namespace gd::io {

struct Provenance {
  std::string version;    // the project's version
  std::string commit;     // git commit at build time, "-dirty" if tracked files had changes, or "unknown"
  std::string cpu_model;  // from /proc/cpuinfo, or "unknown"
  std::string date_utc;   // ISO 8601, e.g. 2024-05-01T12:00:00Z
  std::string host;
};

std::string_view project_version();
Provenance current_provenance();
std::string host_name();  // this machine's node name, or "unknown"

// Writes the group /provenance (the fields above and the seed as attributes) and the dataset /config
// holding the resolved configuration text; /config is part of the result, the rest is not.
void write_provenance(h5::Group root, const Provenance& provenance, std::string_view resolved_config_toml,
                      std::uint64_t seed);

}  // namespace gd::io
