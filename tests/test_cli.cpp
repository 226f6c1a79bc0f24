// The command line refuses bad input before running anything: exit status 2, one message naming the key
// and the value, and no output file. A blow-up stops with status 3 naming the step and suggesting a smaller
// dt; a bed that will not settle in time, status 4. Nothing half-written is left behind in any case.
#include <gtest/gtest.h>
#include <unistd.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <set>
#include <string_view>

#include "tests/cli_support.hpp"

namespace gd::test {
namespace {

struct Bad {
  std::string name, args, must_mention;
};

class BadInput : public ::testing::TestWithParam<Bad> {};

// `command` on the small config, with each of `sets` as a --set option.
std::string small_with(std::string command, std::initializer_list<std::string_view> sets) {
  command += " " + small;
  for (const std::string_view set : sets) (command += " --set ") += set;
  return command;
}

TEST_P(BadInput, ExitsWithStatus2NamingTheKeyAndWritesNothing) {
  const auto dir = scratch("cli-bad");
  const std::string out = (dir / "out.h5").string();
  const Outcome o = graindrag(GetParam().args + " --out " + out);
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find(GetParam().must_mention), std::string::npos) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << "one line: " << o.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadInput,
    ::testing::Values(Bad{"unknown_key", small_with("run", {"drag.sped=1"}), "drag.sped"},
                      Bad{"wrong_type", small_with("run", {"bed.grains=1.5"}), "bed.grains"},
                      Bad{"zero_grains", small_with("run", {"bed.grains=0"}), "bed.grains"},
                      Bad{"negative_dt", small_with("run", {"time.dt=-1e-5"}), "time.dt"},
                      Bad{"speed_out_of_range", small_with("run", {"drag.speed=0"}), "drag.speed"},
                      Bad{"dt_beyond_the_stable_limit", small_with("run", {"time.dt=2e-4", "drag.speed=3.09"}),
                          "time.dt = 0.0002 s is beyond the stable limit"},
                      // A drag's own step: checked at 2 V alone (6.18 m/s: a contact lasts 15.7 steps of time.dt).
                      Bad{"drag_step_beyond_the_stable_limit", small_with("run", {"drag.dt_factor=8", "drag.speed=3.09"}),
                          "time.dt * drag.dt_factor = 0.00013992 s is beyond the stable limit"},
                      Bad{"snapshot_interval_shorter_than_the_drag_step",
                          small_with("run", {"drag.dt_factor=4", "snapshots.interval=5e-5"}),
                          "snapshots.interval = 5e-05 is shorter than the drag's step"},
                      Bad{"slip_cap_time_shorter_than_the_step", small_with("run", {"drag.cap_time=1e-5"}),
                          "drag.cap_time = 1e-05 is shorter than time.dt"},
                      Bad{"sleep_distance_a_falling_grain_would_sleep_at",
                          small_with("run", {"sleep.enabled=true", "sleep.distance=1e-3"}), "sleep.distance"},
                      Bad{"sleep_margin_inside_the_intruder_search",
                          small_with("run", {"sleep.enabled=true", "sleep.intruder_margin=1e-3"}),
                          "sleep.intruder_margin"},
                      Bad{"unknown_shape", small_with("run", {"intruder.shape=square"}), "inverted-half-circle"},
                      Bad{"into_the_floor", small_with("run", {"intruder.depth=0.2"}), "into the floor"},
                      Bad{"through_the_surface", small_with("run", {"intruder.depth=0.005"}), "through the surface"},
                      Bad{"into_the_right_wall", small_with("run", {"drag.distance=0.2"}), "right wall"},
                      // The remedy in the defaults' proportions: 0.127 / 0.81 and 0.0254 / 0.81 of 0.03 m.
                      Bad{"no_window_in_a_short_drag", small_with("run", {"drag.distance=0.03"}),
                          "--set drag.skip_start=0.0047037 --set drag.skip_end=0.000940741"},
                      Bad{"grains_wider_than_the_container", small_with("run", {"bed.d_large=1e6"}), "bed.d_large"},
                      Bad{"a_billion_grains", small_with("run", {"bed.grains=1000000000"}), "bed.grains asks for"},
                      Bad{"a_billion_bins", small_with("run", {"profiles.bins=1000000000"}), "profiles.bins asks for"},
                      // 2e8 grains with a 5 cm skin list some 3600 neighbours each: 3 TB of lists, 60 GB of grains.
                      Bad{"a_skin_that_lists_thousands_of_neighbours",
                          small_with("run", {"bed.grains=200000000", "neighbours.skin=0.05", "bed.width=1000"}),
                          "neighbours.skin asks for"},
                      Bad{"skin_beyond_its_range", small_with("run", {"neighbours.skin=10"}), "neighbours.skin"},
                      Bad{"a_step_of_1e300th_of_a_second", small_with("run", {"time.dt=1e-300"}), "time.dt"},
                      Bad{"a_time_out_of_1e300_seconds", small_with("settle", {"settle.max_time=1e300"}), "settle.max_time"},
                      // Its rows are too many because the drag lasts 8e7 s: the message names the speed too.
                      Bad{"a_drag_too_slow_to_end", small_with("run", {"drag.speed=1e-9"}),
                          "drag.distance / drag.speed = 8e+07 s"},
                      Bad{"fields_of_1e5_cells", small_with("run", {"fields.cells=100000"}), "fields.cells asks for"},
                      Bad{"intruder_larger_than_the_bed", small_with("run", {"intruder.diameter=0.2"}),
                          "intruder.diameter = 0.2 m does not fit"},
                      Bad{"start_beyond_the_container", small_with("run", {"intruder.start_x=0.5"}),
                          "intruder.start_x = 0.5 m puts the intruder"},
                      Bad{"snapshot_outside_the_run", small_with("run", {"snapshots.times=[0.5]"}),
                          "snapshots.times"},
                      Bad{"snapshot_interval_shorter_than_dt", small_with("run", {"snapshots.interval=1e-5"}),
                          "snapshots.interval = 1e-05 is shorter than time.dt"},
                      Bad{"a_snapshot_every_step_of_80_s",
                          small_with("run", {"drag.speed=1e-3", "snapshots.interval=1e-5"}),
                          "snapshots.interval asks for"},
                      Bad{"no_rows_in_the_window", small_with("run", {"drag.speed=1e4"}), "drag.sample_interval"},
                      Bad{"sample_interval_beyond_the_drag", small_with("run", {"drag.sample_interval=1e308"}),
                          "drag.sample_interval"},
                      Bad{"check_interval_beyond_the_time_out", small_with("settle", {"settle.check_interval=9"}),
                          "settle.check_interval"},
                      Bad{"unknown_subcommand", "frobnicate " + small, "unknown subcommand"},
                      Bad{"set_without_value", "run " + small + " --set drag.speed", "--set"},
                      Bad{"unknown_option", "run " + small + " --frobnicate", "frobnicate"},
                      Bad{"missing_config", "run /no/such/config.toml", "config.toml"},
                      Bad{"settle_time_out", small_with("settle", {"settle.max_time=0.1"}), "settle.max_time"}),
    [](const auto& info) { return info.param.name; });

// Outputs that cannot be written, or would overwrite an input, are refused before anything runs (exit 2, one
// line naming the option), and the inputs are left as they were.
TEST(Cli, OutputsThatCannotBeWrittenOrWouldOverwriteAnInputAreRefused) {
  const auto dir = scratch("cli-outputs");
  const std::filesystem::path config = dir / "c.toml";
  std::filesystem::copy_file(small, config);
  const std::string c = config.string(), d = dir.string();
  const std::string long_name(240, 'x');
  for (const auto& [args, mention] : std::vector<std::pair<std::string, std::string>>{
           {"run " + c + " --out " + c, "--out"},
           {"run " + c + " --out " + d + "/../" + dir.filename().string() + "/c.toml", "would be overwritten"},
           {"run " + c + " --out " + d + "/r.h5 --checkpoint " + d + "/r.h5", "--checkpoint"},
           {"run " + c + " --out " + d, "not a regular file"},
           {"run " + c + " --out " + d + "/", "not a file name"},
           {"run " + c + " --out ''", "not a file name"},
           {"run " + c + " --out /dev/null", "not a regular file"},
           {"settle " + c + " --out " + d + "/" + long_name, "too long"},
           {"run " + c + " --out " + d + "/no/such/dir/r.h5", "does not exist"}}) {
    SCOPED_TRACE(args);
    const Outcome o = graindrag(args);
    EXPECT_EQ(o.status, 2) << o.err;
    EXPECT_NE(o.err.find(mention), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << "one line: " << o.err;
  }
  std::ifstream a(small), b(config);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);  // only the config
}

// A directory no file can be made in is found before the run, for the result and for the checkpoint: /proc/self
// refuses even root, whom access(2) tells it may write anywhere (a read-only /sys ran the whole drag first); a
// directory without write permission refuses everyone else.
TEST(Cli, ADirectoryNoFileCanBeMadeInIsRefusedBeforeTheRun) {
  const auto dir = scratch("cli-unwritable");
  const std::filesystem::path locked = dir / "locked";
  std::filesystem::create_directory(locked);
  std::filesystem::permissions(locked, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  std::vector<std::string> places;
  if (std::filesystem::is_directory("/proc/self")) places.push_back("/proc/self");
  if (::geteuid() != 0) places.push_back(locked.string());
  ASSERT_FALSE(places.empty()) << "neither /proc nor a user without root to test with";
  for (const std::string& place : places)
    for (const auto& [args, option] :
         {std::pair{"run " + small + " --out " + place + "/r.h5", "--out"},
          {"run " + small + " --out " + (dir / "r.h5").string() + " --checkpoint " + place + "/c.h5", "--checkpoint"}}) {
      SCOPED_TRACE(args);
      const Outcome o = graindrag(args);
      EXPECT_EQ(o.status, 2) << o.err;
      EXPECT_NE(o.err.find(option), std::string::npos) << o.err;
      EXPECT_NE(o.err.find("not writable"), std::string::npos) << o.err;
      EXPECT_FALSE(std::filesystem::exists(dir / "r.h5"));
    }
  std::filesystem::permissions(locked, std::filesystem::perms::owner_all);
}

// A bed whose contents are damaged is bad input like a config: exit 2 naming the file and what is wrong (damaged
// with Debian's h5py, one value at a time).
TEST(Cli, BedWithDamagedContentsIsRefusedNamingWhatIsWrong) {
  const auto dir = scratch("cli-damaged");
  const std::string bed = (dir / "bed.h5").string();
  ASSERT_EQ(graindrag("settle " + small + " --out " + bed).status, 0);
  for (const auto& [edit, mention] : std::vector<std::pair<std::string, std::string>>{
           {"f['bed/grains/radius'][3] = -1", "radius"},
           {"f['bed/grains/mass'][3] = float('nan')", "mass"},
           {"f['bed/grains/vx'][5] = float('inf')", "non-finite vx"},
           {"f['bed/grains/x'][7] = 5.0", "outside the container"},
           {"f['bed/grains/x'][8] = f['bed/grains/x'][9]; f['bed/grains/y'][8] = f['bed/grains/y'][9]", "overlap"},
           {"f['bed/intruder'].attrs['x'] = float('nan')", "intruder"},
           {"f['settle'].attrs['surface_height'] = float('nan')", "surface height"},
           {"f['bed/grains/id'][0] = f['bed/grains/id'][1]", "ids"}}) {
    SCOPED_TRACE(edit);
    const std::string damaged = (dir / "damaged.h5").string();
    std::filesystem::copy_file(bed, damaged, std::filesystem::copy_options::overwrite_existing);
    ASSERT_EQ(std::system(("/usr/bin/python3 -c \"import h5py; f = h5py.File('" + damaged + "', 'r+'); " + edit +
                           "; f.close()\"").c_str()),
              0);
    const Outcome o = graindrag("run " + small + " --bed " + damaged + " --out " + (dir / "o.h5").string());
    EXPECT_EQ(o.status, 2) << o.err;
    EXPECT_NE(o.err.find(mention), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("damaged.h5"), std::string::npos) << o.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "o.h5"));
  }
}

// settle uses no drag key, so a drag that could not run does not stop it; every --threads says what it accepts.
TEST(Cli, SettleIgnoresTheDragKeysAndThreadsNamesItsRange) {
  const auto dir = scratch("cli-settle-drag");
  for (const char* drag : {"--set drag.distance=5 --set drag.speed=1e4", "--set drag.speed=1e-9"}) {
    const Outcome ok = graindrag("settle " + small + " " + drag + " --out " + (dir / "b.h5").string());
    EXPECT_EQ(ok.status, 0) << drag << ": " << ok.err;
    std::filesystem::remove(dir / "b.h5");
  }
  const std::string sweep = std::string(GRAINDRAG_SOURCE_DIR) + "/tests/sweep/small.toml";
  for (const char* threads : {"0", "abc", "-2"})
    for (const std::string& command : {"run " + small + " --out " + (dir / "o.h5").string(),
                                       "sweep " + sweep + " --dir " + (dir / "sweep").string()}) {
      const Outcome o = graindrag(command + " --threads " + threads);
      EXPECT_EQ(o.status, 2) << command << ": " << o.err;
      EXPECT_NE(o.err.find("--threads must be a whole number from 1 to 4096"), std::string::npos) << o.err;
      EXPECT_FALSE(std::filesystem::exists(dir / "sweep")) << command;
    }
}

// A full file system during each kind of write (a bed, a result, a checkpoint, a sweep's files), made with a file
// size limit (ulimit -f; SIGXFSZ ignored, so writes fail with EFBIG as on a full disk): exit 1 with the error,
// no crash in the HDF5 library's exit handler, and no file left half written.
TEST(Cli, AFullFileSystemIsAnErrorNotACrashAndLeavesNothingHalfWritten) {
  const auto dir = scratch("cli-full");
  const std::string bed = (dir / "bed.h5").string();
  ASSERT_EQ(graindrag("settle " + small + " --out " + bed).status, 0);
  const std::string bin = std::string(GRAINDRAG_BINARY_DIR) + "/graindrag ";
  for (const auto& [args, blocks] : std::vector<std::pair<std::string, int>>{
           {"settle " + small + " --out " + (dir / "b2.h5").string(), 40},
           {"run " + small + " --bed " + bed + " --out " + (dir / "r.h5").string(), 200},
           {"run " + small + " --bed " + bed + " --checkpoint " +
                (dir / "c.h5").string() + " --out " + (dir / "r.h5").string(), 100},
           {"sweep " + source_path("tests/sweep/small.toml").string() + " --dir " + (dir / "sweep").string() +
                " --threads 1", 100}}) {
    SCOPED_TRACE(args);
    const auto [status, err] = shell("sh -c \"trap '' XFSZ; ulimit -f " + std::to_string(blocks) + "; exec " + bin +
                                     args + "\" 2>&1 >/dev/null");
    ASSERT_NE(status, -1) << "killed by a signal: " << err;
    EXPECT_EQ(status, 1) << err;
    for (const char* f : {"b2.h5", "r.h5", "c.h5"}) EXPECT_FALSE(std::filesystem::exists(dir / f)) << f;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
      EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
  // The table: the sweep finished, then aggregated again on a full disk leaves the tables it had.
  const std::filesystem::path sweep = dir / "sweep";
  ASSERT_EQ(graindrag("sweep " + source_path("tests/sweep/small.toml").string() + " --dir " + sweep.string() +
                      " --threads 1 --retry-failed").status, 0);
  const auto bytes = [](const std::filesystem::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string csv = bytes(sweep / "results.csv"), h5 = bytes(sweep / "results.h5");
  const auto [status, err] = shell("sh -c \"trap '' XFSZ; ulimit -f 4; exec " + bin + "aggregate " + sweep.string() +
                                   "\" 2>&1 >/dev/null");
  ASSERT_NE(status, -1) << "killed by a signal: " << err;
  EXPECT_EQ(status, 1) << err;
  EXPECT_EQ(bytes(sweep / "results.csv"), csv);
  EXPECT_EQ(bytes(sweep / "results.h5"), h5);
  for (const auto& e : std::filesystem::directory_iterator(sweep))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

// keys --json is valid JSON (read by Debian's python3) and holds the keys of the Markdown table, in its order.
TEST(Cli, KeysAsJsonHoldTheTablesKeys) {
  const std::string bin = std::string(GRAINDRAG_BINARY_DIR) + "/graindrag";
  const std::string cmd = bin + " keys --json | /usr/bin/python3 -c \"import json, sys; "
                          "print(' '.join(k['key'] for k in json.load(sys.stdin)))\"; " + bin +
                          " keys | /usr/bin/python3 -c \"import sys; q = chr(96); print(' '.join(l.split(q)[1] for l in "
                          "sys.stdin if l.startswith('| ' + q)))\"";
  const auto [status, out] = shell(cmd);
  ASSERT_EQ(status, 0);
  const std::size_t nl = out.find('\n');
  ASSERT_NE(nl, std::string::npos);
  EXPECT_GT(nl, 200u);
  EXPECT_EQ(out.substr(0, nl + 1), out.substr(nl + 1)) << out;
}

TEST(Cli, PresetsListsTheShippedConfigsByKind) {
  const auto [status, out] = shell(std::string(GRAINDRAG_BINARY_DIR) + "/graindrag presets");
  ASSERT_EQ(status, 0);
  for (const auto& [file, kind] : {std::pair{"default.toml", "replica"}, {"deep.toml", "replica"},
                                   {"sweep-paper-full.toml", "sweep"}, {"sweep-demo.toml", "sweep"},
                                   {"sweep-paper-full-fidelity.toml", "sweep"}}) {  // a variant is a sweep
    const std::size_t at = out.find(std::string("/") + file);
    ASSERT_NE(at, std::string::npos) << file << " in " << out;
    const std::string line = out.substr(at, out.find('\n', at) - at);
    EXPECT_NE(line.find(kind), std::string::npos) << line;
  }
  // One column for the kinds, however long the names.
  std::set<std::size_t> kind_column;
  for (std::size_t at = 0; at < out.size(); at = out.find('\n', at) + 1) {
    const std::string line = out.substr(at, out.find('\n', at) - at);
    kind_column.insert(std::min(line.find(" replica "), line.find(" sweep ")));
  }
  EXPECT_EQ(kind_column.size(), 1u) << out;
}

// fit on a table: the rows that match, the weighted fit as one JSON line; a missing column is bad input.
TEST(Cli, FitOfATableColumn) {
  const auto dir = scratch("cli-fit");
  std::ofstream(dir / "t.csv") << "# units: ,m s-1,N,N\nshape,speed,drag_mean,drag_sem\ncircle,1,3,0.1\n"
                                  "circle,2,5,0.1\ncircle,3,7,0.1\nhalf-circle,1,100,0.1\n";
  const std::string bin = std::string(GRAINDRAG_BINARY_DIR) + "/graindrag fit " + (dir / "t.csv").string();
  const auto [status, out] = shell(bin + " --x speed --y drag_mean --sigma drag_sem --degree 1 --where shape=circle");
  ASSERT_EQ(status, 0);
  EXPECT_NE(out.find("\"points\": 3, \"coefficients\": [1, 2]"), std::string::npos) << out;
  EXPECT_NE(out.find("\"x_unit\": \"m s-1\", \"y_unit\": \"N\""), std::string::npos) << out;
  // A table written before the units line (results/paper-figures.csv of older builds) is read the same.
  std::ofstream(dir / "old.csv") << "shape,speed,drag_mean,drag_sem\ncircle,1,3,0.1\ncircle,2,5,0.1\n";
  const auto [old_status, old_out] = shell(std::string(GRAINDRAG_BINARY_DIR) + "/graindrag fit " +
                                           (dir / "old.csv").string() + " --x speed --y drag_mean --degree 1");
  EXPECT_EQ(old_status, 0);
  EXPECT_NE(old_out.find("\"coefficients\": [1, 2]"), std::string::npos) << old_out;
  EXPECT_NE(old_out.find("\"x_unit\": \"\""), std::string::npos) << old_out;
  const Outcome bad = graindrag("fit " + (dir / "t.csv").string() + " --x speed --y lift_mean");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("no column lift_mean"), std::string::npos) << bad.err;
}

TEST(Cli, ATableUsedAsAKeyIsNamedAsATable) {
  const auto dir = scratch("cli-table");
  std::ofstream(dir / "t.toml") << "seed = 3\n[[bed]]\ngrains = 12\n";
  const Outcome o = graindrag("config " + (dir / "t.toml").string());
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("bed is a table of keys (bed.grains"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("write [bed] with key = value lines"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("did you mean seed"), std::string::npos) << o.err;
  // On the command line the remedy is a member's full name.
  const Outcome set = graindrag("config " + small + " --set drag=1");
  EXPECT_EQ(set.status, 2);
  EXPECT_NE(set.err.find("--set: drag is a table of keys (drag.speed"), std::string::npos) << set.err;
  EXPECT_NE(set.err.find("--set drag.NAME=VALUE"), std::string::npos) << set.err;
}

TEST(Cli, MalformedTomlNamesTheLine) {
  const auto dir = scratch("cli-toml");
  std::ofstream(dir / "bad.toml") << "seed = 3\n[bed]\ngrains = = 12\n";
  const Outcome o = graindrag("run " + (dir / "bad.toml").string() + " --out " + (dir / "o.h5").string());
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("bad.toml:3"), std::string::npos) << o.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "o.h5"));
}

TEST(Cli, MismatchedBedIsRefused) {
  const auto dir = scratch("cli-bed");
  const std::string bed = (dir / "bed.h5").string();
  ASSERT_EQ(graindrag("settle " + small + " --out " + bed).status, 0);
  for (const std::string set : {"seed=5", "intruder.shape=half-circle", "intruder.depth=0.03", "bed.grains=1000"}) {
    const Outcome o = graindrag("run " + small + " --set " + set + " --bed " + bed + " --out " + (dir / "o.h5").string());
    EXPECT_EQ(o.status, 2) << set << ": " << o.err;
    EXPECT_NE(o.err.find(set.substr(0, set.find('='))), std::string::npos) << o.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "o.h5"));
  }
  const Outcome missing = graindrag("run " + small + " --bed " + (dir / "none.h5").string() + " --out " + (dir / "o.h5").string());
  EXPECT_EQ(missing.status, 2) << missing.err;
}

// Input files of the wrong kind, or of another run, are bad input: exit 2 naming the file, nothing written.
TEST(Cli, ForeignBedsAndCheckpointsAreRefused) {
  const auto dir = scratch("cli-foreign");
  const std::string bed = (dir / "bed.h5").string(), text = (dir / "notes.h5").string();
  ASSERT_EQ(graindrag("settle " + small + " --out " + bed).status, 0);
  std::ofstream(text) << "not HDF5\n";
  const std::string out = " --out " + (dir / "o.h5").string();
  for (const std::string& args : {"--bed " + text, "--checkpoint " + text, "--checkpoint " + bed}) {
    const Outcome o = graindrag("run " + small + " " + args + out);
    EXPECT_EQ(o.status, 2) << args << ": " << o.err;
    EXPECT_NE(o.err.find(args.substr(args.rfind(' ') + 1)), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << "one line: " << o.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "o.h5")) << args;
  }
}

TEST(Cli, BlowUpStopsWithStatus3NamingStepAndRemedy) {
  const auto dir = scratch("cli-blowup");
  // A dt inside the stable limit (validation refuses beyond it) whose impacts overlap more than a strict
  // safety.max_overlap allows. The worst overlap of the settling peaks near 0.1 later on, where the trajectory
  // decides it; 0.05 is passed at step 477, before rounding has parted trajectories.
  const Outcome o = graindrag("run " + small + " --set time.dt=1.1e-4 --set safety.max_overlap=0.05 --out " +
                              (dir / "o.h5").string());
  EXPECT_EQ(o.status, 3) << o.err;
  EXPECT_NE(o.err.find("step"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("smaller time.dt"), std::string::npos) << o.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(Cli, BedThatWillNotSettleStopsWithStatus4) {
  const auto dir = scratch("cli-norest");
  const Outcome o = graindrag("settle " + small +
                              " --set settle.max_time=0.6 --set settle.median_speed=1e-12 --out " + (dir / "b.h5").string());
  EXPECT_EQ(o.status, 4) << o.err;
  EXPECT_NE(o.err.find("settle.max_time"), std::string::npos) << o.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace gd::test

namespace gd::test {
namespace {

TEST(Cli, ConfigKeysDocumentationIsUpToDate) {
  const auto [status, keys] = shell(std::string(GRAINDRAG_BINARY_DIR) + "/graindrag keys");
  ASSERT_EQ(status, 0);
  std::ifstream doc(source_path("docs/config.md"));
  const std::string text((std::istreambuf_iterator<char>(doc)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(keys), std::string::npos) << "docs/config.md is stale: regenerate it from `graindrag keys`";
}

}  // namespace
}  // namespace gd::test
