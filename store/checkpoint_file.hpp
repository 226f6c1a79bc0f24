#pragma once
// A replica's whole state at a checkpoint boundary: grains (with their last forces), intruder, clock,
// accumulators, frames taken so far. Written atomically; read back, the replica continues bit for bit.
#include <filesystem>
#include <functional>
#include <optional>

#include "config/config.hpp"
#include "replica/replica.hpp"
#include "store/mismatch.hpp"

namespace gd::store {

void write_checkpoint(const std::filesystem::path& path, const replica::ReplicaState& state, const cfg::Config& config);
// Refuses (Mismatch) a file that is not a checkpoint, or one written by a run with a different resolved config.
replica::ReplicaState read_checkpoint(const std::filesystem::path& path, const cfg::Config& config);

// Runs r to its next Stop::Settled or Stop::Done, writing its state to `checkpoint` (when given) at every
// checkpoint boundary on the way, and calling `written` after each write.
replica::Replica::Stop advance_checkpointed(replica::Replica& r, const std::optional<std::filesystem::path>& checkpoint,
                                   const cfg::Config& config, const replica::ProgressFn& progress = {},
                                   const std::function<void()>& written = {});

}  // namespace gd::store
