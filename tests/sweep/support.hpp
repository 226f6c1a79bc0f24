#pragma once
// Running the graindrag binary in the sweep tests, and reading what a sweep directory holds.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "../replica_support.hpp"
#include "sweep/journal.hpp"

namespace gd::test {

inline const std::string kGraindrag = std::string(GRAINDRAG_BINARY_DIR) + "/graindrag";
inline const std::filesystem::path kSmallSweep = source_path("tests/sweep/small.toml");

inline std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  int status;  // the exit status, -1 if killed
  std::string out, err;
};

// `graindrag <args>` through the shell, stdout and stderr captured apart.
inline Outcome graindrag(const std::string& args) {
  char err_file[] = "/tmp/graindrag-test-err-XXXXXX";
  const int fd = mkstemp(err_file);
  ::close(fd);
  FILE* p = popen((kGraindrag + " " + args + " 2>" + err_file).c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int st = pclose(p);
  Outcome o{WIFEXITED(st) ? WEXITSTATUS(st) : -1, out, text_of(err_file)};
  std::filesystem::remove(err_file);
  return o;
}

// The sweep of tests/sweep/small.toml on one thread, uninterrupted: what every other way of running it must
// reproduce. ctest makes it afresh once per run (fixture sweep_reference); run by hand, a test makes it if
// it is missing. Read only.
inline std::filesystem::path reference() {
  const std::filesystem::path dir = GRAINDRAG_SWEEP_REFERENCE;
  if (!std::filesystem::exists(dir / "results.csv")) {
    const Outcome o = graindrag("sweep " + kSmallSweep.string() + " --dir " + dir.string() + " --threads 1");
    EXPECT_EQ(o.status, 0) << o.err;
  }
  return dir;
}

// How many times the journal records `event` for each id.
inline std::map<std::string, int> journal_count(const std::filesystem::path& dir, const std::string& event) {
  std::map<std::string, int> n;
  for (const sweep::JournalEntry& e : sweep::read_journal(dir / "journal"))
    if (e.event == event) ++n[e.id];
  return n;
}

}  // namespace gd::test
