#pragma once
// Results made elsewhere, taken into a sweep directory: the committed digests of a campaign that sessions run
// in slices (results/paper), or the results of another directory of the same plan. A result is adopted only
// where the directory has none that is whole, and only if it is whole itself and was computed with the resolved
// config the manifest plans for that replica (the same hash): it then counts as done, and aggregate reads it.
// (computed_with, plan.hpp: a result made before a key was added still counts).
#include <cstddef>
#include <filesystem>

#include "sweep/layout.hpp"
#include "sweep/plan.hpp"

namespace gd::sweep {

// Looks for FROM/<replica id>.h5; copies each one adopted atomically. Returns how many were adopted.
std::size_t adopt_results(const Layout& layout, const PlanTable& table, const std::filesystem::path& from);

}  // namespace gd::sweep
