#pragma once
// The completion journal: what each process did to a sweep directory, one line per event, appended as it
// happens and never rewritten. Each process has its own file (journal/<host>.<pid>.log), so that appends
// from several machines never interleave. `status` reads it for throughput; the tests read it to show that
// no bed was settled and no replica finished twice.
//
// Line: unix time (s), event, id, particle-steps, wall seconds, note; tab-separated. Events: "start" (a
// process began; note: its command), "settled" (a bed file was written), "completed" (a result file was
// written), "failed" (note: the message).
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace gd::sweep {

struct JournalEntry {
  double time = 0;
  std::string process;  // the file's name: <host>.<pid>
  std::string event, id;
  double particle_steps = 0, wall_seconds = 0;
  std::string note;
};

class Journal {
 public:
  Journal(const std::filesystem::path& dir, std::string_view command);
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  ~Journal();
  // Appends one line and syncs it to disk. Safe from several threads.
  void record(std::string_view event, std::string_view id, double particle_steps = 0, double wall_seconds = 0,
              std::string_view note = "");

 private:
  int fd_;
  std::mutex mutex_;
};

// Every entry of every process, sorted by time (then process, then line order).
std::vector<JournalEntry> read_journal(const std::filesystem::path& dir);

}  // namespace gd::sweep
