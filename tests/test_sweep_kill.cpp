// A sweep killed with SIGKILL again and again (while a bed settles, while a replica is dragged, in the
// middle of writing a file, and at random moments) and resumed each time ends with the reference's table,
// byte for byte, no bed settled twice, no replica finished twice, and no temporary file left behind.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <thread>

#include "io/h5.hpp"
#include "sweep/support.hpp"

namespace gd::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

enum class Kind { Settling, Dragging, Writing, Random };
const char* name(Kind k) {
  return k == Kind::Settling   ? "settling"
         : k == Kind::Dragging ? "dragging"
         : k == Kind::Writing  ? "writing"
                               : "random";
}

pid_t start_sweep(const fs::path& dir, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execl(kGraindrag.c_str(), "graindrag", "sweep", kSmallSweep.c_str(), "--dir", dir.c_str(), "--threads", "2",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

bool running(pid_t pid) { return waitpid(pid, nullptr, WNOHANG) == 0; }

// Watches the directories a sweep writes into. A sweep announces what it is doing by its files: a bed
// checkpoint renamed into place means it is settling, a replica checkpoint that it is dragging, a
// temporary file being created that it is in the middle of a write.
class Watch {
 public:
  explicit Watch(const fs::path& dir) : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {
    for (const char* sub : {"beds", "checkpoints", "results"})
      inotify_add_watch(fd_, (dir / sub).c_str(), IN_CREATE | IN_MOVED_TO);
    dirs_ = {dir / "beds", dir / "checkpoints", dir / "results"};
  }
  ~Watch() { ::close(fd_); }

  struct Seen {
    Kind kind;
    fs::path file;  // empty if the process ended or the time passed first
  };
  // The first file within `timeout` that shows the process doing one of the `wanted` kinds of work.
  Seen wait_for(const std::set<Kind>& wanted, pid_t pid, std::chrono::duration<double> timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    alignas(inotify_event) char buf[8192];
    while (std::chrono::steady_clock::now() < deadline && running(pid)) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 20) <= 0) continue;
      const ssize_t n = read(fd_, buf, sizeof buf);
      for (ssize_t off = 0; off < n;) {
        const auto* e = reinterpret_cast<const inotify_event*>(buf + off);
        off += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
        const std::string file = e->len ? e->name : "";
        const fs::path dir = dirs_[static_cast<std::size_t>(e->wd - 1)];
        const bool in_checkpoints = dir.filename() == "checkpoints" && (e->mask & IN_MOVED_TO);
        const Kind kind = file.starts_with('.') && file.find(".tmp.") != std::string::npos && (e->mask & IN_CREATE)
                              ? Kind::Writing
                          : in_checkpoints && file.starts_with('b') ? Kind::Settling
                          : in_checkpoints && file.starts_with('r') ? Kind::Dragging
                                                                    : Kind::Random;
        if (wanted.contains(kind)) return {kind, dir / file};
      }
    }
    return {Kind::Random, ""};
  }

 private:
  int fd_;
  std::vector<fs::path> dirs_;
};

bool has_temporaries(const fs::path& dir) {
  for (const char* sub : {"beds", "checkpoints", "results"})
    for (const auto& e : fs::directory_iterator(dir / sub))
      if (e.path().filename().string().find(".tmp.") != std::string::npos) return true;
  return false;
}

TEST(SweepKill, ResumesAfterSigkillsToTheReferenceTable) {
  const fs::path ref = reference(), work = scratch("sweep-kill"), dir = work / "run", log = work / "log.txt";
  const unsigned seed = std::random_device{}();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> moment(0.3, 1.5);
  SCOPED_TRACE("random seed " + std::to_string(seed) + ", log " + log.string());

  std::map<Kind, int> hits;
  // The next kill: one during a drag until there has been one, once a bed exists or every other kind has
  // been hit (then the process is left alone until a drag shows, however slow the machine); otherwise the
  // kind hit least so far, settling only while a bed is unsettled.
  const auto next_kind = [&] {
    const bool settled = fs::exists(dir / "beds/b0000.h5") || fs::exists(dir / "beds/b0001.h5");
    const bool unsettled = !fs::exists(dir / "beds/b0000.h5") || !fs::exists(dir / "beds/b0001.h5");
    const bool others = hits[Kind::Settling] > 0 && hits[Kind::Writing] > 0 && hits[Kind::Random] > 0;
    if ((settled || others) && hits[Kind::Dragging] == 0) return Kind::Dragging;
    Kind best = Kind::Random;
    for (Kind k : {Kind::Writing, Kind::Settling, Kind::Random})
      if ((k != Kind::Settling || unsettled) && hits[k] < hits[best]) best = k;
    return best;
  };
  for (int kills = 0; kills < 20; ++kills) {
    const Kind kind = next_kind();
    const pid_t pid = start_sweep(dir, log);
    while (running(pid) && !fs::exists(dir / "manifest.tsv")) std::this_thread::sleep_for(2ms);
    // A random moment, and then for the other kinds the next file that shows the process doing what it
    // should be killed in; any kind not hit yet is taken as soon as it shows (the sweep is short and may
    // finish before the moment). The drags are too short to wait for a moment.
    std::set<Kind> unmet;
    for (Kind k : {Kind::Settling, Kind::Dragging, Kind::Writing})
      if (hits[k] == 0) unmet.insert(k);
    Watch watch(dir);
    Watch::Seen seen =
        watch.wait_for(unmet, pid, std::chrono::duration<double>(kind == Kind::Dragging ? 0 : moment(rng)));
    if (seen.file.empty() && kind != Kind::Random) {
      unmet.insert(kind);
      seen = watch.wait_for(kind == Kind::Dragging ? std::set<Kind>{Kind::Dragging} : unmet, pid, 300s);
    }
    const bool killed = kill(pid, SIGKILL) == 0 && (seen.kind == Kind::Random || !seen.file.empty());
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFSIGNALED(status)) {  // the sweep finished before the moment came
      std::ofstream(log, std::ios::app) << "=== finished while waiting to kill (" << name(kind) << ")\n";
      break;
    }
    ASSERT_TRUE(killed);
    // What the process was doing when it died, from what it left.
    const std::string id = seen.file.stem().string();
    const bool confirmed = seen.kind == Kind::Random ||
                           (seen.kind == Kind::Writing && fs::exists(seen.file)) ||  // the write never completed
                           (seen.kind == Kind::Settling && !fs::exists(dir / "beds" / (id + ".h5"))) ||
                           (seen.kind == Kind::Dragging && !fs::exists(dir / "results" / (id + ".h5")));
    if (confirmed) ++hits[seen.kind];
    if (confirmed && seen.kind == Kind::Dragging) {
      // The dead process holds no lock, and its replica shows as checkpointed.
      const Outcome status = graindrag("status " + dir.string());
      std::smatch m;
      ASSERT_TRUE(std::regex_search(status.out, m, std::regex(R"((\d+) running, (\d+) checkpointed)"))) << status.out;
      EXPECT_EQ(m[1], "0") << status.out;
      EXPECT_NE(m[2], "0") << status.out;
    }
    std::ofstream(log, std::ios::app) << "=== killed (" << name(seen.kind) << (confirmed ? "" : ", unconfirmed") << ") "
                                      << seen.file.filename().string() << "\n";
    const auto hit = [&](Kind k) { return hits[k] > 0; };
    if (kills >= 7 && hit(Kind::Settling) && hit(Kind::Dragging) && hit(Kind::Writing) && hit(Kind::Random)) break;
  }
  for (Kind k : {Kind::Settling, Kind::Dragging, Kind::Writing, Kind::Random})
    EXPECT_GE(hits[k], 1) << "no kill while " << name(k) << "\n" << text_of(log);

  const Outcome last = graindrag("sweep " + kSmallSweep.string() + " --dir " + dir.string() + " --threads 2");
  ASSERT_EQ(last.status, 0) << last.err;
  EXPECT_EQ(text_of(dir / "results.csv"), text_of(ref / "results.csv"));
  for (const char* event : {"completed", "settled"})
    for (const auto& [id, n] : journal_count(dir, event)) EXPECT_EQ(n, 1) << event << " twice: " << id;
  EXPECT_FALSE(has_temporaries(dir));
  EXPECT_TRUE(fs::is_empty(dir / "checkpoints"));
  // Killed work continued from its checkpoints rather than from the start.
  EXPECT_NE((text_of(log) + last.err).find("resumed"), std::string::npos);
  // No process is credited with work it did not do (status's throughput): a replica's credits over every
  // process add up to at most its particle-steps (less by what kills lost, which nobody is credited with).
  std::map<std::string, double> credited;
  for (const sweep::JournalEntry& e : sweep::read_journal(dir / "journal"))
    if (e.event == "checkpoint" || e.event == "completed") credited[e.id] += e.particle_steps;
  for (const char* id : {"r0000", "r0001", "r0002", "r0003"}) {
    const auto total = static_cast<double>(io::h5::File::open((dir / "results" / (std::string(id) + ".h5")).string())
                                               .root()
                                               .open_group("summary")
                                               .attr_u64("particle_steps"));
    EXPECT_LE(credited[id], total) << id;
    EXPECT_GT(credited[id], 0) << id;
  }
}

// A kill in the middle of every kind of file a sweep writes, one after another in one directory, each run resuming
// the last: GRAINDRAG_TEST_KILL_WRITING (io/atomic.cpp) makes the process die with that file's temporary written and
// not renamed. Every run must die there (a write that stops being atomic, or moves, fails this test), and the last
// run ends with the reference's table and not one temporary left anywhere in the directory.
TEST(SweepKill, AKillDuringEveryKindOfWriteLeavesNoTrace) {
  const fs::path dir = scratch("sweep-kill-writes") / "run";
  const std::string sweep = "sweep " + kSmallSweep.string() + " --dir " + dir.string() + " --threads 1";
  const auto temporaries = [&] {
    std::size_t n = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      n += e.path().filename().string().find(".tmp.") != std::string::npos;
    return n;
  };
  for (const auto& [command, file] : std::vector<std::pair<std::string, std::string>>{
           {sweep, "base.toml"},
           {sweep, "manifest.tsv"},
           {sweep, "checkpoints/b0000.h5"},
           {sweep, "beds/b0000.h5"},
           {sweep, "checkpoints/r0000.h5"},
           {sweep, "results/r0000.h5"},
           {sweep, "results.h5"},
           {"aggregate " + dir.string(), "results.csv"}}) {
    SCOPED_TRACE(command + ", killed writing " + file);
    setenv("GRAINDRAG_TEST_KILL_WRITING", file.c_str(), 1);
    const Outcome o = graindrag(command);
    unsetenv("GRAINDRAG_TEST_KILL_WRITING");
    EXPECT_TRUE(o.status == -1 || o.status == 128 + SIGKILL) << "not killed: " << o.status << " " << o.err;
    EXPECT_GE(temporaries(), 1u) << "no temporary left by the kill";
  }
  const Outcome last = graindrag(sweep);
  ASSERT_EQ(last.status, 0) << last.err;
  EXPECT_EQ(text_of(dir / "results.csv"), text_of(reference() / "results.csv"));
  for (const char* event : {"completed", "settled"})
    for (const auto& [id, n] : journal_count(dir, event)) EXPECT_EQ(n, 1) << event << " twice: " << id;
  EXPECT_EQ(temporaries(), 0u);
}

// The same for a result's XDMF sidecars, written inside the result's own write: killed there, the result and the
// sidecar are both left as temporaries, and the next run removes both and writes all three.
TEST(SweepKill, AKillWhileWritingASidecarLeavesNoTrace) {
  const fs::path work = scratch("sweep-kill-sidecar"), dir = work / "run", file = work / "snapshots.toml";
  std::ofstream(file) << "base = \"" << source_path("tests/data/replica/small.toml").string()
                      << "\"\n[axes]\nseed = [3]\n\"drag.speed\" = [1.0]\n[set]\n\"snapshots.times\" = [0.02]\n";
  const std::string sweep = "sweep " + file.string() + " --dir " + dir.string() + " --threads 1";
  std::size_t left = 0;
  for (const char* sidecar : {"results/r0000.xdmf", "results/r0000.intruder.xdmf"}) {
    SCOPED_TRACE(sidecar);
    setenv("GRAINDRAG_TEST_KILL_WRITING", sidecar, 1);
    const Outcome o = graindrag(sweep);
    unsetenv("GRAINDRAG_TEST_KILL_WRITING");
    EXPECT_TRUE(o.status == -1 || o.status == 128 + SIGKILL) << "not killed: " << o.status << " " << o.err;
    EXPECT_FALSE(fs::exists(dir / "results/r0000.h5"));
    left = 0;
    for (const auto& e : fs::directory_iterator(dir / "results"))
      left += e.path().filename().string().find(".tmp.") != std::string::npos;
    EXPECT_GE(left, 2u) << "the result's and the sidecar's temporaries";
  }
  const Outcome last = graindrag(sweep);
  ASSERT_EQ(last.status, 0) << last.err;
  for (const char* f : {"r0000.h5", "r0000.xdmf", "r0000.intruder.xdmf"}) EXPECT_TRUE(fs::exists(dir / "results" / f)) << f;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

}  // namespace
}  // namespace gd::test
