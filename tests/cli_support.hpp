#pragma once
// Running the graindrag binary from the tests.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "tests/replica_support.hpp"

namespace gd::test {

struct Outcome {
  int status;
  std::string err;
};

// A shell command's exit status (-1: killed by a signal) and standard output.
inline Outcome shell(const std::string& cmd) {
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

// graindrag ARGS: its exit status and what it printed on stderr.
inline Outcome graindrag(const std::string& args) {
  return shell(std::string(GRAINDRAG_BINARY_DIR) + "/graindrag " + args + " 2>&1 >/dev/null");
}

inline const std::string small = source_path("tests/data/replica/small.toml").string();

}  // namespace gd::test
