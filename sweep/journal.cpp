#include "sweep/journal.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <fstream>
#include <system_error>

#include "io/provenance.hpp"
#include "sweep/text.hpp"

namespace gd::sweep {

namespace fs = std::filesystem;

namespace {

double unix_time() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

Journal::Journal(const fs::path& dir, std::string_view command) {
  const fs::path file = dir / fmt::format("{}.{}.log", io::host_name(), ::getpid());
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "cannot open the journal " + file.string());
  record("start", "-", 0, 0, command);
}

Journal::~Journal() { ::close(fd_); }

void Journal::record(std::string_view event, std::string_view id, double particle_steps, double wall_seconds,
                     std::string_view note) {
  const std::string line = fmt::format("{:.3f}\t{}\t{}\t{}\t{:.3f}\t{}\n", unix_time(), event, id,
                                       real_text(particle_steps), wall_seconds, one_field(std::string(note)));
  const std::lock_guard<std::mutex> hold(mutex_);
  // One write per line: with O_APPEND it lands whole at the end of the file.
  if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()) || ::fdatasync(fd_) != 0)
    throw std::system_error(errno, std::generic_category(), "cannot append to the journal");
}

std::vector<JournalEntry> read_journal(const fs::path& dir) {
  std::vector<JournalEntry> all;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() != ".log") continue;
    std::ifstream in(e.path());
    // Only lines the newline ends: a line a crash cut short may still split into six fields.
    for (std::string line; std::getline(in, line) && !in.eof();) {
      const std::vector<std::string> f = split_tabs(line);
      if (f.size() != 6) continue;  // a damaged line
      try {
        all.push_back({std::stod(f[0]), e.path().stem().string(), f[1], f[2], parse_real(f[3]), std::stod(f[4]), f[5]});
      } catch (const std::exception&) {
        // Likewise: a damaged line is not an event.
      }
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const JournalEntry& a, const JournalEntry& b) {
    return a.time != b.time ? a.time < b.time : a.process < b.process;
  });
  return all;
}

}  // namespace gd::sweep
