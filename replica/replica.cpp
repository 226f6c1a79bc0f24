#include "replica/replica.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "replica/surface.hpp"

namespace gd::replica {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

Intruder held_intruder(const ReplicaSpec& spec) {
  Intruder in;
  in.shape = spec.shape;
  in.radius = 0.5 * spec.intruder_diameter;
  in.x = spec.start_x;
  in.y = spec.intruder_height();
  return in;
}

struct SpeedStats {
  double ke_per_grain, median, max;
};
SpeedStats speed_stats(const Particles& p) {
  std::vector<double> v(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) v[i] = std::hypot(p.vx[i], p.vy[i]);
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  const double median = *mid;
  const double max = *std::max_element(v.begin(), v.end());
  return {p.kinetic_energy() / static_cast<double>(p.size()), median, max};
}

bool at_rest(const SpeedStats& v, const SettleSpec& s) {
  return v.ke_per_grain < s.ke_per_grain && v.median < s.median_speed && v.max < s.max_speed;
}

[[noreturn]] void not_at_rest(const SpeedStats& v, const SettleSpec& s, std::string_view what) {
  std::ostringstream m;
  m << what << " did not come to rest within settle.max_time = " << s.max_time << " s: kinetic energy "
    << v.ke_per_grain << " J per grain (limit " << s.ke_per_grain << "), median speed " << v.median
    << " m/s (limit " << s.median_speed << "), max speed " << v.max << " m/s (limit " << s.max_speed
    << "); raise settle.max_time or relax the rest criterion";
  throw SettleTimeout(m.str());
}

// The intruder that settles with the bed; none for a shared bed, which takes its intruder after settling.
std::optional<Intruder> settling_intruder(const ReplicaSpec& spec) {
  if (spec.shared_bed) return std::nullopt;
  return held_intruder(spec);
}

// Grains sleep in the drag by sleep.enabled and in the settling by settle.sleep (a drag starts from its bed with
// every grain awake), and the drag has its own step and may have its own slip cap.
SystemParams params_of(const ReplicaSpec& spec, Phase phase) {
  SystemParams p = spec.system;
  p.sleep.enabled = phase == Phase::Drag ? p.sleep.enabled : spec.settle.sleep;
  if (phase == Phase::Drag) {
    p.dt = spec.drag_dt();
    p.law = spec.drag_law();
  }
  return p;
}

}  // namespace

Bed bed_from_grains(const ReplicaSpec& spec, Particles grains) {
  Bed b;
  const SpeedStats v = speed_stats(grains);
  b.settle.ke_per_grain = v.ke_per_grain;
  b.settle.median_speed = v.median;
  b.settle.max_speed = v.max;
  b.settle.surface_height = free_surface_height(grains, spec.bed.width, spec.bed.d_large);
  b.grains = std::move(grains);
  b.intruder = settling_intruder(spec);
  return b;
}

Replica Replica::fresh(const ReplicaSpec& spec) {
  std::optional<Exclusion> exclusion;
  if (const std::optional<Intruder> in = settling_intruder(spec)) exclusion = Exclusion{in->x, in->y, in->radius};
  return settle_from(spec, generate_bed(spec.bed, spec.seed, exclusion));
}

Replica Replica::settle_from(const ReplicaSpec& spec, Particles grains) {
  Replica r(spec);
  r.sys_.emplace(std::move(grains), settling_intruder(spec), params_of(spec, Phase::Settle));
  r.phase_ = Phase::Settle;
  return r;
}

Replica Replica::from_bed(const ReplicaSpec& spec, Bed bed) {
  Replica r(spec);
  r.start_from(std::move(bed));
  return r;
}

Replica Replica::resume(const ReplicaSpec& spec, ReplicaState st) {
  Replica r(spec);
  r.phase_ = st.phase;
  r.settle_ = st.settle;
  r.series_ = std::move(st.series);
  r.profiles_ = std::move(st.profiles);
  r.fields_ = std::move(st.fields);
  r.frames_ = std::move(st.frames);
  r.wall_seconds_ = st.wall_seconds;
  r.sys_.emplace(std::move(st.grains), st.intruder, params_of(spec, st.phase), Start::Restore);
  r.sys_->set_clock(st.time, st.steps);
  if (r.sys_->params().sleep.enabled) r.sys_->restore_sleep(std::move(st.sleep));
  return r;
}

ReplicaState Replica::state() const {
  ReplicaState st;
  st.phase = phase_;
  st.grains = sys_->grains();
  if (sys_->intruder()) st.intruder = *sys_->intruder();
  st.time = sys_->time();
  st.steps = sys_->steps();
  st.settle = settle_;
  st.series = series_;
  st.profiles = profiles_;
  st.fields = fields_;
  st.frames = frames_;
  if (sys_->params().sleep.enabled) st.sleep = sys_->sleep_state();
  st.wall_seconds = wall_seconds_;
  return st;
}

Bed Replica::bed() const {
  Bed b;
  b.grains = sys_->grains();
  if (sys_->intruder()) b.intruder = *sys_->intruder();
  b.settle = settle_;
  return b;
}

void Replica::set_executor(Executor* exec) {
  exec_ = exec;
  sys_->set_executor(exec);
}

// docs/model.md, "Shared beds": the intruder D below the bed's measured surface, the grains it overlaps removed;
// the bed then settles again around it (relaxing(): the same rest criterion, no minimum time).
void Replica::place_intruder(Bed bed) {
  Intruder in = held_intruder(spec_);
  in.y = bed.settle.surface_height - spec_.depth;
  settle_ = bed.settle;
  settle_.grains_removed = clear_intruder_site(bed.grains, in.shape, in.radius, in.x, in.y);
  sys_.emplace(std::move(bed.grains), in, params_of(spec_, Phase::Settle));
  sys_->set_executor(exec_);
  phase_ = Phase::Settle;
}

void Replica::start_from(Bed bed) {
  if (bed.intruder)
    start_drag(std::move(bed));
  else
    place_intruder(std::move(bed));
}

bool Replica::relaxing() const { return phase_ == Phase::Settle && spec_.shared_bed && sys_->intruder(); }

void Replica::start_drag(Bed bed) {
  settle_ = bed.settle;
  Intruder in = *bed.intruder;
  in.vx = spec_.drag.speed;
  in.vy = 0.0;
  // The drag starts from the settled state with the intruder already moving: forces are evaluated afresh
  // (the bed's were computed with the intruder at rest), at drag time 0.
  sys_.emplace(std::move(bed.grains), in, params_of(spec_, Phase::Drag), Start::Evaluate);
  sys_->set_executor(exec_);
  phase_ = Phase::Drag;
  series_ = TimeSeries{};
  profiles_.reset(spec_.measure.phi_bins);
  fields_.reset(spec_.measure.field_cells, spec_.measure.field_window);
  frames_.clear();
  wall_seconds_ = 0.0;
  if (!frame_times_.empty() && frame_times_.front() <= 0.5 * spec_.drag_dt())
    frames_.push_back(capture(sys_->grains(), *sys_->intruder(), 0.0, 0));
}

Replica::Stop Replica::advance(const ProgressFn& progress) {
  if (settled_pending_) {
    settled_pending_ = false;
    start_from(bed());
  }
  switch (phase_) {
    case Phase::Settle:
      return settle_until_event(progress);
    case Phase::Drag:
      return drag_until_event(progress);
    case Phase::Done:
      return Stop::Done;
  }
  return Stop::Done;
}

void Replica::report(const ProgressFn& progress, Clock::time_point t0, std::uint64_t s0) const {
  if (!progress) return;
  const double wall = seconds_since(t0);
  const std::uint64_t done = sys_->steps() - s0;
  const double rate = wall > 0 ? static_cast<double>(done) / wall : 0.0;
  Progress p;
  p.phase = phase_;
  p.time = sys_->time();
  p.displacement = phase_ == Phase::Drag ? sys_->intruder()->x - spec_.start_x : 0.0;
  p.steps = sys_->steps();
  p.total_steps = phase_ == Phase::Drag ? spec_.drag_steps() : 0;
  p.particle_steps_per_second = rate * static_cast<double>(sys_->size());
  p.eta_seconds = p.total_steps && rate > 0 ? static_cast<double>(p.total_steps - p.steps) / rate : -1.0;
  p.ke_per_grain = last_check_.ke_per_grain;
  p.median_speed = last_check_.median_speed;
  p.max_speed = last_check_.max_speed;
  p.checked = last_check_.steps > 0;
  progress(p);
}

Replica::Stop Replica::settle_until_event(const ProgressFn& progress) {
  const SettleSpec& s = spec_.settle;
  const std::uint64_t check = spec_.settle_steps_per(s.check_interval);
  const std::uint64_t checkpoint = spec_.settle_steps_per(spec_.checkpoint_interval);
  const Clock::time_point t0 = Clock::now();
  const std::uint64_t s0 = sys_->steps();
  System& sys = *sys_;
  // After step k the grains are looked at (or the run stops) at the checks and checkpoints; before the other steps the
  // kernel may begin the next one (System::step(true)).
  const auto looked_at = [&](std::uint64_t k) { return k % check == 0 || k % checkpoint == 0; };
  for (;;) {
    sys.step(!looked_at(sys.steps() + 1));
    const std::uint64_t n = sys.steps();
    if (n % 256 == 0) report(progress, t0, s0);
    if (n % check == 0) {
      const SpeedStats v = speed_stats(sys.grains());
      last_check_.ke_per_grain = v.ke_per_grain;
      last_check_.median_speed = v.median;
      last_check_.max_speed = v.max;
      last_check_.steps = n;
      if (relaxing() && at_rest(v, s)) {
        settle_.relax_time = sys.time();
        settle_.relax_steps = n;
        settle_.surface_height = free_surface_height(sys.grains(), spec_.bed.width, spec_.bed.d_large);
        settle_.relax_wall_seconds += seconds_since(t0);
        settled_pending_ = true;
        return Stop::Settled;
      }
      if (!relaxing() && sys.time() >= s.min_time && at_rest(v, s)) {
        settle_.time = sys.time();
        settle_.ke_per_grain = v.ke_per_grain;
        settle_.median_speed = v.median;
        settle_.max_speed = v.max;
        settle_.steps = n;
        settle_.surface_height = free_surface_height(sys.grains(), spec_.bed.width, spec_.bed.d_large);
        settle_.wall_seconds += seconds_since(t0);
        settled_pending_ = true;
        return Stop::Settled;
      }
      if (sys.time() >= s.max_time) not_at_rest(v, s, relaxing() ? "the bed around the placed intruder" : "the bed");
    }
    if (n % checkpoint == 0) {
      sys.request_rebuild();
      (relaxing() ? settle_.relax_wall_seconds : settle_.wall_seconds) += seconds_since(t0);
      return Stop::Checkpoint;
    }
  }
}

bool Replica::in_window(double displacement) const {
  return displacement >= spec_.drag.skip_start && displacement <= spec_.drag.distance - spec_.drag.skip_end;
}

Replica::Stop Replica::drag_until_event(const ProgressFn& progress) {
  const std::uint64_t total = spec_.drag_steps();
  const std::uint64_t sample = spec_.drag_steps_per(spec_.drag.sample_interval);
  const std::uint64_t field = spec_.drag_steps_per(spec_.measure.field_interval);
  const std::uint64_t checkpoint = spec_.drag_steps_per(spec_.checkpoint_interval);
  const auto& snaps = frame_times_;
  const Clock::time_point t0 = Clock::now();
  const std::uint64_t s0 = sys_->steps();
  System& sys = *sys_;
  // After step k the grains are looked at, or the run stops, at the flow-field samples, the frames, the checkpoints and
  // the end; before the other steps the kernel may begin the next one (System::step(true)). time() after step k is
  // time() + dt, the same sum step() makes.
  const double dt = sys.params().dt;
  const auto frame_due = [&](double t) { return frames_.size() < snaps.size() && t >= snaps[frames_.size()] - 0.5 * dt; };
  const auto looked_at = [&](std::uint64_t k) {
    return k % field == 0 || k % checkpoint == 0 || k >= total || frame_due(sys.time() + dt);
  };
  while (sys.steps() < total) {
    sys.step(!looked_at(sys.steps() + 1));
    const std::uint64_t n = sys.steps();
    const Intruder& in = *sys.intruder();
    const double displacement = in.x - spec_.start_x;
    series_.add_step(sys.forces());
    if (n % sample == 0 || n == total) series_.close_row(sys.time(), in.x);
    if (in_window(displacement)) {
      profiles_.add_step(sys.forces());
      if (n % field == 0) fields_.add_frame(sys.grains(), in);
    }
    if (frame_due(sys.time()))
      frames_.push_back(capture(sys.grains(), in, sys.time(), static_cast<std::int64_t>(n)));
    if (n % 256 == 0) report(progress, t0, s0);
    if (n % checkpoint == 0 && n < total) {
      sys.request_rebuild();
      wall_seconds_ += seconds_since(t0);
      return Stop::Checkpoint;
    }
  }
  wall_seconds_ += seconds_since(t0);
  phase_ = Phase::Done;
  return Stop::Done;
}

std::vector<std::int64_t> Replica::series_steps() const {
  const std::uint64_t sample = spec_.drag_steps_per(spec_.drag.sample_interval), total = spec_.drag_steps();
  std::vector<std::int64_t> steps;
  for (std::uint64_t r = 0; r < series_.rows(); ++r)
    steps.push_back(static_cast<std::int64_t>(std::min((r + 1) * sample, total)));
  return steps;
}

double summary_value(const std::vector<SummaryEntry>& summary, std::string_view name) {
  for (const SummaryEntry& e : summary)
    if (e.name == name) return e.value;
  throw std::logic_error("the replica summary has no entry " + std::string(name));
}

std::vector<SummaryEntry> Replica::summary() const {
  std::vector<SummaryEntry> out;
  // Rows whose interval lies in the window (by the intruder's displacement at the row's end).
  std::vector<std::size_t> rows;
  const auto& x = series_.columns[TimeSeries::X];
  for (std::size_t r = 0; r < series_.rows(); ++r)
    if (in_window(x[r] - spec_.start_x)) rows.push_back(r);
  auto stat = [&](int column) {
    std::vector<double> v;
    v.reserve(rows.size());
    for (std::size_t r : rows) v.push_back(series_.columns[column][r]);
    return block_average(v);
  };
  for (int c = TimeSeries::Drag; c < TimeSeries::kColumns; ++c) {
    const MeanSem m = stat(c);
    const std::string name(TimeSeries::name(c));
    out.push_back({name + "_mean", m.mean, TimeSeries::unit(c)});
    out.push_back({name + "_sem", m.sem, TimeSeries::unit(c)});
  }
  const auto add = [&](const result::Field& f, double value) {
    out.push_back({std::string(f.name), value, f.unit, f.kind});
  };
  const double V = spec_.drag.speed;
  const double H = sys_->intruder()->y;  // spec_.intruder_height(), or a shared bed's surface - D
  const double steps = static_cast<double>(sys_->steps());
  namespace s = result::summary;
  add(s::speed, V);
  add(s::froude, spec_.froude());
  add(s::surface_height, settle_.surface_height);
  add(s::intruder_height, H);
  add(s::depth, settle_.surface_height - H);
  add(s::depth_nominal, spec_.depth);
  add(s::window_start, spec_.drag.skip_start);
  add(s::window_end, spec_.drag.distance - spec_.drag.skip_end);
  add(s::window_samples, static_cast<double>(rows.size()));
  add(s::grains, static_cast<double>(sys_->grains().size()));
  add(s::steps, steps);
  add(s::particle_steps, steps * static_cast<double>(sys_->grains().size()));
  add(s::wall_seconds, wall_seconds_);
  add(s::settle_time, settle_.time);
  return out;
}

}  // namespace gd::replica
