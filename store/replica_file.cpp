#include "replica_file.hpp"

#include <cmath>
#include <numbers>

#include "atomic.hpp"
#include "h5.hpp"
#include "provenance.hpp"
#include "settle_io.hpp"
#include "snapshots.hpp"

namespace gd::store {

namespace {

void write_summary(const h5::Group& g, const Replica& r) {
  std::vector<std::string> units;
  for (const SummaryEntry& e : r.summary()) {
    g.set_attr(e.name, e.value);
    units.push_back(e.name + ": " + e.units);
  }
  g.set_attr("shape", shape_name(r.spec().shape));
  g.set_attr("seed", static_cast<std::uint64_t>(r.spec().seed));
  g.set_attr("units", std::span<const std::string>(units));
}

void write_timeseries(const h5::Group& g, const TimeSeries& s) {
  for (int c = 0; c < TimeSeries::kColumns; ++c)
    g.write(TimeSeries::name(c), std::span<const double>(s.columns[c]), {s.columns[c].size()}, TimeSeries::units(c));
}

// Means per step of the window: the force on the part of the outline in each bin, and its contact number.
void write_profiles(const h5::Group& g, const Profiles& p) {
  const std::size_t n = static_cast<std::size_t>(p.bins);
  const double inv = p.steps ? 1.0 / static_cast<double>(p.steps) : 0.0;
  std::vector<double> centre(n), edges(n + 1), lift(n), drag(n), contacts(n);
  for (std::size_t b = 0; b <= n; ++b) edges[b] = -std::numbers::pi + 2 * std::numbers::pi * b / n;
  for (std::size_t b = 0; b < n; ++b) {
    centre[b] = 0.5 * (edges[b] + edges[b + 1]);
    lift[b] = p.lift[b] * inv;
    drag[b] = p.drag[b] * inv;
    contacts[b] = p.contacts[b] * inv;
  }
  g.write("phi", std::span<const double>(centre), {n}, "rad");
  g.write("phi_edges", std::span<const double>(edges), {n + 1}, "rad");
  g.write("lift", std::span<const double>(lift), {n}, "N");
  g.write("drag", std::span<const double>(drag), {n}, "N");
  g.write("contacts", std::span<const double>(contacts), {n}, "1");
  g.set_attr("steps", static_cast<std::uint64_t>(p.steps));
}

// Time averages over the field frames. Velocities are means over the grains seen in a cell, 0 in a cell
// no grain ever entered (count tells them apart).
void write_fields(const h5::Group& g, const Fields& f) {
  const std::size_t c = static_cast<std::size_t>(f.cells), n = c * c;
  const double h = f.cell_size();
  const double per_area = f.frames ? 1.0 / (static_cast<double>(f.frames) * h * h) : 0.0;
  std::vector<double> centres(c), density(n), packing(n), vx(n), vy(n);
  for (std::size_t k = 0; k < c; ++k) centres[k] = -0.5 * f.window + (k + 0.5) * h;
  for (std::size_t k = 0; k < n; ++k) {
    density[k] = f.count[k] * per_area;
    packing[k] = f.area[k] * per_area;
    vx[k] = f.count[k] > 0 ? f.vx[k] / f.count[k] : 0.0;
    vy[k] = f.count[k] > 0 ? f.vy[k] / f.count[k] : 0.0;
  }
  const h5::Dims grid{c, c};
  g.write("x", std::span<const double>(centres), {c}, "m");
  g.write("y", std::span<const double>(centres), {c}, "m");
  g.write("number_density", std::span<const double>(density), grid, "1/m^2");
  g.write("packing_fraction", std::span<const double>(packing), grid, "1");
  g.write("vx", std::span<const double>(vx), grid, "m/s");
  g.write("vy", std::span<const double>(vy), grid, "m/s");
  g.write("count", std::span<const double>(f.count), grid, "1");
  g.set_attr("frames", static_cast<std::uint64_t>(f.frames));
}

std::vector<io::Snapshot> snapshots(const std::vector<Frame>& frames) {
  std::vector<io::Snapshot> out;
  for (const Frame& f : frames) out.push_back({f.time, f.step, f.x, f.y, f.vx, f.vy, f.radius});
  return out;
}

double top_of(const std::vector<Frame>& frames) {
  double top = 0.0;
  for (const Frame& f : frames)
    for (std::size_t i = 0; i < f.y.size(); ++i) top = std::max(top, f.y[i] + f.radius[i]);
  return top;
}

}  // namespace

void write_replica(const std::filesystem::path& path, const Replica& r, const cfg::Config& config) {
  const std::vector<io::Snapshot> snaps = snapshots(r.frames());
  io::write_atomically(path, [&](const std::filesystem::path& tmp) {
    h5::File f = h5::File::create(tmp.string());
    const h5::Group root = f.root();
    io::write_provenance(root, io::current_provenance(), config.to_toml(), r.spec().seed);
    write_summary(root.group("summary"), r);
    write_settle(root.group("settle"), r.settle_report());
    write_timeseries(root.group("timeseries"), r.series());
    write_profiles(root.group("profiles"), r.profiles());
    write_fields(root.group("fields"), r.fields());
    io::write_h5md_snapshots(root, snaps, r.spec().bed.width, top_of(r.frames()));
    f.close();
    // The sidecar before the result's rename, so that a result file (what marks a replica done) always has
    // one; a sidecar left by a kill in between is rewritten by the replica's next attempt.
    if (!snaps.empty()) {
      std::filesystem::path xdmf = path;
      xdmf.replace_extension(".xdmf");
      io::write_text_atomically(xdmf, io::xdmf_for_h5md(path.filename().string(), snaps.front().x.size(), snaps));
    }
  });
}

bool is_complete_result(const std::filesystem::path& path) {
  try {
    const h5::File f = h5::File::open(path.string());
    const h5::Group root = f.root();
    return root.exists("config") && root.exists("provenance") && root.exists("summary") &&
           root.open_group("summary").has_attr("drag_mean");
  } catch (const h5::Error&) {
    return false;
  }
}

}  // namespace gd::store
