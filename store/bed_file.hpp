#pragma once
// A settled bed on disk: every grain's state, the held intruder, the settling report, and the resolved
// config that made it, so that a later run can check it is reusing the right bed.
#include <filesystem>
#include <stdexcept>

#include "config/config.hpp"
#include "replica.hpp"

namespace gd::store {

// A bed that does not belong to the run asking for it (its message names the key and both values).
class BedMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void write_bed(const std::filesystem::path& path, const Bed& bed, const cfg::Config& config);
// Reads the bed and refuses it unless it was settled with the same values of every bed-deciding key.
Bed read_bed(const std::filesystem::path& path, const cfg::Config& run_config);

}  // namespace gd::store
