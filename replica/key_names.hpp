#pragma once
// The keys that code outside the configuration boundary names: a sweep's table has them as columns in every
// sweep (sweep/plan.cpp). replica/keys.cpp declares each, by these names, once with its default, units and range;
// tests/test_keys.cpp checks that each fills the member it stands for.
#include <string_view>

namespace gd::replica::key {

inline constexpr std::string_view seed = "seed";             // ReplicaSpec::seed
inline constexpr std::string_view shape = "intruder.shape";  // ReplicaSpec::shape
inline constexpr std::string_view speed = "drag.speed";      // ReplicaSpec::drag.speed
inline constexpr std::string_view depth = "intruder.depth";  // ReplicaSpec::depth

}  // namespace gd::replica::key
