#pragma once
// A bed's or checkpoint's contents are input like a config: checked on load, so that a damaged or hand-edited
// file is refused (a Mismatch: exit 2, naming the file and what is wrong) instead of blowing up, crashing or
// writing a result with NaN in it.
#include <filesystem>
#include <optional>
#include <string>

#include "engine/intruder.hpp"
#include "engine/particles.hpp"
#include "replica/replica.hpp"

namespace gd::store {

// Finite state; positive radii, masses and moments of inertia; ids 0 .. n-1 each once; every centre inside the
// container (0 <= x <= width, y >= 0); no two grains overlapping by more than max_overlap of their radii's sum;
// a finite intruder of positive radius (if there is one); and, once settled (`settle` given), a finite, positive surface height.
void check_contents(const std::filesystem::path& path, const Particles& p, const std::optional<Intruder>& in,
                    const replica::SettleReport* settle, double width, double max_overlap);

// A checkpoint without the intruder it must hold (only a shared bed, bed.shared, settles without one).
[[noreturn]] void no_intruder(const std::filesystem::path& path);

// The Mismatch for a bed or checkpoint whose contents are wrong: names the file and `what`.
[[noreturn]] void damaged(const std::filesystem::path& path, const std::string& what);

}  // namespace gd::store
