#pragma once
// A small schema for the config tests, shaped like the real one but independent of it.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "config/error.hpp"
#include "config/schema.hpp"

namespace gd::cfg::test {

inline const Schema& schema() {
  static const Schema s = Schema()
                              .integer("bed.grains", 1000, "Number of grains", Range::at_least(1))
                              .real("bed.width", 1.0, "m", "Container width", Range::above(0))
                              .reals("bed.diameters", {0.003, 0.0034}, "m", "Grain diameters", Range::above(0))
                              .choice("intruder.shape", "circle", {"circle", "half-circle", "inverted-half-circle"},
                                      "Outline of the intruder")
                              .real("intruder.depth", 0.05, "m", "Depth of the intruder", Range::at_least(0))
                              .real("drag.speed", 1.0, "m/s", "Drag speed", Range::above(0))
                              .real("drag.distance", 0.5, "m", "Distance dragged", Range::above(0))
                              .real("time.dt", 1e-5, "s", "Time step", {0.0, 1e-3, false, true})
                              .boolean("output.compress", true, "Compress the datasets")
                              .text("output.label", "run", "Free text")
                              .integer("seed", 1, "Random seed", Range::at_least(0));
  return s;
}

inline std::filesystem::path data(const std::string& name) {
  return std::filesystem::path(GRAINDRAG_SOURCE_DIR) / "tests/data/config" / name;
}

// The Error that f throws; fails the test if it throws nothing.
inline Error error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no gd::cfg::Error thrown";
  return Error("", "", "");
}

}  // namespace gd::cfg::test
