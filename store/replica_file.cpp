#include "store/replica_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "io/atomic.hpp"
#include "io/h5.hpp"
#include "io/h5md.hpp"
#include "io/provenance.hpp"
#include "io/snapshots.hpp"
#include "io/xdmf.hpp"
#include "store/field_io.hpp"
#include "store/settle_io.hpp"

namespace gd::store {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace {

namespace rs = result::summary;

void write_summary(const io::h5::Group& g, const Replica& r) {
  std::vector<io::h5::Group::NamedUnit> units;
  for (const SummaryEntry& e : r.summary()) {
    if (e.kind == result::Kind::count)
      g.set_attr(e.name, static_cast<std::uint64_t>(e.value));
    else
      g.set_attr(e.name, e.value);
    units.push_back({e.name, std::string(e.unit)});
  }
  g.set_attr(rs::shape, shape_name(r.spec().shape));
  g.set_attr(rs::seed.name, static_cast<std::uint64_t>(r.spec().seed));
  units.push_back({std::string(rs::seed.name), std::string(rs::seed.unit)});
  g.set_units(units);
}

// The columns, each on the scale of the rows' drag time; and as H5MD observables (/observables/<column>: value
// and time are the same datasets, linked, with the step at each row's end).
void write_timeseries(const io::h5::Group& root, const Replica& r) {
  const TimeSeries& s = r.series();
  const io::h5::Group g = root.group(result::group::timeseries);
  for (int c = 0; c < TimeSeries::kColumns; ++c)
    g.write(TimeSeries::name(c), std::span<const double>(s.columns[c]), {s.columns[c].size()}, TimeSeries::unit(c));
  const std::string time(TimeSeries::name(TimeSeries::Time));
  g.make_scale(time, "drag time at the row's end");
  for (int c = 0; c < TimeSeries::kColumns; ++c)
    if (c != TimeSeries::Time) g.attach_scale(TimeSeries::name(c), time, 0);

  const std::vector<std::int64_t> steps = r.series_steps();
  const io::h5::Group observables = root.group(result::group::observables);
  std::string first_step;
  for (int c = 0; c < TimeSeries::kColumns; ++c) {
    if (c == TimeSeries::Time) continue;
    const std::string name(TimeSeries::name(c));
    const io::h5::Group o = observables.group(name);
    const std::string series = fmt::format("/{}/", result::group::timeseries);
    o.link(series + name, "value");
    o.link(series + time, "time");
    if (first_step.empty()) {
      o.write("step", std::span<const std::int64_t>(steps), {steps.size()}, "");
      first_step = o.path() + "/step";
    } else {
      o.link(first_step, "step");
    }
  }
}

namespace rp = result::profiles;
namespace rf = result::fields;

// Means per step of the window: the force on the part of the outline in each bin, and its contact number.
void write_profiles(const io::h5::Group& g, const Profiles& p) {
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
  write_field(g, rp::phi, centre, {n});
  write_field(g, rp::phi_edges, edges, {n + 1});
  write_field(g, rp::lift, lift, {n});
  write_field(g, rp::drag, drag, {n});
  write_field(g, rp::contacts, contacts, {n});
  attach_profile_scale(g);
  g.set_attr(rp::steps.name, static_cast<std::uint64_t>(p.steps));
  set_units(g, {rp::steps});
}

// Time averages over the field frames. Velocities are means over the grains seen in a cell, 0 in a cell
// no grain ever entered (count tells them apart).
void write_fields(const io::h5::Group& g, const Fields& f) {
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
  const io::h5::Dims grid{c, c};
  write_field(g, rf::x, centres, {c});
  write_field(g, rf::y, centres, {c});
  write_field(g, rf::number_density, density, grid);
  write_field(g, rf::packing_fraction, packing, grid);
  write_field(g, rf::vx, vx, grid);
  write_field(g, rf::vy, vy, grid);
  write_count(g, rf::count, f.count, grid);
  attach_field_scales(g);
  g.set_attr(rf::frames.name, static_cast<std::uint64_t>(f.frames));
  set_units(g, {rf::frames});
}

// By grain id, as the frames list them: bidisperse species by the nearer of the two diameters.
io::Grains grains_of(const Replica& r) {
  const Particles& p = r.system().grains();
  const BedSpec& bed = r.spec().bed;
  io::Grains g;
  g.species_names = {"small", "large"};
  g.id.resize(p.size());
  g.species.resize(p.size());
  g.mass.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::uint32_t i = p.id[k];
    g.id[i] = i;
    const double d = 2 * p.radius[k];
    g.species[i] = std::abs(d - bed.d_large) < std::abs(d - bed.d_small) ? 1 : 0;
    g.mass[i] = p.mass[k];
  }
  return g;
}

std::vector<io::Snapshot> snapshots(const std::vector<Frame>& frames) {
  std::vector<io::Snapshot> out;
  for (const Frame& f : frames)
    out.push_back({f.time, f.step, f.x, f.y, f.vx, f.vy, f.radius, f.omega, f.intruder_x, f.intruder_y});
  return out;
}

double top_of(const std::vector<Frame>& frames) {
  double top = 0.0;
  for (const Frame& f : frames)
    for (std::size_t i = 0; i < f.y.size(); ++i) top = std::max(top, f.y[i] + f.radius[i]);
  return top;
}

}  // namespace

std::filesystem::path xdmf_path(const std::filesystem::path& path) {
  return std::filesystem::path(path).replace_extension(".xdmf");
}
std::filesystem::path intruder_xdmf_path(const std::filesystem::path& path) {
  return std::filesystem::path(path).replace_extension(".intruder.xdmf");
}

void write_replica(const std::filesystem::path& path, const Replica& r, const cfg::Config& config) {
  const std::vector<io::Snapshot> snaps = snapshots(r.frames());
  io::write_atomically(path, [&](const std::filesystem::path& tmp) {
    io::h5::File f = io::h5::File::create(tmp.string());
    const io::h5::Group root = f.root();
    io::write_provenance(root, io::current_provenance(), config.to_toml(), r.spec().seed);
    io::write_h5md_metadata(root);
    write_summary(root.group(result::group::summary), r);
    write_settle(root.group(result::group::settle), r.settle_report());
    write_timeseries(root, r);
    write_profiles(root.group(result::group::profiles), r.profiles());
    write_fields(root.group(result::group::fields), r.fields());
    const io::Grains grains = grains_of(r);
    io::write_h5md_snapshots(root, snaps, grains, r.spec().bed.width, top_of(r.frames()));
    io::write_xdmf_views(root, snaps.size(), grains);
    f.close();
    // The sidecars before the result's rename, so that a result file (what marks a replica done) always has
    // them; sidecars left by a kill in between are rewritten by the replica's next attempt.
    if (!snaps.empty()) {
      // 5 degrees of arc per edge: the polygon strays at most 0.1 % of the radius inside the arc.
      const auto outline = outline_polygon(r.spec().shape, 0.5 * r.spec().intruder_diameter, 72);
      io::write_text_atomically(xdmf_path(path),
                                io::xdmf_for_h5md(path.filename().string(), snaps.front().x.size(), snaps, outline));
      io::write_text_atomically(intruder_xdmf_path(path), io::xdmf_for_intruder(snaps, outline));
    }
  });
}

}  // namespace gd::store
