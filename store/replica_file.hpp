#pragma once
// The result of one replica: resolved config and provenance, /summary, /settle, /timeseries, /profiles,
// /fields and the snapshots (H5MD, with XDMF sidecars beside the file for ParaView and meshio).
#include <filesystem>

#include "config/config.hpp"
#include "replica/replica.hpp"
#include "replica/result_schema.hpp"

namespace gd::store {

// Attributes that change from run to run of the same inputs (timings): left out of bit-for-bit comparisons.
// (/settle's wall_seconds has /summary's name.)
inline const std::vector<std::string> kTimingAttributes{std::string(replica::result::summary::wall_seconds.name),
                                                        std::string(replica::result::settle::relax_wall_seconds.name)};

// The sidecars of a result with snapshots: `path` with the extension .xdmf (grains and intruder, io/xdmf.hpp) and
// .intruder.xdmf (the intruder alone).
std::filesystem::path xdmf_path(const std::filesystem::path& path);
std::filesystem::path intruder_xdmf_path(const std::filesystem::path& path);

// Writes `path` atomically and, when the replica took snapshots, its sidecars, just before the result is renamed
// into place: a result file always has them.
void write_replica(const std::filesystem::path& path, const replica::Replica& replica, const cfg::Config& config);

}  // namespace gd::store
