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

// Whether key's value decides the settled bed of config c: every key but the drag's and its measurements', and
// the sleep's thresholds only when the bed sleeps while it settles (settle.sleep); with `shared` (bed.shared,
// settled without the intruder) the intruder's keys neither. A bed is reused only by a run that agrees with it on
// every one of them.
bool decides_bed(const cfg::Config& c, std::string_view key, bool shared = false);
// Those keys with their values, one "key = value" line each: what names a bed.
std::string bed_text(const cfg::Config& c, bool shared = false);

// The first bed-deciding key (of a shared bed if `shared`) on which two configs differ, or "" when they agree.
std::string first_bed_difference(const cfg::Config& a, const cfg::Config& b, bool shared = false);

}  // namespace gd::replica
