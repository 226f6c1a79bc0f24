#pragma once
// The configuration boundary of a replica: the declared keys (keys.hpp), their translation into a ReplicaSpec,
// and the checks that involve several keys at once.
#include <string>
#include <string_view>
#include <vector>

#include "config/config.hpp"
#include "replica/keys.hpp"

namespace gd::replica {

// Throws cfg::Error naming source, the key and what is allowed when values are inconsistent
// (an intruder above the surface or below the floor, a drag into the far wall, ...).
// drag = false (graindrag settle): the checks that concern only the drag and its measurements are left out.
ReplicaSpec to_spec(const cfg::Config& config, std::string_view source, bool drag = true);

// Every key at its default: the paper's scene (for programs and tests that set up a scene without a config).
const ReplicaSpec& default_spec();

// Keys whose values decide the settled bed: all but the drag and its measurements. A bed is reused only by a
// run that agrees with it on every one of them.
bool decides_bed(std::string_view key);
// Those that decide a shared bed (bed.shared, settled without the intruder): all those but the intruder's.
bool decides_shared_bed(std::string_view key);

// The first bed-deciding key (of a shared bed if `shared`) on which two configs differ, or "" when they agree.
std::string first_bed_difference(const cfg::Config& a, const cfg::Config& b, bool shared = false);

// The values of the keys that decide a shared bed, one "key = value" line each: what names it.
std::string shared_bed_text(const cfg::Config& c);

}  // namespace gd::replica
