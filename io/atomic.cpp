#include "io/atomic.hpp"

#include <fcntl.h>
#include <signal.h>
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>
#include <system_error>

#include "io/provenance.hpp"  // host_name

namespace gd::io {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& what, const fs::path& path, int error = errno) {
  throw std::system_error(error, std::generic_category(), what + " " + path.string());
}

void sync(const fs::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) fail("write_atomically: cannot open for fsync", path);
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    fail("write_atomically: fsync failed for", path, error);
  }
  ::close(fd);
}

std::string temporary_prefix(const fs::path& target) { return fmt::format(".{}.tmp.", target.filename().string()); }

// The writer's machine, short: a pid says whether a writer is alive only on the machine that runs it (shards of
// one sweep directory on several nodes).
std::string machine_tag() {
  static const std::string tag = fmt::format("{:08x}", std::hash<std::string>{}(host_name()) & 0xffffffffu);
  return tag;
}

fs::path temporary_beside(const fs::path& target) {
  static std::atomic<unsigned long> counter{0};
  return target.parent_path() /
         fmt::format("{}{}.{}.{}", temporary_prefix(target), ::getpid(), counter++, machine_tag());
}

}  // namespace

bool is_temporary_of(const fs::path& target, std::string_view name) {
  return name.starts_with(temporary_prefix(target));
}

std::size_t remove_temporaries_of_dead_writers(const fs::path& target) {
  const std::string prefix = temporary_prefix(target);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::size_t removed = 0;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const std::string rest = name.substr(prefix.size());  // "<pid>.<n>.<machine>"
    const std::size_t machine = rest.find('.', rest.find('.') + 1);
    if (machine == std::string::npos || rest.substr(machine + 1) != machine_tag()) continue;  // not ours to judge
    long pid = 0;
    try {
      pid = std::stol(rest.substr(0, rest.find('.')));
    } catch (const std::exception&) {
      continue;
    }
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) removed += fs::remove(e.path(), ec);
  }
  return removed;
}

void write_atomically(const fs::path& target, const std::function<void(const fs::path& tmp)>& write) {
  if (target.filename().empty()) fail("write_atomically: not a file name:", target, EINVAL);
  const fs::path tmp = temporary_beside(target);
  try {
    write(tmp);
    // Fault injection for the tests (tests/test_sweep_kill.cpp): the process writing a target whose path ends in
    // this text dies with its temporary written and not renamed, as a kill at the worst moment of the write would.
    if (const char* end = std::getenv("GRAINDRAG_TEST_KILL_WRITING"); end && *end && target.string().ends_with(end))
      ::raise(SIGKILL);
    sync(tmp, O_RDONLY);
    if (::rename(tmp.c_str(), target.c_str()) != 0)
      fail("write_atomically: cannot rename " + tmp.string() + " to", target);
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  sync(dir, O_RDONLY | O_DIRECTORY);
}

std::string cannot_write_beside(const fs::path& target) {
  const fs::path probe = temporary_beside(target);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return std::system_category().message(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return "";
}

void write_text_atomically(const fs::path& target, std::string_view text) {
  write_atomically(target, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) fail("write_text_atomically: cannot write", tmp);
  });
}

}  // namespace gd::io
