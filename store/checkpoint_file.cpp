#include "store/checkpoint_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "config/load.hpp"
#include "config/value.hpp"
#include "io/atomic.hpp"
#include "io/h5.hpp"
#include "io/provenance.hpp"
#include "replica/keys.hpp"
#include "store/contents_check.hpp"
#include "store/field_io.hpp"
#include "store/mismatch.hpp"
#include "store/particles_io.hpp"
#include "store/settle_io.hpp"

namespace gd::store {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace {

// What a checkpoint holds besides the grains, the intruder and the settling report (particles_io.cpp,
// settle_io.cpp), each name with its unit once, for the writer and the reader. Units in H5MD's notation.
using result::Field;
using result::Kind;

// /checkpoint: the phase (a Phase as an integer) and its clock.
constexpr Field kPhase{"phase", "1"};
constexpr Field kTime{"time", "s"}, kSteps{"steps", "1", Kind::count}, kWallSeconds{"wall_seconds", "s"};

// /checkpoint/series: the columns (result::kSeries), and the sums of every column over the open row (no one
// unit) with the number of steps in them.
constexpr std::string_view kPending = "pending";
constexpr Field kPendingSteps{"pending_steps", "1", Kind::count};

// /checkpoint/profiles: the number of bins and of steps summed, and the sums per bin.
constexpr Field kBins{"bins", "1", Kind::count}, kProfileSteps{"steps", "1", Kind::count};
constexpr std::array<Bound<Profiles, std::vector<double>>, 3> kProfileSums{{{{"lift", "N"}, &Profiles::lift},
                                                                            {{"drag", "N"}, &Profiles::drag},
                                                                            {{"contacts", "1"}, &Profiles::contacts}}};

// /checkpoint/fields: the grid, the number of frames summed, and the sums per cell.
constexpr Field kCells{"cells", "1"}, kWindow{"window", "m"}, kFrames{"frames", "1", Kind::count};
constexpr std::array<Bound<Fields, std::vector<double>>, 4> kFieldSums{{{{"count", "1"}, &Fields::count},
                                                                        {{"vx", "m s-1"}, &Fields::vx},
                                                                        {{"vy", "m s-1"}, &Fields::vy},
                                                                        {{"area", "m+2"}, &Fields::area}}};

// /checkpoint/frames/<k>, `count` of them: the frames taken so far.
constexpr Field kFrameCount{"count", "1", Kind::count};
constexpr Field kFrameTime{"time", "s"}, kFrameStep{"step", "1"}, kIntruderX{"intruder_x", "m"},
    kIntruderY{"intruder_y", "m"};
constexpr std::array<Bound<Frame, std::vector<double>>, 6> kFrameArrays{{{{"x", "m"}, &Frame::x},
                                                                         {{"y", "m"}, &Frame::y},
                                                                         {{"vx", "m s-1"}, &Frame::vx},
                                                                         {{"vy", "m s-1"}, &Frame::vy},
                                                                         {{"radius", "m"}, &Frame::radius},
                                                                         {{"omega", "rad s-1"}, &Frame::omega}}};

// /checkpoint/sleep (sleeping grains, in the drag or the settling): the sleep state, one value per grain.
constexpr std::array<Bound<SleepState, AlignedVector<double>>, 7> kSleepArrays{{
    {{"mobile", "1"}, &SleepState::mobile},
    {{"anchor_x", "m"}, &SleepState::anchor_x},
    {{"anchor_y", "m"}, &SleepState::anchor_y},
    {{"mean_fx", "N"}, &SleepState::mean_fx},
    {{"mean_fy", "N"}, &SleepState::mean_fy},
    {{"rest_fx", "N"}, &SleepState::rest_fx},
    {{"rest_fy", "N"}, &SleepState::rest_fy}}};
constexpr Field kAnchorStep{"anchor_step", "1", Kind::count};

void write_series(const io::h5::Group& g, const TimeSeries& s) {
  for (int c = 0; c < TimeSeries::kColumns; ++c)
    g.write(TimeSeries::name(c), std::span<const double>(s.columns[c]), {s.columns[c].size()}, TimeSeries::unit(c));
  g.write(kPending, std::span<const double>(s.pending), {s.pending.size()}, "");
  g.set_attr(kPendingSteps.name, static_cast<std::uint64_t>(s.pending_steps));
  set_units(g, {kPendingSteps});
}

TimeSeries read_series(const io::h5::Group& g) {
  TimeSeries s;
  for (int c = 0; c < TimeSeries::kColumns; ++c) s.columns[c] = g.read<double>(TimeSeries::name(c));
  const std::vector<double> pending = g.read<double>(kPending);
  if (pending.size() != s.pending.size()) throw std::runtime_error(g.path() + "/pending has the wrong length");
  std::copy(pending.begin(), pending.end(), s.pending.begin());
  s.pending_steps = g.attr_u64(kPendingSteps.name);
  return s;
}

void write_frames(const io::h5::Group& g, const std::vector<Frame>& frames) {
  g.set_attr(kFrameCount.name, static_cast<std::uint64_t>(frames.size()));
  set_units(g, {kFrameCount});
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Frame& f = frames[k];
    const io::h5::Group fg = g.group(std::to_string(k));
    fg.set_attr(kFrameTime.name, f.time);
    fg.set_attr(kFrameStep.name, f.step);
    fg.set_attr(kIntruderX.name, f.intruder_x);
    fg.set_attr(kIntruderY.name, f.intruder_y);
    set_units(fg, {kFrameTime, kFrameStep, kIntruderX, kIntruderY});
    for (const auto& [field, v] : kFrameArrays) write_field(fg, field, f.*v, {f.x.size()});
  }
}

// At most `planned` frames (the config's snapshot times): a count beyond them is damage, not an allocation.
std::vector<Frame> read_frames(const io::h5::Group& g, std::size_t planned, const std::filesystem::path& path) {
  const std::uint64_t count = g.attr_u64(kFrameCount.name);
  if (count > planned)
    damaged(path, "frames/count = " + std::to_string(count) + " is more than the config's snapshots");
  std::vector<Frame> frames(count);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const io::h5::Group fg = g.open_group(std::to_string(k));
    Frame& f = frames[k];
    f.time = fg.attr_f64(kFrameTime.name);
    f.step = fg.attr_i64(kFrameStep.name);
    // A frame without them was written before frames held the grains' spin and the intruder: resuming it would
    // give a result missing them.
    static_assert(kFrameArrays.back().field.name == "omega");
    if (!fg.exists(kFrameArrays.back().field.name) || !fg.has_attr(kIntruderX.name) || !fg.has_attr(kIntruderY.name))
      throw std::runtime_error(fg.path() + " has no omega or intruder position (a checkpoint of an older graindrag): "
                               "remove the checkpoint to run the replica afresh");
    f.intruder_x = fg.attr_f64(kIntruderX.name);
    f.intruder_y = fg.attr_f64(kIntruderY.name);
    for (const auto& [field, v] : kFrameArrays) f.*v = fg.read<double>(field.name);
  }
  return frames;
}

// What the run adds to the grains (contents_check.cpp checks those): a finite clock that its steps make, and
// measurements of the config's shape with finite sums, so that a damaged checkpoint is refused instead of
// resuming into a crash or a result with other numbers in it.
void check_measurements(const std::filesystem::path& path, const ReplicaState& st, const ReplicaSpec& run) {
  const auto bad = [&](const std::string& what) { damaged(path, what); };
  const auto finite = [](const auto& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
  };
  if (!(std::isfinite(st.time) && st.time >= 0 && std::isfinite(st.wall_seconds) && st.wall_seconds >= 0))
    bad("the phase's time or wall time is not finite and non-negative");
  // The clock is its steps: the time summed step by step, to well within a step.
  const double dt = st.phase == Phase::Drag ? run.drag_dt() : run.system.dt;
  if (std::fabs(st.time - static_cast<double>(st.steps) * dt) > 0.5 * dt)
    bad("steps = " + std::to_string(st.steps) + " is not the phase's time = " + std::to_string(st.time) + " s in steps");
  for (int c = 0; c < TimeSeries::kColumns; ++c)
    if (st.series.columns[c].size() != st.series.rows() || !finite(st.series.columns[c]))
      bad("the time series' column " + std::string(TimeSeries::name(c)) + " is not finite with one value per row");
  if (!finite(st.series.pending)) bad("the time series' open row is not finite");
  if (st.phase == Phase::Settle) return;  // the drag's measurements start with the drag
  // A row per drag.sample_interval's steps of the drag so far (replica.cpp closes them so).
  if (st.series.rows() != st.steps / run.drag_steps_per(run.drag.sample_interval))
    bad("the time series has " + std::to_string(st.series.rows()) + " rows, not one per drag.sample_interval of its " +
        std::to_string(st.steps) + " steps");
  const std::size_t bins = static_cast<std::size_t>(run.measure.phi_bins);
  if (st.profiles.bins != run.measure.phi_bins) bad("the profiles do not have profiles.bins bins");
  for (const auto& [field, v] : kProfileSums)
    if ((st.profiles.*v).size() != bins || !finite(st.profiles.*v))
      bad("profiles/" + std::string(field.name) + " is not finite with one value per bin");
  const std::size_t cells = static_cast<std::size_t>(run.measure.field_cells);
  if (st.fields.cells != run.measure.field_cells || st.fields.window != run.measure.field_window)
    bad("the fields' grid is not fields.cells by fields.cells over fields.window");
  for (const auto& [field, v] : kFieldSums)
    if ((st.fields.*v).size() != cells * cells || !finite(st.fields.*v))
      bad("fields/" + std::string(field.name) + " is not finite with one value per cell");
  for (std::size_t k = 0; k < st.frames.size(); ++k)
    for (const auto& [field, v] : kFrameArrays)
      if ((st.frames[k].*v).size() != st.grains.size() || !finite(st.frames[k].*v))
        bad("frames/" + std::to_string(k) + "/" + std::string(field.name) + " is not finite with one value per grain");
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const ReplicaState& st, const cfg::Config& config) {
  io::write_atomically(path, [&](const std::filesystem::path& tmp) {
    io::h5::File f = io::h5::File::create(tmp.string());
    const io::h5::Group root = f.root();
    io::write_provenance(root, io::current_provenance(), config.to_toml(), spec_of(config).seed);
    const io::h5::Group c = root.group("checkpoint");
    c.set_attr(kPhase.name, static_cast<std::int64_t>(st.phase));
    c.set_attr(kTime.name, st.time);
    c.set_attr(kSteps.name, static_cast<std::uint64_t>(st.steps));
    c.set_attr(kWallSeconds.name, st.wall_seconds);
    set_units(c, {kPhase, kTime, kSteps, kWallSeconds});
    write_particles(c.group("grains"), st.grains);
    if (st.intruder) write_intruder(c.group("intruder"), *st.intruder);
    write_settle(c.group("settle"), st.settle);
    write_series(c.group("series"), st.series);
    const io::h5::Group pr = c.group("profiles");
    pr.set_attr(kBins.name, static_cast<std::int64_t>(st.profiles.bins));
    pr.set_attr(kProfileSteps.name, static_cast<std::uint64_t>(st.profiles.steps));
    set_units(pr, {kBins, kProfileSteps});
    for (const auto& [field, v] : kProfileSums) write_field(pr, field, st.profiles.*v, {(st.profiles.*v).size()});
    const io::h5::Group fi = c.group("fields");
    fi.set_attr(kCells.name, static_cast<std::int64_t>(st.fields.cells));
    fi.set_attr(kWindow.name, st.fields.window);
    fi.set_attr(kFrames.name, static_cast<std::uint64_t>(st.fields.frames));
    set_units(fi, {kCells, kWindow, kFrames});
    for (const auto& [field, v] : kFieldSums) write_field(fi, field, st.fields.*v, {(st.fields.*v).size()});
    write_frames(c.group("frames"), st.frames);
    if (st.sleep.size()) {
      const io::h5::Group s = c.group("sleep");
      const io::h5::Dims d{st.sleep.size()};
      for (const auto& [field, v] : kSleepArrays) write_field(s, field, st.sleep.*v, d);
      s.write(kAnchorStep.name, std::span<const std::uint64_t>(st.sleep.anchor_step), d, kAnchorStep.unit);
    }
    f.close();
  });
}

ReplicaState read_checkpoint(const std::filesystem::path& path, const cfg::Config& config) {
  return read_input(path, "a checkpoint written by graindrag", [&] {
    const io::h5::File f = io::h5::File::open(path.string());
    const io::h5::Group root = f.root();
    if (!root.exists("checkpoint") || !root.exists("config"))
      throw Mismatch(path.string() + " is not a checkpoint written by graindrag");
    // Compared as configs, not as text: a checkpoint written before a later key existed was made at its old value.
    const cfg::Config made = cfg::parse_stored(replica_schema(), root.read_string("config"), path.string() + ":/config");
    if (const std::string key = cfg::first_difference(made, config); !key.empty())
      throw Mismatch(path.string() + " is the checkpoint of a run with " + key + " = " + cfg::to_toml(made.value(key)) +
                     ", but this run has " + key + " = " + cfg::to_toml(config.value(key)) +
                     ": remove it to start over");
    const io::h5::Group c = root.open_group("checkpoint");
    const ReplicaSpec run = spec_of(config);
    ReplicaState st;
    // Checked before the cast: Phase is a byte, and 256 would read as settling.
    const std::int64_t phase = c.attr_i64(kPhase.name);
    if (phase != static_cast<std::int64_t>(Phase::Settle) && phase != static_cast<std::int64_t>(Phase::Drag))
      damaged(path, "phase " + std::to_string(phase) + " is unknown");
    st.phase = static_cast<Phase>(phase);
    st.time = c.attr_f64(kTime.name);
    st.steps = c.attr_u64(kSteps.name);
    st.wall_seconds = c.attr_f64(kWallSeconds.name);
    st.grains = read_particles(c.open_group("grains"));
    if (c.exists("intruder")) st.intruder = read_intruder(c.open_group("intruder"));
    st.settle = read_settle(c.open_group("settle"));
    st.series = read_series(c.open_group("series"));
    const io::h5::Group pr = c.open_group("profiles");
    st.profiles.bins = static_cast<int>(pr.attr_i64(kBins.name));
    st.profiles.steps = pr.attr_u64(kProfileSteps.name);
    for (const auto& [field, v] : kProfileSums) st.profiles.*v = pr.read<double>(field.name);
    const io::h5::Group fi = c.open_group("fields");
    st.fields.cells = static_cast<int>(fi.attr_i64(kCells.name));
    st.fields.window = fi.attr_f64(kWindow.name);
    st.fields.frames = fi.attr_u64(kFrames.name);
    for (const auto& [field, v] : kFieldSums) st.fields.*v = fi.read<double>(field.name);
    st.frames = read_frames(c.open_group("frames"), run.frame_times().size(), path);
    if (c.exists("sleep")) {
      const io::h5::Group s = c.open_group("sleep");
      for (const auto& [field, v] : kSleepArrays) {
        const std::vector<double> data = s.read<double>(field.name);
        (st.sleep.*v).assign(data.begin(), data.end());
      }
      st.sleep.anchor_step = s.read<std::uint64_t>(kAnchorStep.name);
      for (const auto& [field, v] : kSleepArrays)
        if ((st.sleep.*v).size() != st.grains.size() || st.sleep.anchor_step.size() != st.grains.size())
          throw io::h5::Error(s.path() + "/" + std::string(field.name) + " does not hold one value per grain");
    }
    // Only a shared bed settles without its intruder (bed.shared).
    if (!st.intruder && !(run.shared_bed && st.phase == Phase::Settle)) no_intruder(path);
    check_contents(path, st.grains, st.intruder, st.phase == Phase::Settle ? nullptr : &st.settle, run.bed.width,
                   run.system.max_overlap);
    check_measurements(path, st, run);
    return st;
  });
}

Replica::Stop advance_checkpointed(Replica& r, const std::optional<std::filesystem::path>& checkpoint,
                                   const cfg::Config& config, const ProgressFn& progress,
                                   const std::function<void()>& written) {
  for (;;) {
    const Replica::Stop stop = r.advance(progress);
    if (stop != Replica::Stop::Checkpoint) return stop;
    if (!checkpoint) continue;
    write_checkpoint(*checkpoint, r.state(), config);
    if (written) written();
  }
}

}  // namespace gd::store
