#pragma once
// What the sweep takes from one replica's result file, read one way for every command: `aggregate` reads the table's
// numbers with it, and a result counts as done (census, jobs, adopt) only if it reads whole and was computed with
// its replica's config. So a truncated, emptied, hand-edited or misplaced result is run again instead of being
// reported done and then refused by the aggregate.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/h5.hpp"
#include "replica/result_schema.hpp"
#include "sweep/plan.hpp"

namespace gd::sweep {

inline constexpr auto& kQuantities = replica::result::kTableQuantities;
inline constexpr std::array<replica::result::Field, 4> kProfiles{
    replica::result::profiles::phi, replica::result::profiles::lift, replica::result::profiles::drag,
    replica::result::profiles::contacts};
inline constexpr std::array<replica::result::Field, 3> kFields{
    replica::result::fields::number_density, replica::result::fields::packing_fraction, replica::result::fields::count};
inline constexpr std::size_t kCount = 2;  // the grain counts, which weight the velocities
static_assert(kFields[kCount].name == replica::result::fields::count.name);

struct Result {
  std::array<double, kQuantities.size()> values;
  std::array<std::vector<double>, kProfiles.size()> profiles;
  std::vector<double> x, y;
  io::h5::Dims grid;  // [y][x]
  std::array<std::vector<double>, kFields.size()> fields;
  std::vector<double> vx, vy;
  bool has_fields = true;  // a digest (results/paper) may keep only the summary and profiles
  std::string build;       // graindrag's version and commit that computed it
};

// The result `file` of `planned`; a std::runtime_error naming the file if it is not one, whole.
Result read_result(const std::filesystem::path& file, const PlannedReplica& planned);

// The result, or nullopt if `file` is not a whole result of `planned`.
std::optional<Result> whole_result(const std::filesystem::path& file, const PlannedReplica& planned);

// Whether `file` is a whole result of `planned`: what marks a replica done.
inline bool is_result_of(const std::filesystem::path& file, const PlannedReplica& planned) {
  return whole_result(file, planned).has_value();
}

}  // namespace gd::sweep
