// The plan of a sweep, without running anything: which replicas share a bed and a results row (checked
// against replica/schema's own rule pair by pair), shards, the manifest and its refusals, locks, journal.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <set>

#include "config/error.hpp"
#include "sweep/journal.hpp"
#include "sweep/lock.hpp"
#include "sweep/manifest.hpp"
#include "sweep/plan.hpp"
#include "sweep/scheduler.hpp"
#include "sweep/status.hpp"
#include "tests/replica_support.hpp"

namespace gd::test {
namespace {

using sweep::Plan;

cfg::Sweep sweep_of(const std::string& body) {
  const std::string text = "base = \"" + source_path("tests/data/replica/small.toml").string() + "\"\n" + body;
  return cfg::parse_sweep(replica_schema(), text, scratch("sweep-plan-file") / "s.toml");
}

Plan plan_of(const std::string& body) { return sweep::make_plan(sweep_of(body), "s.toml"); }

const std::string kGrid = R"(
[axes]
seed = [1, 2, 3, 4, 5]
"intruder.shape" = ["circle", "half-circle", "inverted-half-circle"]
"intruder.depth" = [0.03, 0.035]
"drag.speed" = [0.5, 1.0]
[set]
"snapshots.times" = []
)";

bool differ_only_in_seed(const cfg::Config& a, const cfg::Config& b) {
  for (const cfg::KeySpec& k : a.schema().keys())
    if (k.key != "seed" && !(a.value(k.key) == b.value(k.key))) return false;
  return true;
}

TEST(SweepPlan, SpeedsShareABedAndSeedsShareARow) {
  const Plan p = plan_of(kGrid);
  const sweep::PlanTable& t = p.table;
  ASSERT_EQ(t.replicas.size(), 60u);
  EXPECT_EQ(t.beds.size(), 30u);  // one per (seed, shape, depth)
  EXPECT_EQ(t.cells, 12u);        // one per (shape, depth, speed)
  for (std::size_t i = 0; i < 60; ++i) {
    EXPECT_EQ(t.replicas[i].id, "r00" + std::string(i < 10 ? "0" : "") + std::to_string(i));
    for (std::size_t j = 0; j < 60; ++j) {
      EXPECT_EQ(t.replicas[i].bed == t.replicas[j].bed, first_bed_difference(p.configs[i], p.configs[j]).empty())
          << i << " " << j;
      EXPECT_EQ(t.replicas[i].cell == t.replicas[j].cell, differ_only_in_seed(p.configs[i], p.configs[j]))
          << i << " " << j;
    }
  }
  for (const sweep::PlannedBed& b : t.beds) {
    EXPECT_EQ(b.replicas.size(), 2u);
    EXPECT_EQ(b.first, b.replicas.front());
  }
  EXPECT_TRUE(t.extra_keys.empty());
}

// bed.shared: the same beds (one per seed, shape and depth), each estimated at a fifth of a settling (the settling
// again around its intruder), and each seed's shared bed once in full, with the first bed that uses it.
TEST(SweepPlan, SharedBedsAreCountedOncePerSeed) {
  const Plan p = plan_of(kGrid + "\"bed.shared\" = true\n");
  const sweep::PlanTable& t = p.table;
  ASSERT_EQ(t.beds.size(), 30u);
  const ReplicaSpec spec = to_spec(p.configs.front(), "s.toml");
  std::uint64_t steps = 0;
  std::set<std::int64_t> seeds_seen;
  for (const sweep::PlannedBed& b : t.beds) {
    const bool first_of_seed = seeds_seen.insert(t.replicas[b.first].seed).second;
    EXPECT_EQ(b.settle_steps, spec.resettle_steps_estimate() + (first_of_seed ? spec.settle_steps_estimate() : 0));
    steps += b.settle_steps;
  }
  EXPECT_EQ(steps, 30 * spec.resettle_steps_estimate() + 5 * spec.settle_steps_estimate());
}

TEST(SweepPlan, ReplicaColumnsAreTheirConfigsValues) {
  const Plan p = plan_of(kGrid);
  for (std::size_t i = 0; i < p.configs.size(); ++i) {
    const ReplicaSpec s = to_spec(p.configs[i], "test");
    const sweep::PlannedReplica& r = p.table.replicas[i];
    EXPECT_EQ(r.speed, p.configs[i].real("drag.speed"));
    EXPECT_EQ(r.depth, p.configs[i].real("intruder.depth"));
    EXPECT_EQ(r.shape, p.configs[i].text("intruder.shape"));
    EXPECT_EQ(r.seed, p.configs[i].integer("seed"));
    EXPECT_DOUBLE_EQ(r.froude, r.speed * r.speed / (9.81 * 0.0254));
    EXPECT_EQ(r.grains, 1200u);
    EXPECT_EQ(r.drag_steps, s.drag_steps());
  }
  // The last axis in schema order varies fastest: drag.speed, then depth, shape, seed.
  EXPECT_EQ(p.table.replicas[1].speed, 1.0);
  EXPECT_EQ(p.table.replicas[2].depth, 0.035);
  EXPECT_EQ(p.table.replicas[4].shape, "half-circle");
  EXPECT_EQ(p.table.replicas[12].seed, 2);
}

TEST(SweepPlan, KeysThatVaryBecomeColumnsOthersDoNot) {
  const Plan p =
      plan_of("[axes]\n\"contact.mu_pp\" = [0.1, 0.2]\n\"bed.grains\" = [1200]\n[set]\n\"drag.distance\" = 0.07\n");
  EXPECT_EQ(p.table.extra_keys, std::vector<std::string>{"contact.mu_pp"});
  EXPECT_EQ(p.table.replicas[1].extras, std::vector<std::string>{"0.2"});
  EXPECT_EQ(p.table.beds.size(), 2u);  // friction decides the bed
  EXPECT_EQ(p.table.cells, 2u);
}

// The sleep's thresholds shape the bed only when it sleeps while settling; the drag's sleep switch never does.
TEST(SweepPlan, SleepKeysDecideTheBedOnlyWhenTheSettlingSleeps) {
  const std::string axes = "[axes]\n\"sleep.wake_acceleration\" = [50.0, 100.0]\n\"sleep.enabled\" = [false, true]\n";
  EXPECT_EQ(plan_of(axes).table.beds.size(), 1u);
  EXPECT_EQ(plan_of(axes + "[set]\n\"settle.sleep\" = true\n").table.beds.size(), 2u);
  EXPECT_EQ(plan_of("[axes]\n\"settle.sleep\" = [false, true]\n").table.beds.size(), 2u);
}

TEST(SweepPlan, AnInconsistentReplicaIsNamedWithItsKey) {
  try {
    plan_of("[axes]\n\"intruder.depth\" = [0.035, 0.2]\n");
    FAIL() << "accepted a depth below the floor";
  } catch (const cfg::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("r0001"), std::string::npos) << m;
    EXPECT_NE(m.find("intruder.depth = 0.2"), std::string::npos) << m;
    EXPECT_NE(m.find("into the floor"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(SweepShard, SlicesAreWholeBedsDisjointAndCoverThePlan) {
  const sweep::PlanTable t = plan_of(kGrid).table;
  for (std::size_t n = 1; n <= 7; ++n) {
    std::vector<int> owners(t.beds.size(), 0);
    std::vector<std::size_t> replicas(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
      const sweep::Shard s = sweep::parse_shard(std::to_string(k) + "/" + std::to_string(n));
      for (std::size_t b = 0; b < t.beds.size(); ++b)
        if (s.has_bed(b)) {
          ++owners[b];
          replicas[k] += t.beds[b].replicas.size();
        }
    }
    for (int o : owners) EXPECT_EQ(o, 1) << n << " shards";
    const auto [lo, hi] = std::minmax_element(replicas.begin(), replicas.end());
    EXPECT_LE(*hi - *lo, 2u) << n << " shards";  // at most one bed (2 replicas) apart
  }
}

TEST(SweepShard, BadSlicesAreRefused) {
  for (const char* bad : {"3", "a/b", "2/2", "0/0", "1/-2", "1/2/3", "/2"})
    EXPECT_THROW(sweep::parse_shard(bad), cfg::Error) << bad;
}

TEST(SweepManifest, RoundTripsToTheSameTableAndBytes) {
  const sweep::PlanTable t =
      plan_of("[axes]\nseed = [1, 2]\n\"contact.mu_pp\" = [0.1, 0.2]\n\"drag.speed\" = [0.5, 1.0]\n").table;
  const std::string text = sweep::manifest_text(t, "/somewhere/s.toml");
  const sweep::PlanTable back = sweep::parse_manifest(text, "manifest");
  EXPECT_EQ(sweep::manifest_text(back, "/somewhere/s.toml"), text);
  ASSERT_EQ(back.replicas.size(), t.replicas.size());
  for (std::size_t i = 0; i < t.replicas.size(); ++i) {
    EXPECT_EQ(back.replicas[i].speed, t.replicas[i].speed);  // bit for bit
    EXPECT_EQ(back.replicas[i].froude, t.replicas[i].froude);
    EXPECT_EQ(back.replicas[i].bed, t.replicas[i].bed);
    EXPECT_EQ(back.replicas[i].cell, t.replicas[i].cell);
    EXPECT_EQ(back.replicas[i].config_hash, t.replicas[i].config_hash);
    EXPECT_EQ(back.replicas[i].extras, t.replicas[i].extras);
  }
  for (std::size_t b = 0; b < t.beds.size(); ++b) EXPECT_EQ(back.beds[b].replicas, t.beds[b].replicas);
  EXPECT_THROW(sweep::parse_manifest("replica\tr0000\tb0009\n", "m"), std::runtime_error);
}

std::set<std::string> listing(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) names.insert(e.path().string());
  return names;
}

TEST(SweepManifest, AnotherSweepIsRefusedNamingTheDifference) {
  const std::string body = "[axes]\nseed = [1, 2]\n\"drag.speed\" = [0.5, 1.0]\n";
  const sweep::Layout dir(scratch("sweep-manifest") / "run");
  sweep::create_or_check(dir, plan_of(body), "a.toml");
  const std::set<std::string> made = listing(dir.dir());
  EXPECT_NO_THROW(sweep::create_or_check(dir, plan_of(body), "elsewhere/a.toml"));  // the source may move

  const auto refusal = [&](const std::string& other) {
    try {
      sweep::create_or_check(dir, plan_of(other), "b.toml");
    } catch (const cfg::Error& e) {
      EXPECT_EQ(listing(dir.dir()), made) << "a refused sweep changed the directory";
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string set = refusal(body + "[set]\n\"drag.distance\" = 0.07\n");
  EXPECT_NE(set.find("drag.distance = 0.08"), std::string::npos) << set;
  EXPECT_NE(set.find("a.toml"), std::string::npos) << set;  // names the sweep that made it
  const std::string axis = refusal("[axes]\nseed = [1, 2]\n\"drag.speed\" = [0.5, 1.1]\n");
  EXPECT_NE(axis.find("V = 1.1 m/s"), std::string::npos) << axis;
  const std::string more = refusal("[axes]\nseed = [1, 2, 3]\n\"drag.speed\" = [0.5, 1.0]\n");
  EXPECT_NE(more.find("4 replicas, this sweep 6"), std::string::npos) << more;
}

TEST(SweepManifest, ADirectoryOfOtherFilesIsRefused) {
  const std::filesystem::path dir = scratch("sweep-foreign");
  std::ofstream(dir / "notes.txt") << "mine\n";
  EXPECT_THROW(sweep::create_or_check(sweep::Layout(dir), plan_of(kGrid), "s.toml"), cfg::Error);
  EXPECT_EQ(listing(dir).size(), 1u);
}

TEST(SweepLock, ExcludesOtherHoldersUntilReleasedOrKilled) {
  const std::filesystem::path lock = scratch("sweep-lock") / "x.lock";
  {
    std::optional<sweep::Lock> a = sweep::Lock::try_acquire(lock);
    ASSERT_TRUE(a);
    EXPECT_FALSE(sweep::Lock::try_acquire(lock)) << "a second holder in the same process";
    EXPECT_TRUE(sweep::Lock::is_held(lock));
  }
  EXPECT_FALSE(sweep::Lock::is_held(lock));

  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  if (child == 0) {
    const auto held = sweep::Lock::try_acquire(lock);
    const char c = held ? 'y' : 'n';
    (void)!write(ready[1], &c, 1);
    pause();
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  ASSERT_EQ(c, 'y');
  EXPECT_FALSE(sweep::Lock::try_acquire(lock)) << "taken from another process";
  EXPECT_TRUE(sweep::Lock::is_held(lock));
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  EXPECT_TRUE(sweep::Lock::try_acquire(lock)) << "a killed holder's lock was not released";
}

TEST(SweepJournal, ReadsBackWhatWasRecorded) {
  const std::filesystem::path dir = scratch("sweep-journal");
  {
    sweep::Journal j(dir, "sweep x");
    j.record("settled", "b0001", 1.5e9, 12.25);
    j.record("failed", "r0003", 0, 0, "blow-up\tat step 3\nsee above");
  }
  const std::vector<sweep::JournalEntry> e = sweep::read_journal(dir);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].event, "start");
  EXPECT_EQ(e[0].note, "sweep x");
  EXPECT_EQ(e[1].id, "b0001");
  EXPECT_EQ(e[1].particle_steps, 1.5e9);
  EXPECT_EQ(e[1].wall_seconds, 12.25);
  EXPECT_EQ(e[2].note, "blow-up at step 3 see above");
  EXPECT_GE(e[2].time, e[0].time);
  // A last line a crash cut short is no event, even where what is left still splits into six fields (a completion
  // whose particle-steps lost their last digits would credit a process with work it did not do).
  const std::filesystem::path log = std::filesystem::directory_iterator(dir)->path();
  std::string text;
  {
    std::ifstream in(log);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string whole = text.substr(text.rfind('\n', text.size() - 2) + 1);  // the last line, "\n" included
  const std::string cut = whole.substr(0, whole.size() - 4);  // its six fields, the note's end and newline gone
  std::ofstream(log, std::ios::app) << whole << cut;
  EXPECT_EQ(sweep::read_journal(dir).size(), 4u) << cut;
}

}  // namespace
}  // namespace gd::test

namespace gd::test {
namespace {

// The shipped presets plan as their comments say, every replica valid.
TEST(SweepPlan, ShippedPresets) {
  struct Preset {
    const char* file;
    std::size_t replicas, beds, cells;
  };
  for (const Preset& p : {Preset{"config/sweep-demo.toml", 36, 12, 18},
                          Preset{"config/sweep-paper-full.toml", 2400, 150, 480},
                          Preset{"config/sweep-paper-figures.toml", 720 + 450, 45 + 150, 144 + 90},
                          Preset{"config/sweep-paper-drag-size.toml", 4 * 20, 4 * 10, 4 * 4}}) {
    const cfg::Sweep s = cfg::load_sweep(replica_schema(), source_path(p.file));
    const Plan plan = sweep::make_plan(s, p.file);
    EXPECT_EQ(plan.table.replicas.size(), p.replicas) << p.file;
    EXPECT_EQ(plan.table.beds.size(), p.beds) << p.file;
    EXPECT_EQ(plan.table.cells, p.cells) << p.file;
  }
  // The figures' two beds stay apart in the table: the same shape, speed and depth on the 31276-grain and
  // on the 46900-grain bed are two rows, told apart by the bed.grains column.
  const Plan figures =
      sweep::make_plan(cfg::load_sweep(replica_schema(), source_path("config/sweep-paper-figures.toml")), "f");
  EXPECT_NE(std::find(figures.table.extra_keys.begin(), figures.table.extra_keys.end(), "bed.grains"),
            figures.table.extra_keys.end());
}

// status's throughput from a journal with a kill in it, against the sum worked out by hand. Process 100 settled
// b0000, checkpointed r0000 and was killed: its span is 1000-1015 s. Processes 200 and 300 ran at once, 1100-1110
// and 1102-1120 s: together 20 s. Each event credits the work its process did itself (200 finished r0000 from
// 100's checkpoint): 3e7 + 1e7 + 1.5e7 + 5e6 + 5e6 + 5e6 = 7e7 particle-steps over 35 s, 2.00 M particle-steps/s;
// 2 replicas completed in 35 s, 205.7 an hour.
TEST(SweepStatus, ThroughputAfterAKillIsTheWorkOverTheTimeSpentOnIt) {
  const sweep::Layout layout(scratch("sweep-throughput") / "run");
  sweep::create_or_check(layout, plan_of("[axes]\nseed = [1, 2]\n"), "s.toml");
  const auto journal = [&](const char* process, const std::string& lines) {
    std::ofstream(layout.journal() / (std::string("host.") + process + ".log")) << lines;
  };
  journal("100",
          "1000.000\tstart\t-\t0\t0.000\tsweep s.toml\n"
          "1010.000\tsettled\tb0000\t3e+07\t10.000\t\n"
          "1015.000\tcheckpoint\tr0000\t1e+07\t5.000\t\n");
  journal("200",
          "1100.000\tstart\t-\t0\t0.000\tsweep s.toml\n"
          "1105.000\tcheckpoint\tr0000\t1.5e+07\t5.000\t\n"
          "1110.000\tcompleted\tr0000\t5e+06\t5.000\t\n");
  journal("300",
          "1102.000\tstart\t-\t0\t0.000\tsweep s.toml\n"
          "1108.000\tsettled\tb0001\t5e+06\t6.000\t\n"
          "1120.000\tcompleted\tr0001\t5e+06\t12.000\t\n");
  const std::string report = sweep::status_report(layout);
  EXPECT_NE(report.find("throughput: 2.00 M particle-steps/s, 205.7 replicas/hour, over 35s of running by 3 "
                        "process(es)"),
            std::string::npos)
      << report;
}

// A programming error inside a job (here a config of another schema, read by to_spec for keys it does not
// declare: std::out_of_range) is no failure of the work: it stops the run, and nothing is recorded as failed.
TEST(SweepJobs, ABugStopsTheRunInsteadOfFailingTheWork) {
  cfg::Schema other;
  other.integer("seed", 1, "a seed");
  Plan plan = plan_of("[axes]\nseed = [1, 2]\n");
  for (cfg::Config& c : plan.configs) c = cfg::defaults(other);
  const sweep::Layout layout(scratch("sweep-bug") / "run");
  sweep::create_or_check(layout, plan, "s.toml");
  sweep::Journal journal(layout.journal(), "test");
  sweep::Monitor monitor(2, 0, 0, 1.0);
  const sweep::Context ctx{plan, layout, journal, monitor};
  std::string why;
  EXPECT_THROW(sweep::settle_bed(ctx, 0, why), std::logic_error);
  EXPECT_THROW(sweep::run_replica(ctx, 0, 1), std::logic_error);
  try {
    sweep::run_replicas(ctx, {0, 1}, 2);
    ADD_FAILURE() << "no exception";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("settling b000"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(std::filesystem::is_empty(layout.dir() / "failed"));
  for (const sweep::JournalEntry& e : sweep::read_journal(layout.journal())) EXPECT_NE(e.event, "failed") << e.id;
}

}  // namespace
}  // namespace gd::test
