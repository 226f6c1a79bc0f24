// One replica end to end on a small bed: the physics has the right sign, the result file is complete and
// consistent, and the same inputs give the same bits whether settled inline, from a bed file, twice, or
// resumed from a checkpoint.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <vector>

#include "io/compare.hpp"
#include "io/h5.hpp"
#include "parallel/tbb_executor.hpp"
#include "store/bed_file.hpp"
#include "store/checkpoint_file.hpp"
#include "store/replica_file.hpp"
#include "tests/replica_support.hpp"

namespace gd::test {
namespace {

std::map<std::string, double> summary_of(const Replica& r) {
  std::map<std::string, double> m;
  for (const auto& e : r.summary()) m[e.name] = e.value;
  return m;
}

// One inline run shared by the tests below (settling takes most of the time).
struct Inline {
  cfg::Config config = small_config();
  ReplicaSpec spec = to_spec(config, "small.toml");
  std::filesystem::path dir = scratch("replica");
  std::filesystem::path result = dir / "inline.h5";
  std::optional<Bed> bed;
  std::map<std::string, double> summary;
  std::vector<double> drag_series;
  Inline() {
    Replica r = Replica::fresh(spec);
    run_to_end(r, [&](Replica& rr, Replica::Stop s) {
      if (s == Replica::Stop::Settled) bed = rr.bed();
      return false;
    });
    store::write_replica(result, r, config);
    summary = summary_of(r);
    drag_series = r.series().columns[TimeSeries::Drag];
  }
};
const Inline& inline_run() {
  static const Inline run;
  return run;
}

// Writes r's result to `path`: whether it holds the bits the result at `reference` holds, but for provenance and
// timings (the first difference otherwise).
::testing::AssertionResult same_result(const std::filesystem::path& reference, const std::filesystem::path& path,
                                       const Replica& r, const cfg::Config& config) {
  store::write_replica(path, r, config);
  std::string diff;
  if (io::same_except_provenance(reference, path, store::kTimingAttributes, &diff))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << diff;
}

TEST(Replica, CircleFeelsPositiveDragAndLift) {
  const auto& s = inline_run().summary;
  EXPECT_GT(s.at("drag_mean"), 3 * s.at("drag_sem"));
  EXPECT_GT(s.at("lift_mean"), 2 * s.at("lift_sem"));
  // The bottom of the circle is pushed up harder than the top is pushed down (hydrostatic pressure).
  EXPECT_GT(s.at("lift_bottom_mean"), -s.at("lift_top_mean"));
  EXPECT_NEAR(s.at("lift_top_mean") + s.at("lift_bottom_mean"), s.at("lift_mean"), 1e-12);
  EXPECT_EQ(s.at("lift_flat_mean"), 0.0);  // a circle has no flat side
  EXPECT_GT(s.at("contacts_mean"), 1.0);
  EXPECT_NEAR(s.at("depth"), 0.035, 0.01);  // measured surface vs expected
  EXPECT_EQ(s.at("particle_steps"), s.at("steps") * 1200);
}

TEST(Replica, ResultFileHoldsEveryDatasetWithConsistentShapes) {
  const io::h5::File f = io::h5::File::open(inline_run().result.string());
  const io::h5::Group root = f.root();
  const io::h5::Group summary = root.open_group("summary");
  for (const char* a : {"drag_mean", "drag_sem", "lift_mean", "lift_sem", "lift_top_mean", "lift_bottom_mean",
                        "contacts_mean", "surface_height", "depth", "steps", "grains", "particle_steps",
                        "wall_seconds"})
    EXPECT_TRUE(summary.has_attr(a)) << a;
  const io::h5::Group settle = root.open_group("settle");
  for (const char* a : {"time", "ke_per_grain", "median_speed", "max_speed"}) EXPECT_TRUE(settle.has_attr(a)) << a;
  io::h5::Dims d;
  const std::size_t rows = root.open_group("timeseries").read<double>("time", &d).size();
  EXPECT_GT(rows, 70u);
  for (int c = 0; c < TimeSeries::kColumns; ++c) {
    EXPECT_EQ(root.open_group("timeseries").read<double>(TimeSeries::name(c)).size(), rows);
    EXPECT_EQ(root.open_group("timeseries").unit(TimeSeries::name(c)), TimeSeries::unit(c));
  }
  for (const char* p : {"phi", "lift", "drag", "contacts"}) EXPECT_EQ(root.open_group("profiles").read<double>(p).size(), 72u);
  for (const char* p : {"number_density", "packing_fraction", "vx", "vy"}) {
    root.open_group("fields").read<double>(p, &d);
    EXPECT_EQ(d, (io::h5::Dims{12, 12})) << p;
  }
  root.open_group("fields").read<std::uint64_t>("count", &d);  // a count: an integer
  EXPECT_EQ(d, (io::h5::Dims{12, 12}));
  EXPECT_EQ(summary.attr_u64("grains"), 1200u);
  EXPECT_EQ(summary.attr_u64("steps") * 1200, summary.attr_u64("particle_steps"));
  root.open_group("particles/all/position").read<double>("value", &d);
  EXPECT_EQ(d, (io::h5::Dims{2, 1200, 2}));
  EXPECT_TRUE(std::filesystem::exists(inline_run().dir / "inline.xdmf"));
  EXPECT_TRUE(std::filesystem::exists(inline_run().dir / "inline.intruder.xdmf"));
  EXPECT_FALSE(root.read_string("config").empty());
  // Profiles sum to the totals: the mean lift over the window equals the sum over the bins.
  double lift = 0;
  for (double v : root.open_group("profiles").read<double>("lift")) lift += v;
  EXPECT_NEAR(lift, inline_run().summary.at("lift_mean"), 0.05 * std::fabs(inline_run().summary.at("lift_mean")));
}

TEST(Replica, ReadableByH5py) {
  const std::string cmd = "/usr/bin/python3 " + source_path("tests/check_replica_h5.py").string() + " " +
                          inline_run().result.string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

// The XDMF files of a real run, read by meshio (Debian's python3-meshio, which scripts/setup.sh installs), give
// the frames of the HDF5 file and the intruder's outline, a circle of its radius about its centre in each frame.
TEST(Replica, XdmfReadByMeshioMatchesTheSnapshots) {
  const Inline& in = inline_run();
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << "/usr/bin/python3 " << source_path("tests/check_xdmf_meshio.py").string() << ' ' << in.result.string() << ' '
      << store::xdmf_path(in.result).string() << ' ' << store::intruder_xdmf_path(in.result).string() << ' '
      << 0.5 * in.spec.intruder_diameter;
  EXPECT_EQ(std::system(cmd.str().c_str()), 0) << cmd.str();
}

TEST(Replica, BedFromSettleReusedByRunIsBitIdenticalToSettlingInline) {
  const Inline& in = inline_run();
  const std::filesystem::path bed = in.dir / "bed.h5", reused = in.dir / "reused.h5";
  store::write_bed(bed, *in.bed, in.config);
  Replica r = Replica::from_bed(in.spec, store::read_bed(bed, in.config));
  run_to_end(r);
  EXPECT_TRUE(same_result(in.result, reused, r, in.config));
}

TEST(Replica, SameSeedSameBitsOtherSeedOtherBits) {
  const Inline& in = inline_run();
  Replica again = Replica::fresh(in.spec);
  run_to_end(again);
  EXPECT_TRUE(same_result(in.result, in.dir / "again.h5", again, in.config));

  const cfg::Config other_cfg = small_config({"seed=4"});
  Replica other = Replica::fresh(to_spec(other_cfg, "small.toml"));
  run_to_end(other);
  EXPECT_FALSE(same_result(in.result, in.dir / "other.h5", other, other_cfg));
}

TEST(Replica, ResumedFromCheckpointsFinishesBitIdentical) {
  const Inline& in = inline_run();
  const std::filesystem::path ckpt = in.dir / "ckpt.h5";
  // Stop at the 3rd checkpoint (settling) and again at the first one of the drag, each time rebuilding
  // the replica from the file alone.
  std::optional<Replica> r(Replica::fresh(in.spec));
  int checkpoints = 0, resumes = 0;
  bool resumed_in_drag = false;
  for (;;) {
    const Replica::Stop s = r->advance();
    if (s == Replica::Stop::Done) break;
    if (s != Replica::Stop::Checkpoint) continue;
    ++checkpoints;
    const bool drag = r->phase() == Phase::Drag;
    if (checkpoints == 3 || (drag && !resumed_in_drag)) {
      store::write_checkpoint(ckpt, r->state(), in.config);
      r.reset();
      r.emplace(Replica::resume(in.spec, store::read_checkpoint(ckpt, in.config)));
      ++resumes;
      resumed_in_drag = resumed_in_drag || drag;
    }
  }
  EXPECT_EQ(resumes, 2);
  EXPECT_TRUE(same_result(in.result, in.dir / "resumed.h5", *r, in.config));
}

// settle.sleep: grains fall asleep while the bed settles, the sleep state is part of a settling checkpoint (a
// replica resumed there finishes bit-identical), the bed still reaches the rest criterion, and it rests at the
// height of the bed settled awake from the same poured grains.
TEST(Replica, SettlingAsleepRestsLikeTheAwakeBedAndResumesBitIdentical) {
  const Inline& awake = inline_run();
  const cfg::Config config = small_config({"settle.sleep=true"});
  const ReplicaSpec spec = to_spec(config, "small.toml");
  const std::filesystem::path dir = scratch("settle-sleep");

  Replica straight = Replica::fresh(spec);
  std::optional<Bed> bed;
  std::size_t most_asleep = 0;
  run_to_end(straight, [&](Replica& r, Replica::Stop s) {
    if (r.phase() == Phase::Settle && s == Replica::Stop::Checkpoint) {
      const ReplicaState st = r.state();
      EXPECT_EQ(st.sleep.size(), st.grains.size());
      most_asleep = std::max<std::size_t>(most_asleep, std::count(st.sleep.mobile.begin(), st.sleep.mobile.end(), 0.0));
    }
    if (s == Replica::Stop::Settled) bed = r.bed();
    if (r.phase() == Phase::Drag && s == Replica::Stop::Checkpoint) {
      EXPECT_TRUE(r.state().sleep.mobile.empty()) << "the drag starts with every grain awake and sleep.enabled off";
    }
    return false;
  });
  ASSERT_TRUE(bed);
  EXPECT_GT(most_asleep, spec.bed.grains / 4) << "most of a settling bed should fall asleep before it rests";
  EXPECT_NEAR(bed->settle.surface_height, awake.bed->settle.surface_height, spec.bed.d_large);
  EXPECT_LT(bed->settle.max_speed, spec.settle.max_speed);
  store::write_replica(dir / "straight.h5", straight, config);

  const std::filesystem::path ckpt = dir / "ckpt.h5";
  std::optional<Replica> r(Replica::fresh(spec));
  int checkpoints = 0;
  for (;;) {
    const Replica::Stop s = r->advance();
    if (s == Replica::Stop::Done) break;
    if (s != Replica::Stop::Checkpoint || r->phase() != Phase::Settle || ++checkpoints % 2) continue;
    store::write_checkpoint(ckpt, r->state(), config);
    r.reset();
    r.emplace(Replica::resume(spec, store::read_checkpoint(ckpt, config)));
  }
  EXPECT_GE(checkpoints, 4);
  EXPECT_TRUE(same_result(dir / "straight.h5", dir / "resumed.h5", *r, config));
}

// A drag from `bed` rebuilt from its checkpoint file at every checkpoint; on_resume sees each state read back.
template <class F>
Replica drag_resumed_at_every_checkpoint(const ReplicaSpec& spec, const cfg::Config& config, const Bed& bed,
                                         const std::filesystem::path& ckpt, F&& on_resume) {
  std::optional<Replica> r(Replica::from_bed(spec, bed));
  while (r->advance() != Replica::Stop::Done) {
    store::write_checkpoint(ckpt, r->state(), config);
    r.reset();
    ReplicaState st = store::read_checkpoint(ckpt, config);
    on_resume(st);
    r.emplace(Replica::resume(spec, std::move(st)));
  }
  return std::move(*r);
}

// `straight`, run to its end from the inline run's bed, against the same drag resumed at every checkpoint (at least
// twice): the same result file. The files are named NAME-straight.h5, NAME-ckpt.h5 and NAME-resumed.h5.
void expect_resumed_at_every_checkpoint_the_same(const Inline& in, const std::string& name, const ReplicaSpec& spec,
                                                 const cfg::Config& config, const Replica& straight) {
  store::write_replica(in.dir / (name + "-straight.h5"), straight, config);
  int resumes = 0;
  const Replica r = drag_resumed_at_every_checkpoint(spec, config, *in.bed, in.dir / (name + "-ckpt.h5"),
                                                     [&](const ReplicaState&) { ++resumes; });
  EXPECT_GE(resumes, 2);
  EXPECT_TRUE(same_result(in.dir / (name + "-straight.h5"), in.dir / (name + "-resumed.h5"), r, config));
}

// Frames every snapshots.interval besides the listed times, carried through checkpoints: the frame taken at a
// checkpoint holds the grains' spin and the intruder of the checkpoint file, and a drag resumed at every checkpoint
// writes the same frames as the one that never stopped.
TEST(Replica, FramesEveryIntervalBesidesTheTimesSurviveCheckpoints) {
  const Inline& in = inline_run();
  // The drag lasts 0.08 s; checkpoints every 0.03 s.
  const cfg::Config config = small_config({"snapshots.times=[0.0, 0.03]", "snapshots.interval=0.02"});
  const ReplicaSpec spec = to_spec(config, "small.toml");
  const std::vector<double> expected{0.0, 0.02, 0.03, 0.04, 0.06, 0.08};
  Replica straight = Replica::from_bed(spec, *in.bed);
  run_to_end(straight);
  store::write_replica(in.dir / "frames-straight.h5", straight, config);

  int checked = 0;
  const Replica r = drag_resumed_at_every_checkpoint(spec, config, *in.bed, in.dir / "frames-ckpt.h5",
                                                     [&](const ReplicaState& st) {
    if (std::fabs(st.time - 0.03) >= 0.5 * spec.system.dt) return;
    ASSERT_EQ(st.frames.size(), 3u);
    const Frame& f = st.frames.back();
    EXPECT_EQ(f.step, static_cast<std::int64_t>(st.steps));
    for (std::size_t i = 0; i < st.grains.size(); ++i) EXPECT_EQ(f.omega[st.grains.id[i]], st.grains.omega[i]) << i;
    EXPECT_EQ(f.intruder_x, st.intruder->x);
    ++checked;
  });
  EXPECT_EQ(checked, 1);
  EXPECT_TRUE(same_result(in.dir / "frames-straight.h5", in.dir / "frames-resumed.h5", r, config));

  const io::h5::File f = io::h5::File::open((in.dir / "frames-straight.h5").string());
  const io::h5::Group all = f.root().open_group("particles/all");
  const std::vector<double> times = all.open_group("omega").read<double>("time");
  const std::vector<std::int64_t> steps = all.open_group("omega").read<std::int64_t>("step");
  ASSERT_EQ(times.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(times[k], expected[k], 0.5 * spec.system.dt) << k;
    EXPECT_EQ(steps[k], std::llround(expected[k] / spec.system.dt)) << k;
  }
  io::h5::Dims d;
  all.open_group("omega").read<double>("value", &d);
  EXPECT_EQ(d, (io::h5::Dims{expected.size(), 1200}));
  const std::vector<double> intruder = f.root().open_group("particles/intruder/position").read<double>("value", &d);
  EXPECT_EQ(d, (io::h5::Dims{expected.size(), 1, 2}));
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const double t = static_cast<double>(steps[k]) * spec.system.dt;
    EXPECT_NEAR(intruder[2 * k], spec.start_x + spec.drag.speed * t, 1e-9) << k;
    EXPECT_DOUBLE_EQ(intruder[2 * k + 1], spec.intruder_height()) << k;
  }
}

// A checkpoint's measurements are input like its grains: a damaged phase, clock, series, profile, field or frame is
// refused naming what is wrong (it used to resume into a crash or a result with other numbers), and its config is
// compared as a config, not as text (a checkpoint of an older build, which wrote the same values differently, is
// taken; one of other values is refused naming the key).
TEST(Replica, DamagedCheckpointIsRefusedNamingWhatIsWrong) {
  const Inline& in = inline_run();
  const cfg::Config config = small_config({"snapshots.interval=0.02"});
  const ReplicaSpec spec = to_spec(config, "small.toml");
  Replica r = Replica::from_bed(spec, *in.bed);
  while (r.advance() != Replica::Stop::Checkpoint) {
  }
  ASSERT_EQ(r.phase(), Phase::Drag);
  ASSERT_GT(r.state().series.rows(), 0u);
  ASSERT_FALSE(r.state().frames.empty());
  const std::filesystem::path ckpt = in.dir / "damaged-ckpt-source.h5", damaged = in.dir / "damaged-ckpt.h5";
  store::write_checkpoint(ckpt, r.state(), config);
  const auto edited = [&](const std::string& edit) {
    std::filesystem::copy_file(ckpt, damaged, std::filesystem::copy_options::overwrite_existing);
    const std::string cmd = "/usr/bin/python3 -c \"import h5py, numpy as np; f = h5py.File('" + damaged.string() +
                            "', 'r+'); c = f['checkpoint']; " + edit + "; f.close()\"";
    return std::system(cmd.c_str()) == 0;
  };
  const auto truncate = [](const std::string& name) {
    return "d = c['" + name + "'][:-1]; del c['" + name + "']; c['" + name + "'] = d";
  };
  for (const auto& [edit, mention] : std::vector<std::pair<std::string, std::string>>{
           {"c.attrs['phase'] = np.int64(7)", "phase 7"},
           {"c.attrs['time'] = float('nan')", "time"},
           {truncate("series/drag"), "column drag"},
           {"c['series/lift'][2] = float('inf')", "column lift"},
           {truncate("profiles/lift"), "profiles/lift"},
           {"c['profiles'].attrs['bins'] = np.int64(10)", "profiles.bins"},
           {"c['fields/count'][0] = float('nan')", "fields/count"},
           {truncate("frames/0/x"), "frames/0/x"},
           {"c.attrs['phase'] = np.int64(256)", "phase 256"},  // Phase is a byte: it would wrap to settling
           {"c.attrs['steps'] = np.uint64(10**12)", "steps = 1000000000000"},
           {"c['frames'].attrs['count'] = np.uint64(2**40)", "frames/count"},  // was an allocation of 2^40 frames
           {"s = c['series']; [(s.__delitem__(k), s.create_dataset(k, data=d)) for k, d in "
            "[(k, s[k][:-1]) for k in list(s) if k != 'pending']]",
            "rows"}}) {  // every column cut alike
    SCOPED_TRACE(edit);
    ASSERT_TRUE(edited(edit));
    try {
      store::read_checkpoint(damaged, config);
      ADD_FAILURE() << "accepted";
    } catch (const store::Mismatch& e) {
      EXPECT_NE(std::string(e.what()).find(mention), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("damaged-ckpt.h5"), std::string::npos) << e.what();
    }
  }
  // The same values written otherwise (a comment, other spacing) are the same config.
  ASSERT_TRUE(edited("t = f['config'][()].decode(); del f['config']; f['config'] = np.bytes_(('# older\\n' + t.replace(' = ', '=')).encode())"));
  EXPECT_EQ(store::read_checkpoint(damaged, config).steps, r.state().steps);
  try {
    store::read_checkpoint(ckpt, small_config({"snapshots.interval=0.02", "drag.speed=0.5"}));
    ADD_FAILURE() << "a checkpoint of another drag.speed accepted";
  } catch (const store::Mismatch& e) {
    EXPECT_NE(std::string(e.what()).find("drag.speed"), std::string::npos) << e.what();
  }
}

// drag.dt_factor: the drag steps by its own time step from a bed settled at time.dt (the bed is accepted: the factor
// does not decide the bed), for the number of steps its travel needs, with the intruder where V t puts it at every
// frame, and a drag resumed at every checkpoint finishes as the one that never stopped.
TEST(Replica, DragStepsByItsOwnTimeStep) {
  const Inline& in = inline_run();
  const cfg::Config config = small_config({"drag.dt_factor=2.5", "snapshots.interval=0.02"});
  const ReplicaSpec spec = to_spec(config, "small.toml");
  const double dt = 2.5 * in.spec.system.dt;
  ASSERT_EQ(spec.system.dt, in.spec.system.dt);
  store::write_bed(in.dir / "dt-bed.h5", *in.bed, in.config);
  Replica straight = Replica::from_bed(spec, store::read_bed(in.dir / "dt-bed.h5", config));
  run_to_end(straight);
  store::write_replica(in.dir / "dt-straight.h5", straight, config);
  const Replica r = drag_resumed_at_every_checkpoint(spec, config, *in.bed, in.dir / "dt-ckpt.h5", [](const auto&) {});
  EXPECT_TRUE(same_result(in.dir / "dt-straight.h5", in.dir / "dt-resumed.h5", r, config));

  const std::uint64_t steps = std::llround(spec.drag.distance / (spec.drag.speed * dt));
  EXPECT_EQ(summary_of(straight).at("steps"), static_cast<double>(steps));
  const io::h5::File f = io::h5::File::open((in.dir / "dt-straight.h5").string());
  io::h5::Dims d;
  const std::vector<double> intruder = f.root().open_group("particles/intruder/position").read<double>("value", &d);
  const std::vector<std::int64_t> frame_steps =
      f.root().open_group("particles/intruder/position").read<std::int64_t>("step");
  const std::vector<double> times = f.root().open_group("particles/intruder/position").read<double>("time");
  ASSERT_EQ(d[0], 5u);  // 0, 0.02, ..., 0.08, the listed 0 and 0.04 taken once
  for (std::size_t k = 0; k < d[0]; ++k) {
    EXPECT_NEAR(times[k], static_cast<double>(frame_steps[k]) * dt, 1e-12) << k;
    EXPECT_NEAR(intruder[2 * k], spec.start_x + spec.drag.speed * times[k], 1e-9) << k;
  }
}

// drag.cap_time: the drag's slip cap as a time, 1 / cap_time in place of friction.cap_fraction / dt. Given the
// cap_time whose reciprocal is exactly cap_fraction / dt it is the same law, so the drag gives the bits of the run
// without it (and the bed is accepted: the key does not decide it); twice that time is another drag.
TEST(Replica, DragCapTimeIsTheDragsOwnSlipCap) {
  const Inline& in = inline_run();
  const double per_dt = in.spec.system.law.cap_fraction / in.spec.system.dt;
  double tau = 1.0 / per_dt;
  for (int k = 0; k < 8 && 1.0 / tau != per_dt; ++k) tau = std::nextafter(tau, 1.0 / per_dt < tau ? 0.0 : 1.0);
  ASSERT_EQ(1.0 / tau, per_dt);
  auto drag_with = [&](double cap_time) {
    const cfg::Config config = small_config({fmt::format("drag.cap_time={:.17g}", cap_time)});
    Replica r = Replica::from_bed(to_spec(config, "small.toml"), *in.bed);
    run_to_end(r);
    return summary_of(r);
  };
  const auto same = drag_with(tau);
  for (const char* name : {"drag_mean", "lift_mean", "lift_top_mean", "contacts_mean", "steps"})
    EXPECT_EQ(same.at(name), in.summary.at(name)) << name;
  EXPECT_NE(drag_with(2 * tau).at("drag_mean"), in.summary.at("drag_mean"));
}

// drag.precision = "float": the drag's pairs in float from the same bed (the key does not decide the bed). Another
// trajectory, that follows the double one until chaos parts them: the drag of the first ten of its 30 sample rows
// within 1e-4 of double's (they differ by ~1e-6; by the last rows the two are tens of per cent apart, which says
// nothing of float's accuracy: docs/accuracy.md compares their means over seeds), the same steps, the contacts within
// a few tenths; and resumed at every checkpoint (the float records are rebuilt from the state) it finishes as the
// run that never stopped.
TEST(Replica, DragInFloatIsAnotherCloseTrajectoryAndResumesBitIdentical) {
  const Inline& in = inline_run();
  const cfg::Config config = small_config({"drag.precision=float"});
  const ReplicaSpec spec = to_spec(config, "small.toml");
  ASSERT_EQ(spec.drag_law().precision, Precision::Float);
  Replica straight = Replica::from_bed(spec, *in.bed);
  run_to_end(straight);
  const auto s = summary_of(straight);
  EXPECT_EQ(s.at("steps"), in.summary.at("steps"));
  EXPECT_NE(s.at("drag_mean"), in.summary.at("drag_mean"));
  const auto& drag = straight.series().columns[TimeSeries::Drag];
  const auto& drag_double = in.drag_series;
  ASSERT_EQ(drag.size(), drag_double.size());
  ASSERT_GE(drag.size(), 30u);
  for (std::size_t row = 0; row < 10; ++row) EXPECT_NEAR(drag[row] / drag_double[row], 1.0, 1e-4) << "row " << row;
  EXPECT_NEAR(s.at("contacts_mean"), in.summary.at("contacts_mean"), 0.5);
  expect_resumed_at_every_checkpoint_the_same(in, "float", spec, config, straight);
}

// The sleep state (who sleeps, their anchors and rest forces) is part of a checkpoint: a drag with sleeping grains
// resumed at every checkpoint finishes as the one that never stopped.
// With the pairs in double and in float (whose records the sleep keeps too).
TEST(Replica, WithSleepingGrainsResumedAtEveryCheckpointFinishesBitIdentical) {
  const Inline& in = inline_run();
  for (const std::string precision : {"double", "float"}) {
    SCOPED_TRACE(precision);
    const cfg::Config config = small_config({"sleep.enabled=true", "sleep.window=0.01", "sleep.distance=4e-5",
                                             "sleep.wake_acceleration=20000", "sleep.intruder_margin=0.01",
                                             "drag.precision=" + precision});
    const ReplicaSpec spec = to_spec(config, "small.toml");
    Replica straight = Replica::from_bed(spec, *in.bed);
    run_to_end(straight);
    const auto& awake = straight.series().columns[TimeSeries::AwakeFraction];
    EXPECT_LT(*std::min_element(awake.begin(), awake.end()), 0.97);  // dozens of grains fall asleep (and wake)
    expect_resumed_at_every_checkpoint_the_same(in, "sleep-" + precision, spec, config, straight);
  }
}

TEST(Replica, BedOfAnotherRunIsRefusedNamingTheKey) {
  const Inline& in = inline_run();
  const std::filesystem::path bed = in.dir / "bed-refuse.h5";
  store::write_bed(bed, *in.bed, in.config);
  for (const auto& [set, key] : std::vector<std::pair<std::string, std::string>>{
           {"bed.grains=1100", "bed.grains"},
           {"intruder.shape=half-circle", "intruder.shape"},
           {"intruder.depth=0.03", "intruder.depth"},
           {"seed=9", "seed"}}) {
    try {
      store::read_bed(bed, small_config({set}));
      ADD_FAILURE() << "accepted a bed for " << set;
    } catch (const store::Mismatch& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  // The drag's own keys may differ: that is what sharing a bed across speeds means.
  EXPECT_NO_THROW(store::read_bed(bed, small_config({"drag.speed=2.0"})));
}

}  // namespace
}  // namespace gd::test

namespace gd::test {
namespace {

TEST(Replica, TwoThreadsGiveTheSameBits) {
  const Inline& in = inline_run();
  parallel::TbbExecutor exec(2);
  Replica r = Replica::fresh(in.spec);
  r.set_executor(&exec);
  run_to_end(r);
  r.set_executor(nullptr);
  EXPECT_TRUE(same_result(in.result, in.dir / "threads.h5", r, in.config));
}

}  // namespace
}  // namespace gd::test
