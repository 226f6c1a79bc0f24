#pragma once
// Every config key of a replica, declared once (replica/keys.cpp): its name, default (the paper's value), units,
// allowed values, help, and the member of ReplicaSpec it fills.
#include "config/config.hpp"
#include "config/schema.hpp"
#include "replica/spec.hpp"

namespace gd::replica {

const cfg::Schema& replica_schema();

// The spec of a config: each key's value in its member, nothing checked across keys (to_spec does that).
ReplicaSpec spec_of(const cfg::Config& config);

}  // namespace gd::replica
