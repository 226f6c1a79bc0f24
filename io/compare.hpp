#pragma once
// "Same inputs, same seed, bit-identical results": compares two HDF5 files outside their provenance.
#include <filesystem>
#include <string>
#include <vector>

namespace gd::io {

// True when both files hold the same groups and datasets with the same types, dims, bytes and attributes,
// apart from the group /provenance and attributes whose names are in `ignored_attributes` (on any object).
// Otherwise `first_difference`, if given, says where (in sorted-name order) and how they differ.
// Throws h5::Error if a file cannot be read.
bool same_except_provenance(const std::filesystem::path& a, const std::filesystem::path& b,
                            const std::vector<std::string>& ignored_attributes = {},
                            std::string* first_difference = nullptr);

}  // namespace gd::io
