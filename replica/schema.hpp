#pragma once
// The configuration boundary of a replica: the declared keys (SI units, the paper's values as defaults),
// their translation into a ReplicaSpec, and the checks that involve several keys at once.
#include <string>
#include <string_view>
#include <vector>

#include "config/config.hpp"
#include "config/schema.hpp"
#include "spec.hpp"

namespace gd {

const cfg::Schema& replica_schema();

// Throws cfg::Error naming source, the key and what is allowed when values are inconsistent
// (an intruder above the surface or below the floor, a drag into the far wall, ...).
// drag = false (graindrag settle): the checks that concern only the drag and its measurements are left out.
ReplicaSpec to_spec(const cfg::Config& config, std::string_view source, bool drag = true);

// Keys whose values decide the settled bed: all but the drag and its measurements. A bed is reused only by a
// run that agrees with it on every one of them.
bool decides_bed(std::string_view key);

// The first bed-deciding key on which two configs differ, or "" when they agree.
std::string first_bed_difference(const cfg::Config& a, const cfg::Config& b);

}  // namespace gd
