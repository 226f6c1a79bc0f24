// Atomic writes: a file is seen whole or not at all, by readers during the write and after a crash.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <set>
#include <stdexcept>
#include <thread>

#include "io/atomic.hpp"
#include "io/h5.hpp"
#include "tests/test_io_support.hpp"

namespace gd::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(IoAtomic, TextAppearsWithItsContentAndNoTemporaryRemains) {
  const fs::path dir = scratch_dir(), target = dir / "summary.txt";
  io::write_text_atomically(target, "first\n");
  io::write_text_atomically(target, "second\n");
  EXPECT_EQ(file_bytes(target), "second\n");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"summary.txt"});
}

TEST(IoAtomic, TheTemporaryIsAHiddenSiblingNamedAfterTargetAndProcess) {
  const fs::path dir = scratch_dir(), target = dir / "replica.h5";
  fs::path seen;
  io::write_atomically(target, [&](const fs::path& tmp) {
    seen = tmp;
    io::h5::File f = io::h5::File::create(tmp);
    const std::vector<double> x{1.5, 2.5};
    f.root().write("x", x, {2}, "m");
    f.close();
  });
  EXPECT_EQ(seen.parent_path(), dir);
  EXPECT_TRUE(seen.filename().string().starts_with(".replica.h5.tmp." + std::to_string(getpid()) + ".")) << seen;
  EXPECT_FALSE(fs::exists(seen));
  EXPECT_EQ(io::h5::File::open(target).root().read<double>("x"), (std::vector<double>{1.5, 2.5}));
}

struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

TEST(IoAtomic, AThrowingWriterLeavesTheTargetUntouchedAndNoTemporary) {
  const fs::path dir = scratch_dir(), target = dir / "checkpoint.txt";
  io::write_text_atomically(target, "old and complete\n");
  EXPECT_THROW(io::write_atomically(target,
                                    [](const fs::path& tmp) {
                                      std::ofstream(tmp) << "new but only half";
                                      throw Interrupted("disk on fire");
                                    }),
               Interrupted);
  EXPECT_EQ(file_bytes(target), "old and complete\n");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"checkpoint.txt"});

  // Nor does a writer that throws before creating anything leave a trace, or create the target.
  const fs::path fresh = dir / "fresh.txt";
  EXPECT_THROW(io::write_atomically(fresh, [](const fs::path&) { throw Interrupted("before any byte"); }), Interrupted);
  EXPECT_FALSE(fs::exists(fresh));
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"checkpoint.txt"});
}

TEST(IoAtomic, AWriterThatWritesNothingIsAnError) {
  const fs::path dir = scratch_dir();
  EXPECT_THROW(io::write_atomically(dir / "x", [](const fs::path&) {}), std::system_error);
  EXPECT_TRUE(names_in(dir).empty());
}

// A slow write of `blocks` MiB all holding one letter, so that a kill lands in the middle of it.
constexpr std::size_t block = 1 << 20, blocks = 8;

void write_generation(const fs::path& target, int generation) {
  io::write_atomically(target, [&](const fs::path& tmp) {
    const std::string data(block, static_cast<char>('A' + generation % 26));
    std::ofstream out(tmp, std::ios::binary);
    for (std::size_t b = 0; b < blocks; ++b) {
      out.write(data.data(), static_cast<std::streamsize>(data.size()));
      out.flush();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
}

// The letter of a whole generation, or 0 for anything else (short, mixed).
char whole_generation(const fs::path& path) {
  const std::string bytes = file_bytes(path);
  if (bytes.size() != block * blocks) return 0;
  return bytes.find_first_not_of(bytes[0]) == std::string::npos ? bytes[0] : 0;
}

// A child that rewrites `target` for ever, killed by the parent in the middle of a write.
class Writer {
 public:
  explicit Writer(const fs::path& target) : pid_(fork()) {
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive a test process that died
      for (int g = 0;; ++g) write_generation(target, g);
    }
  }
  ~Writer() { kill(); }
  pid_t pid() const { return pid_; }
  void kill() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_;
};

// The temporary files of the writer process `writer` and their sizes.
std::vector<std::pair<fs::path, std::uintmax_t>> temporaries(const fs::path& dir, pid_t writer) {
  const std::string prefix = ".target.tmp." + std::to_string(writer) + ".";
  std::vector<std::pair<fs::path, std::uintmax_t>> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::error_code ec;
    const auto size = fs::file_size(e.path(), ec);
    if (!ec && e.path().filename().string().starts_with(prefix)) out.emplace_back(e.path(), size);
  }
  return out;
}

// True once the writer is between one block and half of the data into a write.
bool mid_write(const fs::path& dir, pid_t writer) {
  for (const auto& [path, size] : temporaries(dir, writer))
    if (size >= block && size <= block * blocks / 2) return true;
  return false;
}

// Waits up to a minute for `ready`, checking that every look at `target` sees a whole generation or nothing;
// `last` is the generation seen last.
template <class Ready>
bool watch(const fs::path& target, std::set<char>& seen, Ready ready, char* last = nullptr) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(target)) {
      const char g = whole_generation(target);
      if (g == 0) {
        ADD_FAILURE() << "a reader saw a partial file";
        return false;
      }
      seen.insert(g);
      if (last) *last = g;
    }
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ADD_FAILURE() << "timed out";
  return false;
}

TEST(IoAtomic, KilledDuringTheFirstWriteLeavesNoTarget) {
  const fs::path dir = scratch_dir(), target = dir / "target";
  Writer writer(target);
  std::set<char> seen;
  ASSERT_TRUE(watch(target, seen, [&] { return mid_write(dir, writer.pid()); }));
  writer.kill();
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(seen.empty());
}

TEST(IoAtomic, KilledMidWriteLeavesTheLastWholeFileAndReadersNeverSeeHalfOfOne) {
  const fs::path dir = scratch_dir(), target = dir / "target";
  Writer writer(target);
  std::set<char> seen;
  ASSERT_TRUE(watch(target, seen, [&] { return seen.size() >= 3; }));  // three generations replaced whole
  char last = 0;
  ASSERT_TRUE(watch(target, seen, [&] { return mid_write(dir, writer.pid()); }, &last));
  const pid_t pid = writer.pid();
  writer.kill();

  const char survivor = whole_generation(target);
  EXPECT_NE(survivor, 0) << "the target is not a whole generation after the kill";
  // The newest whole one: the last one seen or one after it (a reader may have missed some; the letters cycle
  // through 26, so "after" is counted round the cycle, and a slow machine may see it wrap).
  EXPECT_LT((survivor - last + 26) % 26, 13) << "survivor " << survivor << ", last seen " << last;
  // The kill did land mid-write: the dead writer's half-written temporary is still there.
  const auto left = temporaries(dir, pid);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_LT(left.front().second, block * blocks);
}

// Temporaries left by killed writers (their pid no longer runs) are removed; a running writer's are not, nor
// another machine's (a pid names a process on its own machine only: shards on several nodes share a directory).
TEST(Atomic, TemporariesOfDeadWritersAreRemovedThoseOfLiveOnesKept) {
  const auto dir = std::filesystem::temp_directory_path() / ("graindrag-test-stale-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto target = dir / "r.h5";
  pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);  // a pid that ran and is gone
  std::string machine;  // this machine's tag, the last part of a temporary's name
  io::write_atomically(dir / "seen", [&](const std::filesystem::path& tmp) {
    machine = tmp.filename().string().substr(tmp.filename().string().rfind('.') + 1);
    std::ofstream(tmp) << "x";
  });
  ASSERT_EQ(machine.size(), 8u);
  const std::string elsewhere = machine == "00000000" ? "00000001" : "00000000";
  const auto stale = dir / (".r.h5.tmp." + std::to_string(dead) + ".0." + machine);
  const auto live = dir / (".r.h5.tmp." + std::to_string(getpid()) + ".3." + machine);
  const auto other_machine = dir / (".r.h5.tmp." + std::to_string(dead) + ".1." + elsewhere);
  const auto other = dir / (".q.h5.tmp." + std::to_string(dead) + ".0." + machine);
  for (const auto& f : {stale, live, other_machine, other}) std::ofstream(f) << "x";
  EXPECT_EQ(io::remove_temporaries_of_dead_writers(target), 1u);
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(live));
  EXPECT_TRUE(std::filesystem::exists(other_machine));
  EXPECT_TRUE(std::filesystem::exists(other));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gd::test
