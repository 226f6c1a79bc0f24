// Sweeps of tests/sweep/small.toml (2 beds, 4 replicas) run by the binary: the table is the seed statistics
// of the result files, each result is the single run of its config, and every way of running the sweep
// (two threads, resumed, two processes at once, two shards) gives the reference's table byte for byte.
// Failures are recorded and named while the others finish; bad input changes nothing.
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "io/compare.hpp"
#include "io/h5.hpp"
#include "store/replica_file.hpp"
#include "sweep/manifest.hpp"
#include "sweep/support.hpp"

namespace gd::test {
namespace {

namespace fs = std::filesystem;

// The rows of a CSV table, its comment lines left out; `units`, if given, gets the fields of its "# units: " line.
std::vector<std::vector<std::string>> csv(const fs::path& file, std::vector<std::string>* units = nullptr) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text_of(file));
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("# units: ") && units) {
      std::istringstream fields(line.substr(9) + ",");  // the last unit may be empty
      for (std::string f; std::getline(fields, f, ',');) units->push_back(f);
    }
    if (line.starts_with('#')) continue;
    rows.emplace_back();
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) rows.back().push_back(f);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return static_cast<std::size_t>(it - header.begin());
}

std::string sweep_into(const fs::path& dir, const std::string& options = "--threads 1") {
  const Outcome o = graindrag("sweep " + kSmallSweep.string() + " --dir " + dir.string() + " " + options);
  EXPECT_EQ(o.status, 0) << o.err;
  return o.out;
}

void expect_same_results(const fs::path& a, const fs::path& b) {
  for (const char* id : {"r0000", "r0001", "r0002", "r0003"}) {
    std::string diff;
    EXPECT_TRUE(io::same_except_provenance(a / "results" / (std::string(id) + ".h5"),
                                           b / "results" / (std::string(id) + ".h5"), store::kTimingAttributes, &diff))
        << id << ": " << diff;
  }
}

TEST(SweepRun, TableIsTheSeedStatisticsOfItsResults) {
  const fs::path ref = reference();
  const sweep::PlanTable t = sweep::read_manifest(sweep::Layout(ref));
  std::vector<std::string> units;
  const auto rows = csv(ref / "results.csv", &units);
  ASSERT_EQ(rows.size(), 3u);  // header + one row per speed
  const auto& h = rows[0];
  // The units line names each column's unit in H5MD's notation.
  ASSERT_EQ(units.size(), h.size());
  for (const auto& [name, unit] : std::vector<std::pair<std::string, std::string>>{
           {"shape", ""}, {"speed", "m s-1"}, {"depth", "m"}, {"froude", "1"}, {"runs", "1"}, {"complete", ""},
           {"drag_mean", "N"}, {"lift_sem", "N"}, {"contacts_mean", "1"}, {"depth_measured_mean", "m"}})
    EXPECT_EQ(units[column(h, name)], unit) << name;
  for (const char* q :
       {"drag", "lift", "lift_top", "lift_bottom", "lift_flat", "contacts", "contacts_top", "contacts_bottom"}) {
    const std::size_t mean = column(h, std::string(q) + "_mean"), sem = column(h, std::string(q) + "_sem");
    for (std::size_t c = 0; c < 2; ++c) {
      std::vector<double> x;
      for (const auto& r : t.replicas)
        if (r.cell == c)
          x.push_back(io::h5::File::open((ref / "results" / (r.id + ".h5")).string())
                          .root()
                          .open_group("summary")
                          .attr_f64(std::string(q) + "_mean"));
      ASSERT_EQ(x.size(), 2u);
      const double m = 0.5 * (x[0] + x[1]);
      const double s = std::fabs(x[0] - x[1]) / 2;  // sqrt(sum (x - m)^2 / (n - 1) / n) for n = 2
      EXPECT_NEAR(std::stod(rows[1 + c][mean]), m, 1e-14 * std::fabs(m) + 1e-300) << q;
      EXPECT_NEAR(std::stod(rows[1 + c][sem]), s, 1e-12 * std::fabs(m) + 1e-300) << q;
    }
  }
  for (std::size_t c = 0; c < 2; ++c) {
    const double v = std::stod(rows[1 + c][column(h, "speed")]);
    EXPECT_EQ(v, c == 0 ? 0.5 : 1.0);
    EXPECT_EQ(rows[1 + c][column(h, "shape")], "circle");
    EXPECT_EQ(std::stod(rows[1 + c][column(h, "depth")]), 0.035);
    EXPECT_NEAR(std::stod(rows[1 + c][column(h, "froude")]), v * v / (9.81 * 0.0254), 1e-15);
    EXPECT_EQ(rows[1 + c][column(h, "runs")], "2");
    EXPECT_EQ(rows[1 + c][column(h, "complete")], "true");
  }
  // The HDF5 table: the seed-averaged profile is the mean of the two runs' profiles.
  const io::h5::File table = io::h5::File::open((ref / "results.h5").string());
  const std::vector<double> lift = table.root().open_group("cells/c0001/profiles").read<double>("lift");
  const auto profile = [&](const char* id) {
    return io::h5::File::open((ref / "results" / (std::string(id) + ".h5")).string())
        .root()
        .open_group("profiles")
        .read<double>("lift");
  };
  const std::vector<double> a = profile("r0001"), b = profile("r0003");  // V = 1 m/s, seeds 3 and 4
  ASSERT_EQ(lift.size(), a.size());
  for (std::size_t k = 0; k < lift.size(); ++k) EXPECT_NEAR(lift[k], 0.5 * (a[k] + b[k]), 1e-15) << k;
  // /table holds every column of the CSV, in its order, with the same values and units.
  const io::h5::Group tg = table.root().open_group("table");
  EXPECT_EQ(tg.attr_strs("columns"), h);
  for (std::size_t c = 0; c < h.size(); ++c) {
    ASSERT_TRUE(tg.exists(h[c])) << h[c];
    if (h[c] == "shape" || h[c] == "complete") continue;
    const std::vector<double> v = tg.read_reals(h[c]);
    ASSERT_EQ(v.size(), 2u);
    for (std::size_t r = 0; r < 2; ++r) {
      const double csv_value = std::stod(rows[1 + r][c]);
      if (std::isnan(csv_value))
        EXPECT_TRUE(std::isnan(v[r])) << h[c];
      else
        EXPECT_EQ(v[r], csv_value) << h[c];
    }
    EXPECT_EQ(tg.unit(h[c]), units[c]) << h[c];
  }
  // Counts are integers.
  EXPECT_EQ(tg.read<std::uint64_t>("runs"), (std::vector<std::uint64_t>{2, 2}));
  EXPECT_EQ(tg.read<std::uint64_t>("planned"), (std::vector<std::uint64_t>{2, 2}));
  EXPECT_EQ(tg.read<std::uint64_t>("failed"), (std::vector<std::uint64_t>{0, 0}));
}

TEST(SweepRun, EachResultIsTheSingleRunOfItsConfig) {
  const fs::path dir = scratch("sweep-single");
  const Outcome o =
      graindrag("run " + source_path("tests/data/replica/small.toml").string() +
                " --set seed=4 --set drag.speed=0.5 --set snapshots.times=[] --out " + (dir / "r.h5").string());
  ASSERT_EQ(o.status, 0) << o.err;
  std::string diff;
  EXPECT_TRUE(
      io::same_except_provenance(dir / "r.h5", reference() / "results/r0002.h5", store::kTimingAttributes, &diff))
      << diff;
}

// bed.shared: one bed settled per seed for every shape and depth, each replica's bed made from it by placing the
// intruder, and each result the single run of its config (which settles and places the same way in process).
TEST(SweepRun, ASharedBedIsSettledOncePerSeedAndEachResultIsTheSingleRunOfItsConfig) {
  const fs::path dir = scratch("sweep-shared");
  const fs::path file = dir / "shared.toml";
  std::ofstream(file) << "base = \"" << source_path("tests/data/replica/small.toml").string() << "\"\n"
                      << "[axes]\n\"intruder.depth\" = [0.03, 0.035]\n"
                      << "\"intruder.shape\" = [\"circle\", \"half-circle\"]\n"
                      << "[set]\n\"bed.shared\" = true\n\"snapshots.times\" = []\n";
  const Outcome o = graindrag("sweep " + file.string() + " --dir " + (dir / "s").string() + " --threads 2");
  ASSERT_EQ(o.status, 0) << o.err;
  std::size_t beds = 0, shared = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir / "s" / "beds"))
    (e.path().filename().string().starts_with("shared-") ? shared : beds) += 1;
  EXPECT_EQ(beds, 4u);
  EXPECT_EQ(shared, 1u);
  for (const char* id : {"r0000", "r0003"}) {
    const fs::path result = dir / "s" / "results" / (std::string(id) + ".h5");
    std::ofstream(dir / "config.toml") << io::h5::File::open(result.string()).root().read_string("config");
    const fs::path single = dir / (std::string(id) + ".h5");
    const Outcome run = graindrag("run " + (dir / "config.toml").string() + " --out " + single.string());
    ASSERT_EQ(run.status, 0) << run.err;
    std::string diff;
    EXPECT_TRUE(io::same_except_provenance(single, result, store::kTimingAttributes, &diff)) << id << ": " << diff;
  }
}

TEST(SweepRun, TwoThreadsGiveTheSameBytes) {
  const fs::path dir = scratch("sweep-threads") / "run";
  sweep_into(dir, "--threads 2");
  EXPECT_EQ(text_of(dir / "results.csv"), text_of(reference() / "results.csv"));
  expect_same_results(dir, reference());
}

TEST(SweepRun, ResumingAFinishedSweepRunsNothing) {
  const fs::path dir = scratch("sweep-resume") / "run";
  fs::copy(reference(), dir, fs::copy_options::recursive);
  fs::remove(dir / "results.csv");
  const std::string out = sweep_into(dir, "--threads 2");
  EXPECT_NE(out.find("0 to run"), std::string::npos) << out;
  EXPECT_EQ(text_of(dir / "results.csv"), text_of(reference() / "results.csv"));
  for (const char* event : {"completed", "settled"})
    for (const auto& [id, n] : journal_count(dir, event)) EXPECT_EQ(n, 1) << event << " " << id;
}

// The journal credits each process with the work it did itself: over an uninterrupted sweep, the checkpoint,
// settled and completed entries of a bed or replica add up to its particle-steps as its file records them.
TEST(SweepRun, JournalCreditsAddUpToEachFilesParticleSteps) {
  const fs::path ref = reference();
  const sweep::PlanTable t = sweep::read_manifest(sweep::Layout(ref));
  std::map<std::string, double> credited;
  std::map<std::string, int> checkpoints;
  for (const sweep::JournalEntry& e : sweep::read_journal(ref / "journal"))
    if (e.event == "checkpoint" || e.event == "settled" || e.event == "completed") {
      credited[e.id] += e.particle_steps;
      checkpoints[e.id] += e.event == "checkpoint";
    }
  for (const sweep::PlannedBed& b : t.beds) {
    const double steps = static_cast<double>(
        io::h5::File::open((ref / "beds" / (b.id + ".h5")).string()).root().open_group("settle").attr_u64("steps"));
    EXPECT_EQ(credited[b.id], steps * static_cast<double>(b.grains)) << b.id;
    EXPECT_GT(checkpoints[b.id], 0) << b.id;
  }
  for (const sweep::PlannedReplica& r : t.replicas) {
    EXPECT_EQ(credited[r.id], static_cast<double>(io::h5::File::open((ref / "results" / (r.id + ".h5")).string())
                                                      .root()
                                                      .open_group("summary")
                                                      .attr_u64("particle_steps")))
        << r.id;
    EXPECT_GT(checkpoints[r.id], 0) << r.id;
  }
}

// Damaged results (truncated, emptied, garbage, a file of another kind) are not trusted: status does not count
// them done, the sweep runs them again, and the table is the reference's byte for byte.
// A copy of the reference with `damaged` of its 4 results spoilt: status does not count those done, and a sweep
// runs them again to the reference's table and results.
void expect_run_again(const fs::path& dir, int damaged) {
  const Outcome status = graindrag("status " + dir.string());
  EXPECT_EQ(status.status, 0) << status.err;
  EXPECT_NE(status.out.find(std::to_string(4 - damaged) + " done"), std::string::npos) << status.out;
  const std::string out = sweep_into(dir);
  EXPECT_NE(out.find(std::to_string(damaged) + " to run"), std::string::npos) << out;
  EXPECT_EQ(text_of(dir / "results.csv"), text_of(reference() / "results.csv"));
  expect_same_results(dir, reference());
}

TEST(SweepRun, DamagedResultsAreRunAgain) {
  const fs::path dir = scratch("sweep-damaged") / "run";
  fs::copy(reference(), dir, fs::copy_options::recursive);
  fs::resize_file(dir / "results" / "r0000.h5", fs::file_size(dir / "results" / "r0000.h5") / 2);
  fs::resize_file(dir / "results" / "r0001.h5", 0);
  std::ofstream(dir / "results" / "r0002.h5") << "not a result";
  fs::copy_file(dir / "beds" / fs::directory_iterator(dir / "beds")->path().filename(), dir / "results" / "r0003.h5",
                fs::copy_options::overwrite_existing);
  expect_run_again(dir, 4);
}

// Results that are whole files but not whole results of their replica: another replica's result in its place, a
// profile deleted, a field cut short (the census used to call them done, and only the aggregate refused them).
TEST(SweepRun, ResultsOfAnotherReplicaOrWithPartsMissingAreRunAgain) {
  const fs::path dir = scratch("sweep-misplaced") / "run";
  fs::copy(reference(), dir, fs::copy_options::recursive);
  fs::copy_file(dir / "results" / "r0001.h5", dir / "results" / "r0000.h5", fs::copy_options::overwrite_existing);
  for (const auto& [id, edit] : {std::pair{"r0001", "del f['profiles/lift']"},
                                 {"r0002", "d = f['fields/count'][:-1]; del f['fields/count']; f['fields/count'] = d"}})
    ASSERT_EQ(std::system(("/usr/bin/python3 -c \"import h5py; f = h5py.File('" + (dir / "results" / id).string() +
                           ".h5', 'r+'); " + edit + "; f.close()\"").c_str()),
              0);
  expect_run_again(dir, 3);
}

// A manifest cut short (its last line gone), emptied or edited is refused by every command, naming it, and the
// table is left as it was.
TEST(SweepRun, DamagedManifestIsRefusedByEveryCommand) {
  const std::string lines = text_of(reference() / "manifest.tsv");
  const std::string cut = lines.substr(0, lines.rfind('\n', lines.size() - 2) + 1);
  std::string edited = lines;
  edited.replace(edited.find("replica\tr0001"), 14, "replica\tr0009");
  for (const auto& [name, text] : {std::pair{"cut", cut}, {"empty", std::string()}, {"edited", edited}}) {
    SCOPED_TRACE(name);
    const fs::path dir = scratch(std::string("sweep-manifest-") + name) / "run";
    fs::copy(reference(), dir, fs::copy_options::recursive);
    std::ofstream(dir / "manifest.tsv", std::ios::trunc) << text;
    for (const std::string& cmd : {"sweep " + kSmallSweep.string() + " --dir " + dir.string() + " --threads 1",
                                  "status " + dir.string(), "aggregate " + dir.string()}) {
      const Outcome o = graindrag(cmd);
      EXPECT_EQ(o.status, 2) << cmd << ": " << o.err;
      EXPECT_NE(o.err.find("manifest.tsv"), std::string::npos) << o.err;
      EXPECT_EQ(o.err.find("another sweep"), std::string::npos) << o.err;
    }
    EXPECT_EQ(text_of(dir / "results.csv"), text_of(reference() / "results.csv"));
  }
}

// Digests (python/graindrag/digest.py: summary and profiles, no fields) are taken into a new directory as
// finished results when they were made for the replica's config; the others run; the table is the reference's.
TEST(SweepRun, DigestsOfResultsAreAdoptedByANewDirectory) {
  const fs::path work = scratch("sweep-adopt"), digests = work / "digests", dir = work / "run";
  fs::create_directories(digests);
  const std::string py = "PYTHONPATH=" + source_path("python").string() + " /usr/bin/python3 -m graindrag.digest ";
  for (const char* id : {"r0000", "r0001", "r0002"})
    ASSERT_EQ(std::system((py + (reference() / "results" / (std::string(id) + ".h5")).string() + " " +
                           (digests / (std::string(id) + ".h5")).string()).c_str()), 0);
  // r0002's digest claims another config (a friction changed): not adopted. r0001's lacks a key at its default,
  // as a result made before the key existed would: adopted, the key resolved at its default.
  const auto edit_config = [](const fs::path& file, const std::string& python_edit) {
    return std::system(("/usr/bin/python3 -c \"import h5py, numpy, re; f = h5py.File('" + file.string() +
                        "', 'r+'); c = f['config'][()]; del f['config']; f['config'] = numpy.bytes_(" + python_edit +
                        ")\"").c_str());
  };
  ASSERT_EQ(edit_config(digests / "r0002.h5", "re.sub(rb'mu_pw = [^\\n]*', b'mu_pw = 0.5', c)"), 0);
  ASSERT_EQ(edit_config(digests / "r0001.h5", "re.sub(rb'\\nintruder_margin = [^\\n]*', b'', c)"), 0);
  const auto config_of = [](const fs::path& file) { return io::h5::File::open(file.string()).root().read_string("config"); };
  for (const char* id : {"r0001", "r0002"})  // the edits took
    ASSERT_NE(config_of(digests / (std::string(id) + ".h5")), config_of(reference() / "results" / (std::string(id) + ".h5")));
  const std::string out = sweep_into(dir, "--threads 1 --results-from " + digests.string());
  EXPECT_NE(out.find("adopted 2 results"), std::string::npos) << out;
  EXPECT_NE(out.find("2 to run"), std::string::npos) << out;
  EXPECT_EQ(text_of(dir / "results.csv"), text_of(reference() / "results.csv"));
  // A digest drops the per-row series and the fields, keeping the series as block means: each the mean of its
  // rows of the result's series (the last partial block dropped).
  EXPECT_LT(fs::file_size(digests / "r0000.h5"), fs::file_size(reference() / "results" / "r0000.h5"));
  EXPECT_EQ(std::system(("/usr/bin/python3 -c \"import h5py, numpy as np, sys; d = h5py.File('" +
                         (digests / "r0000.h5").string() + "', 'r'); r = h5py.File('" +
                         (reference() / "results" / "r0000.h5").string() + "', 'r'); b = d['timeseries_blocks']; "
                         "k = int(b.attrs['rows_per_block']); c = list(b.attrs['columns']).index('drag'); "
                         "x = r['timeseries/drag'][: len(b) * k].reshape(len(b), k).mean(axis=1); "
                         "sys.exit(int('timeseries' in d or 'fields' in d or len(b) > 256 or "
                         "not np.allclose(b[:, c], x, rtol=1e-6)))\"").c_str()), 0);

  // --no-run: the table from the digests alone, nothing run (the rows of the missing replicas incomplete).
  const fs::path only = work / "only";
  const std::string table = sweep_into(only, "--no-run --results-from " + digests.string());
  EXPECT_NE(table.find("results table"), std::string::npos) << table;
  EXPECT_TRUE(fs::is_empty(only / "beds"));
  const auto rows = csv(only / "results.csv");
  ASSERT_EQ(rows.size(), 3u);
  for (const std::size_t r : {1, 2}) {  // each cell: one adopted result of two (r0002 refused, r0003 not there)
    EXPECT_EQ(rows[r][column(rows[0], "runs")], "1");
    EXPECT_EQ(rows[r][column(rows[0], "complete")], "false");
  }
}

// Results written before the H5MD units (tests/data/results-v0: a whole result and a digest, by graindrag f4a4b8d,
// at the paper's step: before drag.dt_factor and drag.cap_time existed) are adopted by that sweep at the paper's
// model (its fidelity variant) and aggregated into the table that build made: the same rows, now under a units
// line.
TEST(SweepRun, ResultsOfAnOlderLayoutAreAdoptedAndAggregated) {
  const fs::path old = source_path("tests/data/results-v0"), dir = scratch("sweep-older") / "run";
  const fs::path variant = dir.parent_path() / "tiny-sweep-fidelity.toml";
  std::ofstream(variant) << "of = \"" << (old / "tiny-sweep.toml").string() << "\"\nwith = \""
                         << source_path("config/fidelity.toml").string() << "\"\n";
  const Outcome o = graindrag("sweep " + variant.string() + " --dir " + dir.string() + " --no-run --results-from " +
                              (old / "results").string());
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.out.find("adopted 2 results"), std::string::npos) << o.out;
  const std::string now = text_of(dir / "results.csv"), then = text_of(old / "results.csv");
  ASSERT_TRUE(now.starts_with("# units: ")) << now;
  EXPECT_EQ(now.substr(now.find('\n') + 1), then);
  // The seed-averaged fields of the cell whose result kept them (r0000: counts stored as doubles then).
  const io::h5::File table = io::h5::File::open((dir / "results.h5").string());
  const std::vector<double> count = table.root().open_group("cells/c0000/fields").read<double>("count");
  const std::vector<double> then_count =
      io::h5::File::open((old / "results/r0000.h5").string()).root().open_group("fields").read<double>("count");
  EXPECT_EQ(count, then_count);
  EXPECT_FALSE(table.root().exists("cells/c0001/fields"));  // a digest without fields
}

// A sweep resumed with another build of graindrag: the table says so, and names both builds.
TEST(SweepRun, ResultsOfTwoBuildsAreNamedByTheAggregate) {
  const fs::path dir = scratch("sweep-two-builds");
  fs::copy(reference(), dir, fs::copy_options::recursive);
  const Outcome one = graindrag("aggregate " + dir.string());
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.err.find("builds"), std::string::npos) << one.err;

  const fs::path result = dir / "results" / "r0001.h5";
  const std::string script = "import h5py, sys; f = h5py.File(sys.argv[1], 'r+'); "
                             "n = len(f['provenance'].attrs['commit']); "
                             "f['provenance'].attrs.modify('commit', 'x' * n); f.close()";
  ASSERT_EQ(std::system(("/usr/bin/python3 -c \"" + script + "\" " + result.string()).c_str()), 0);
  const Outcome two = graindrag("aggregate " + dir.string());
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_NE(two.err.find("2 builds"), std::string::npos) << two.err;
  EXPECT_NE(two.err.find("xxxxxxx (1 results)"), std::string::npos) << two.err;
  EXPECT_NE(two.err.find("(3 results)"), std::string::npos) << two.err;
  EXPECT_EQ(text_of(dir / "results.csv"), text_of(reference() / "results.csv"));  // the numbers are the same
  const io::h5::File f = io::h5::File::open((dir / "results.h5").string());
  EXPECT_EQ(f.root().attr_strs("result_builds").size(), 2u);
}

TEST(SweepRun, TwoProcessesOnOneDirectoryNeverRunTheSameReplica) {
  const fs::path dir = scratch("sweep-two") / "run";
  const std::string cmd = kGraindrag + " sweep " + kSmallSweep.string() + " --dir " + dir.string() + " --threads 1";
  const int st = std::system(
      ("(" + cmd + " >/dev/null 2>&1 & " + cmd + " >/dev/null 2>&1; s=$?; wait $!; exit $(( s | $? )))").c_str());
  EXPECT_EQ(st, 0);
  for (const char* event : {"completed", "settled"}) {
    const auto n = journal_count(dir, event);
    EXPECT_EQ(n.size(), std::string(event) == "settled" ? 2u : 4u) << event;
    for (const auto& [id, count] : n) EXPECT_EQ(count, 1) << event << " " << id;
  }
  // Each process aggregated when it ran out of work; the table is whole once both are done.
  ASSERT_EQ(graindrag("aggregate " + dir.string()).status, 0);
  EXPECT_EQ(text_of(dir / "results.csv"), text_of(reference() / "results.csv"));
}

TEST(SweepRun, ShardsTogetherMakeTheWholeSweep) {
  const fs::path dir = scratch("sweep-shards") / "run";
  std::array<Outcome, 2> shard;
  {
    std::jthread first([&] {
      shard[0] = graindrag("sweep " + kSmallSweep.string() + " --dir " + dir.string() + " --threads 1 --shard 0/2");
    });
    shard[1] = graindrag("sweep " + kSmallSweep.string() + " --dir " + dir.string() + " --threads 1 --shard 1/2");
  }
  for (const Outcome& o : shard) {
    EXPECT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.out.find("graindrag aggregate"), std::string::npos) << o.out;
  }
  EXPECT_FALSE(fs::exists(dir / "results.csv")) << "a shard wrote a partial table";
  // Shard k settled bed b000k and ran its replicas, and nothing else.
  std::map<std::string, std::set<std::string>> by_process;
  for (const sweep::JournalEntry& e : sweep::read_journal(dir / "journal"))
    if (e.event == "completed" || e.event == "settled") by_process[e.process].insert(e.id);
  std::set<std::set<std::string>> slices;
  for (const auto& [_, ids] : by_process) slices.insert(ids);
  EXPECT_EQ(slices, (std::set<std::set<std::string>>{{"b0000", "r0000", "r0001"}, {"b0001", "r0002", "r0003"}}));
  ASSERT_EQ(graindrag("aggregate " + dir.string()).status, 0);
  EXPECT_EQ(text_of(dir / "results.csv"), text_of(reference() / "results.csv"));
}

TEST(SweepRun, FailedReplicasAreRecordedAndNamedWhileTheOthersFinish) {
  const fs::path work = scratch("sweep-fail"), dir = work / "run";
  // r0000, r0001: a bed that cannot come to rest in 0.6 s; r0003: 20 m/s blows up; r0002 is fine.
  std::ofstream(work / "fail.toml") << "base = \"" << source_path("tests/data/replica/small.toml").string()
                                    << "\"\n[axes]\n\"settle.max_time\" = [0.6, 8.0]\n\"drag.speed\" = [1.0, 20.0]\n"
                                       "[set]\n\"snapshots.times\" = []\n\"drag.sample_interval\" = 1e-4\n";
  const std::string run = "sweep " + (work / "fail.toml").string() + " --dir " + dir.string() + " --threads 2";
  const Outcome o = graindrag(run);
  EXPECT_EQ(o.status, 1) << o.err;
  const std::string named = o.err.substr(std::min(o.err.size(), o.err.find("3 replicas failed:")));
  for (const char* what : {"r0000", "r0001", "r0003", "did not come to rest", "blow-up"})
    EXPECT_NE(named.find(what), std::string::npos) << what << " in " << o.err;
  EXPECT_EQ(named.find("r0002"), std::string::npos) << o.err;
  EXPECT_TRUE(fs::exists(dir / "results/r0002.h5"));

  const Outcome status = graindrag("status " + dir.string());
  EXPECT_NE(status.out.find("1 done, 3 failed"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("blow-up"), std::string::npos) << status.out;

  std::vector<std::string> units;
  const auto rows = csv(dir / "results.csv", &units);
  ASSERT_EQ(rows.size(), 5u);
  const auto& h = rows[0];
  EXPECT_EQ(h[3], "settle.max_time");  // a key that varies is a column
  EXPECT_EQ(units[3], "s");            // with the key's unit
  EXPECT_EQ(rows[1][column(h, "runs")], "0");
  EXPECT_EQ(rows[1][column(h, "failed")], "1");
  EXPECT_EQ(rows[1][column(h, "complete")], "false");
  EXPECT_EQ(rows[1][column(h, "drag_mean")], "nan");
  EXPECT_EQ(rows[3][column(h, "complete")], "true");  // r0002
  EXPECT_EQ(rows[3][column(h, "drag_sem")], "nan");   // one run: no spread

  // Resuming leaves the failures alone; --retry-failed runs them again (and they fail again).
  EXPECT_EQ(graindrag(run).status, 1);
  for (const auto& [id, n] : journal_count(dir, "failed")) EXPECT_EQ(n, 1) << id;
  EXPECT_EQ(graindrag(run + " --retry-failed").status, 1);
  for (const auto& [id, n] : journal_count(dir, "failed")) EXPECT_EQ(n, 2) << id;
  EXPECT_EQ(journal_count(dir, "completed").at("r0002"), 1);
}

TEST(SweepCli, BadInputExitsWith2InOneLineAndMakesNothing) {
  const fs::path work = scratch("sweep-bad");
  const std::string base = "base = \"" + source_path("tests/data/replica/small.toml").string() + "\"\n";
  struct Bad {
    std::string file, options, must_mention;
  };
  for (const Bad& b : {Bad{"[axes]\n\"drag.sped\" = [1.0]\n", "", "drag.sped"},
                       Bad{"[axes]\n\"intruder.depth\" = [0.035, 0.3]\n", "", "intruder.depth = 0.3"},
                       Bad{"[axes]\nseed = [1, 1]\n", "", "seed"}, Bad{"[set]\n\"bed.grains\" = 0\n", "", "bed.grains"},
                       Bad{"", "--shard 1/1", "--shard"}, Bad{"", "--threads 0", "--threads"}}) {
    std::ofstream(work / "s.toml") << base << b.file;
    const Outcome o =
        graindrag("sweep " + (work / "s.toml").string() + " --dir " + (work / "run").string() + " " + b.options);
    EXPECT_EQ(o.status, 2) << b.file << o.err;
    EXPECT_NE(o.err.find(b.must_mention), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_FALSE(fs::exists(work / "run")) << b.file;
  }
  std::ofstream(work / "s.toml") << base;
  std::ofstream(work / "a-file") << "x\n";
  const Outcome file = graindrag("sweep " + (work / "s.toml").string() + " --dir " + (work / "a-file").string());
  EXPECT_EQ(file.status, 2) << file.err;
  EXPECT_NE(file.err.find("not a directory"), std::string::npos) << file.err;
  EXPECT_EQ(text_of(work / "a-file"), "x\n");
  const Outcome o = graindrag("status " + work.string());
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("no manifest.tsv"), std::string::npos) << o.err;
}

// --dry-run refuses what the run refuses, and changes nothing either.
TEST(SweepCli, DryRunRefusesTheDirectoriesTheRunRefuses) {
  const fs::path work = scratch("sweep-dry-run"), foreign = work / "foreign", file = work / "a-file";
  fs::create_directories(foreign);
  std::ofstream(foreign / "notes.txt") << "mine\n";
  std::ofstream(file) << "x\n";
  for (const auto& [dir, must_mention] : {std::pair{foreign, "not a sweep directory"}, {file, "not a directory"}})
    for (const char* dry : {" --dry-run", ""}) {
      const Outcome o = graindrag("sweep " + kSmallSweep.string() + " --dir " + dir.string() + dry);
      EXPECT_EQ(o.status, 2) << dir << dry << ": " << o.err;
      EXPECT_NE(o.err.find(must_mention), std::string::npos) << o.err;
      EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    }
  EXPECT_EQ(std::distance(fs::directory_iterator(foreign), fs::directory_iterator{}), 1);
  EXPECT_EQ(text_of(file), "x\n");
  // A new directory and the batch jobs' logs/ in it (sweep/slurm/submit.sh makes it first) are accepted.
  const fs::path fresh = work / "fresh";
  EXPECT_EQ(graindrag("sweep " + kSmallSweep.string() + " --dir " + fresh.string() + " --dry-run").status, 0);
  EXPECT_FALSE(fs::exists(fresh));
  fs::create_directories(fresh / "logs");
  for (const char* dry : {" --dry-run", " --no-run"}) {
    const Outcome o = graindrag("sweep " + kSmallSweep.string() + " --dir " + fresh.string() + dry);
    EXPECT_EQ(o.status, 0) << dry << ": " << o.err;
  }
}

// A newline, a tab or another control character in the sweep file's path: the manifest keeps it escaped on
// its one line, and every command reads the directory.
TEST(SweepCli, ControlCharactersInTheSweepFilePath) {
  const fs::path work = scratch("sweep-control"), weird = work / "we\nird\tna\x01me", sweep = weird / "s\nweep.toml";
  fs::create_directories(weird);
  const std::string base = "base = \"" + source_path("tests/data/replica/small.toml").string() + "\"\n";
  std::ofstream(sweep) << base << "[axes]\nseed = [3, 4]\n";
  const std::string dir = (work / "run").string();
  const Outcome made = graindrag("sweep '" + sweep.string() + "' --dir " + dir + " --no-run");
  ASSERT_EQ(made.status, 0) << made.err;
  const std::string escaped = work.string() + "/we\\nird\\tna\\x01me/s\\nweep.toml";
  EXPECT_NE(text_of(work / "run" / "manifest.tsv").find("\nsource\t" + escaped + "\n"), std::string::npos)
      << text_of(work / "run" / "manifest.tsv");
  for (const std::string cmd : {"status ", "aggregate "}) {
    const Outcome o = graindrag(cmd + dir);
    EXPECT_EQ(o.status, 0) << cmd << o.err;
    EXPECT_EQ(o.err, "") << cmd;
  }
  EXPECT_NE(graindrag("status " + dir).out.find("0 done, 0 failed, 0 running, 0 checkpointed, 2 pending"),
            std::string::npos);
  // Another sweep on it is refused in one line naming the first one's file.
  std::ofstream(weird / "other.toml") << base;
  const Outcome other = graindrag("sweep '" + (weird / "other.toml").string() + "' --dir " + dir + " --dry-run");
  EXPECT_EQ(other.status, 2) << other.err;
  EXPECT_NE(other.err.find("(" + escaped + ")"), std::string::npos) << other.err;
  EXPECT_EQ(std::count(other.err.begin(), other.err.end(), '\n'), 1) << other.err;
}

TEST(SweepCli, StatusOfTheReference) {
  const Outcome o = graindrag("status " + reference().string());
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.out.find("4 replicas in 2 cells, 2 beds"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("4 done, 0 failed, 0 running, 0 checkpointed, 0 pending"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("M particle-steps/s"), std::string::npos) << o.out;
}

}  // namespace
}  // namespace gd::test
