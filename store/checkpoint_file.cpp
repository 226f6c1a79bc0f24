#include "checkpoint_file.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <tuple>

#include "atomic.hpp"
#include "contents_check.hpp"
#include "h5.hpp"
#include "keys.hpp"
#include "particles_io.hpp"
#include "provenance.hpp"
#include "settle_io.hpp"

namespace gd::store {

namespace {

void write_series(const h5::Group& g, const TimeSeries& s) {
  for (int c = 0; c < TimeSeries::kColumns; ++c)
    g.write(TimeSeries::name(c), std::span<const double>(s.columns[c]), {s.columns[c].size()}, TimeSeries::unit(c));
  // Sums of every column over the open row: no one unit.
  g.write("pending", std::span<const double>(s.pending), {s.pending.size()}, "");
  g.set_attr("pending_steps", static_cast<std::uint64_t>(s.pending_steps));
}

TimeSeries read_series(const h5::Group& g) {
  TimeSeries s;
  for (int c = 0; c < TimeSeries::kColumns; ++c) s.columns[c] = g.read<double>(TimeSeries::name(c));
  const std::vector<double> pending = g.read<double>("pending");
  if (pending.size() != s.pending.size()) throw std::runtime_error(g.path() + "/pending has the wrong length");
  std::copy(pending.begin(), pending.end(), s.pending.begin());
  s.pending_steps = g.attr_u64("pending_steps");
  return s;
}

void write_frames(const h5::Group& g, const std::vector<Frame>& frames) {
  g.set_attr("count", static_cast<std::uint64_t>(frames.size()));
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Frame& f = frames[k];
    const h5::Group fg = g.group(std::to_string(k));
    fg.set_attr("time", f.time);
    fg.set_attr("step", f.step);
    fg.set_attr("intruder_x", f.intruder_x);
    fg.set_attr("intruder_y", f.intruder_y);
    fg.set_units(
        std::vector<h5::Group::NamedUnit>{{"time", "s"}, {"step", "1"}, {"intruder_x", "m"}, {"intruder_y", "m"}});
    const h5::Dims d{f.x.size()};
    fg.write("x", std::span<const double>(f.x), d, "m");
    fg.write("y", std::span<const double>(f.y), d, "m");
    fg.write("vx", std::span<const double>(f.vx), d, "m s-1");
    fg.write("vy", std::span<const double>(f.vy), d, "m s-1");
    fg.write("radius", std::span<const double>(f.radius), d, "m");
    fg.write("omega", std::span<const double>(f.omega), d, "s-1");
  }
}

std::vector<Frame> read_frames(const h5::Group& g) {
  std::vector<Frame> frames(g.attr_u64("count"));
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const h5::Group fg = g.open_group(std::to_string(k));
    Frame& f = frames[k];
    f.time = fg.attr_f64("time");
    f.step = fg.attr_i64("step");
    // A frame without them was written before frames held the grains' spin and the intruder: resuming it would
    // give a result missing them.
    if (!fg.exists("omega") || !fg.has_attr("intruder_x") || !fg.has_attr("intruder_y"))
      throw std::runtime_error(fg.path() + " has no omega or intruder position (a checkpoint of an older graindrag): "
                               "remove the checkpoint to run the replica afresh");
    f.intruder_x = fg.attr_f64("intruder_x");
    f.intruder_y = fg.attr_f64("intruder_y");
    f.x = fg.read<double>("x");
    f.y = fg.read<double>("y");
    f.vx = fg.read<double>("vx");
    f.vy = fg.read<double>("vy");
    f.radius = fg.read<double>("radius");
    f.omega = fg.read<double>("omega");
  }
  return frames;
}

// The sleep state's arrays of doubles, by name, with units.
template <class State>
auto sleep_arrays(State& s) {
  using Entry = std::tuple<const char*, decltype(&s.mobile), const char*>;
  return std::array<Entry, 7>{Entry{"mobile", &s.mobile, "1"},     Entry{"anchor_x", &s.anchor_x, "m"},
                              Entry{"anchor_y", &s.anchor_y, "m"}, Entry{"mean_fx", &s.mean_fx, "N"},
                              Entry{"mean_fy", &s.mean_fy, "N"},   Entry{"rest_fx", &s.rest_fx, "N"},
                              Entry{"rest_fy", &s.rest_fy, "N"}};
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const ReplicaState& st, const cfg::Config& config) {
  io::write_atomically(path, [&](const std::filesystem::path& tmp) {
    h5::File f = h5::File::create(tmp.string());
    const h5::Group root = f.root();
    io::write_provenance(root, io::current_provenance(), config.to_toml(), spec_of(config).seed);
    const h5::Group c = root.group("checkpoint");
    c.set_attr("phase", static_cast<std::int64_t>(st.phase));
    c.set_attr("time", st.time);
    c.set_attr("steps", static_cast<std::uint64_t>(st.steps));
    c.set_attr("wall_seconds", st.wall_seconds);
    c.set_units(std::vector<h5::Group::NamedUnit>{{"time", "s"}, {"steps", "1"}, {"wall_seconds", "s"}});
    write_particles(c.group("grains"), st.grains);
    write_intruder(c.group("intruder"), st.intruder);
    write_settle(c.group("settle"), st.settle);
    write_series(c.group("series"), st.series);
    const h5::Group pr = c.group("profiles");
    pr.set_attr("bins", static_cast<std::int64_t>(st.profiles.bins));
    pr.set_attr("steps", static_cast<std::uint64_t>(st.profiles.steps));
    for (const auto& [name, v] : {std::pair{"lift", &st.profiles.lift}, {"drag", &st.profiles.drag},
                                  {"contacts", &st.profiles.contacts}})
      pr.write(name, std::span<const double>(*v), {v->size()}, name == std::string("contacts") ? "1" : "N");
    const h5::Group fi = c.group("fields");
    fi.set_attr("cells", static_cast<std::int64_t>(st.fields.cells));
    fi.set_attr("window", st.fields.window);
    fi.set_attr("frames", static_cast<std::uint64_t>(st.fields.frames));
    fi.set_units(std::vector<h5::Group::NamedUnit>{{"cells", "1"}, {"window", "m"}, {"frames", "1"}});
    for (const auto& [name, v, u] : {std::tuple{"count", &st.fields.count, "1"}, {"vx", &st.fields.vx, "m s-1"},
                                     {"vy", &st.fields.vy, "m s-1"}, {"area", &st.fields.area, "m+2"}})
      fi.write(name, std::span<const double>(*v), {v->size()}, u);
    write_frames(c.group("frames"), st.frames);
    if (st.sleep.size()) {
      const h5::Group s = c.group("sleep");
      const h5::Dims d{st.sleep.size()};
      for (const auto& [name, v, u] : sleep_arrays(st.sleep)) s.write(name, std::span<const double>(*v), d, u);
      s.write("anchor_step", std::span<const std::uint64_t>(st.sleep.anchor_step), d, "1");
    }
    f.close();
  });
}

ReplicaState read_checkpoint(const std::filesystem::path& path, const cfg::Config& config) {
  return read_input(path, "a checkpoint written by graindrag", [&] {
    const h5::File f = h5::File::open(path.string());
    const h5::Group root = f.root();
    if (!root.exists("checkpoint") || !root.exists("config"))
      throw Mismatch(path.string() + " is not a checkpoint written by graindrag");
    if (root.read_string("config") != config.to_toml())
      throw Mismatch(path.string() + " is the checkpoint of a run with another configuration: remove it to start over");
    const h5::Group c = root.open_group("checkpoint");
    ReplicaState st;
    st.phase = static_cast<Phase>(c.attr_i64("phase"));
    st.time = c.attr_f64("time");
    st.steps = c.attr_u64("steps");
    st.wall_seconds = c.attr_f64("wall_seconds");
    st.grains = read_particles(c.open_group("grains"));
    st.intruder = read_intruder(c.open_group("intruder"));
    st.settle = read_settle(c.open_group("settle"));
    st.series = read_series(c.open_group("series"));
    const h5::Group pr = c.open_group("profiles");
    st.profiles.bins = static_cast<int>(pr.attr_i64("bins"));
    st.profiles.steps = pr.attr_u64("steps");
    st.profiles.lift = pr.read<double>("lift");
    st.profiles.drag = pr.read<double>("drag");
    st.profiles.contacts = pr.read<double>("contacts");
    const h5::Group fi = c.open_group("fields");
    st.fields.cells = static_cast<int>(fi.attr_i64("cells"));
    st.fields.window = fi.attr_f64("window");
    st.fields.frames = fi.attr_u64("frames");
    st.fields.count = fi.read<double>("count");
    st.fields.vx = fi.read<double>("vx");
    st.fields.vy = fi.read<double>("vy");
    st.fields.area = fi.read<double>("area");
    st.frames = read_frames(c.open_group("frames"));
    if (c.exists("sleep")) {
      const h5::Group s = c.open_group("sleep");
      for (const auto& [name, v, u] : sleep_arrays(st.sleep)) {
        const std::vector<double> data = s.read<double>(name);
        v->assign(data.begin(), data.end());
      }
      st.sleep.anchor_step = s.read<std::uint64_t>("anchor_step");
      for (const auto& [name, v, u] : sleep_arrays(st.sleep))
        if (v->size() != st.grains.size() || st.sleep.anchor_step.size() != st.grains.size())
          throw h5::Error(s.path() + "/" + name + " does not hold one value per grain");
    }
    const ReplicaSpec run = spec_of(config);
    check_contents(path, st.grains, st.intruder, st.phase == Phase::Settle ? nullptr : &st.settle, run.bed.width,
                   run.system.max_overlap);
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
