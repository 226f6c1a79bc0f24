#pragma once
// Running small replicas in the tests, in process.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "config/load.hpp"
#include "replica/replica.hpp"
#include "replica/schema.hpp"

namespace gd::test {

using namespace gd::replica;  // the tests speak of the replica's specs and results unqualified

inline std::filesystem::path source_path(const std::string& rel) { return std::filesystem::path(GRAINDRAG_SOURCE_DIR) / rel; }

inline cfg::Config small_config(const std::vector<std::string>& sets = {}) {
  return cfg::load(replica_schema(), source_path("tests/data/replica/small.toml"), sets);
}

// A fresh directory for one test's files; ctest runs tests in parallel processes, hence the pid.
inline std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("graindrag-test-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// Runs to the end; calls on_event(replica, stop) after every event (return true to stop early).
template <class F>
void run_to_end(Replica& r, F&& on_event) {
  for (;;) {
    const Replica::Stop s = r.advance();
    if (on_event(r, s)) return;
    if (s == Replica::Stop::Done) return;
  }
}
inline void run_to_end(Replica& r) {
  run_to_end(r, [](Replica&, Replica::Stop) { return false; });
}

}  // namespace gd::test
