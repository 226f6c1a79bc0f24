#pragma once
// A settled bed on disk: every grain's state, the held intruder, the settling report, and the resolved
// config that made it, so that a later run can check it is reusing the right bed.
#include <filesystem>

#include "config/config.hpp"
#include "replica/replica.hpp"
#include "store/mismatch.hpp"

namespace gd::store {

void write_bed(const std::filesystem::path& path, const replica::Bed& bed, const cfg::Config& config);
// Reads the bed and refuses it (Mismatch) unless it is a bed settled with the same values of every
// bed-deciding key (the message then names the key and both values).
replica::Bed read_bed(const std::filesystem::path& path, const cfg::Config& run_config);

}  // namespace gd::store
