#include "snapshots.hpp"

#include <fmt/format.h>

#include <stdexcept>


namespace gd::io {

namespace {

void check_frames(const std::vector<Snapshot>& frames, std::size_t grains, std::string_view who) {
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const Snapshot& s = frames[f];
    for (const std::vector<double>* v : {&s.x, &s.y, &s.vx, &s.vy, &s.radius, &s.omega})
      if (v->size() != grains)
        throw std::invalid_argument(
            fmt::format("{}: frame {} has an array of {} values for {} grains", who, f, v->size(), grains));
  }
}

// An H5MD time-dependent element: the samples, and the step and time at which each was taken.
void write_element(const h5::Group& particles, std::string_view name, const std::vector<double>& value,
                   const h5::Dims& dims, std::string_view unit, const std::vector<std::int64_t>& steps,
                   const std::vector<double>& times) {
  const h5::Group g = particles.group(name);
  g.write("value", value, dims, unit);
  g.write("step", steps, {steps.size()}, "");
  g.write("time", times, {times.size()}, "s");
}

}  // namespace

void write_h5md_snapshots(h5::Group root, const std::vector<Snapshot>& frames, const Grains& grains, double box_width,
                          double box_height) {
  if (frames.empty()) return;
  const std::size_t n = frames.front().x.size(), nf = frames.size();
  check_frames(frames, n, "write_h5md_snapshots");
  if (grains.id.size() != n || grains.species.size() != n || grains.mass.size() != n)
    throw std::invalid_argument(fmt::format("write_h5md_snapshots: the grains' id, species and mass do not hold {} "
                                            "values each", n));

  const h5::Group all = root.group("particles/all");
  // H5MD: every particles group holds the box.
  const h5::Group intruder = root.group("particles/intruder");
  for (const h5::Group& g : {all, intruder}) {
    const h5::Group box = g.group("box");
    box.set_attr("dimension", std::int64_t{2});
    const std::vector<std::string> walls{"none", "none"};  // not periodic
    box.set_attr("boundary", walls);
    const std::vector<double> edges{box_width, box_height};
    box.write("edges", edges, {2}, "m");
  }

  std::vector<std::int64_t> steps;
  std::vector<double> times, position, velocity, radius, omega, intruder_position;
  for (const Snapshot& s : frames) {
    steps.push_back(s.step);
    times.push_back(s.time);
    for (std::size_t i = 0; i < n; ++i) {
      position.insert(position.end(), {s.x[i], s.y[i]});
      velocity.insert(velocity.end(), {s.vx[i], s.vy[i]});
    }
    radius.insert(radius.end(), s.radius.begin(), s.radius.end());
    omega.insert(omega.end(), s.omega.begin(), s.omega.end());
    intruder_position.insert(intruder_position.end(), {s.intruder_x, s.intruder_y});
  }
  write_element(all, "position", position, {nf, n, 2}, "m", steps, times);
  write_element(all, "velocity", velocity, {nf, n, 2}, "m s-1", steps, times);
  write_element(all, "radius", radius, {nf, n}, "m", steps, times);
  write_element(all, "omega", omega, {nf, n}, "s-1", steps, times);
  write_element(intruder, "position", intruder_position, {nf, 1, 2}, "m", steps, times);
  all.write("id", grains.id, {n}, "");
  all.write_enum("species", grains.species, {n}, grains.species_names);
  all.write("mass", grains.mass, {n}, "kg");
}

namespace {

std::string xml_escaped(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// A block of a float64 dataset: `count` values from `start`, with unit stride.
std::string hyperslab(std::string_view file, std::string_view dataset, const h5::Dims& dims, const h5::Dims& start,
                      const h5::Dims& count) {
  const h5::Dims stride(dims.size(), 1);
  return fmt::format(
      "          <DataItem ItemType=\"HyperSlab\" Type=\"HyperSlab\" Dimensions=\"{3}\">\n"
      "            <DataItem Dimensions=\"3 {0}\" Format=\"XML\">{1} {2} {3}</DataItem>\n"
      "            <DataItem Dimensions=\"{4}\" NumberType=\"Float\" Precision=\"8\" "
      "Format=\"HDF\">{5}:{6}</DataItem>\n"
      "          </DataItem>\n",
      dims.size(), fmt::join(start, " "), fmt::join(stride, " "), fmt::join(count, " "), fmt::join(dims, " "), file,
      dataset);
}

// The intruder's outline at each frame, as one polygon given inline (a few dozen points: no heavy data).
std::string intruder_collection(const std::vector<Snapshot>& frames, const std::vector<std::array<double, 2>>& outline) {
  const std::size_t n = outline.size();
  std::vector<std::size_t> connectivity(n);
  for (std::size_t k = 0; k < n; ++k) connectivity[k] = k;
  std::string out = "    <Grid Name=\"intruder\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Snapshot& f : frames) {
    std::vector<std::string> xy;
    for (const auto& [x, y] : outline) xy.push_back(fmt::format("{} {}", f.intruder_x + x, f.intruder_y + y));
    out += fmt::format(
        "      <Grid Name=\"intruder step {0}\" GridType=\"Uniform\">\n"
        "        <Time Value=\"{1}\"/>\n"
        "        <Topology TopologyType=\"Polygon\" NumberOfElements=\"1\" NodesPerElement=\"{2}\">\n"
        "          <DataItem Dimensions=\"1 {2}\" NumberType=\"Int\" Format=\"XML\">{3}</DataItem>\n"
        "        </Topology>\n"
        "        <Geometry GeometryType=\"XY\">\n"
        "          <DataItem Dimensions=\"{2} 2\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">{4}</DataItem>\n"
        "        </Geometry>\n"
        "      </Grid>\n",
        f.step, f.time, n, fmt::join(connectivity, " "), fmt::join(xy, " "));
  }
  return out + "    </Grid>\n";
}

}  // namespace

std::string xdmf_for_h5md(std::string_view h5_file_name, std::size_t grains, const std::vector<Snapshot>& frames,
                          const std::vector<std::array<double, 2>>& outline) {
  if (frames.empty()) return "";
  check_frames(frames, grains, "xdmf_for_h5md");
  const std::string file = xml_escaped(h5_file_name);
  const std::size_t nf = frames.size();
  const h5::Dims vectors{nf, grains, 2}, scalars{nf, grains};
  const auto attribute = [&](std::string_view name, std::string_view dataset, const h5::Dims& dims,
                             const h5::Dims& start, const h5::Dims& count) {
    return fmt::format(
        "        <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Node\">\n{}"
        "        </Attribute>\n",
        name, hyperslab(file, dataset, dims, start, count));
  };
  std::string out =
      "<?xml version=\"1.0\" ?>\n"
      "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      "<Xdmf Version=\"2.0\">\n"
      "  <Domain>\n"
      "    <Grid Name=\"grains\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t f = 0; f < nf; ++f) {
    out += fmt::format(
        "      <Grid Name=\"step {}\" GridType=\"Uniform\">\n"
        "        <Time Value=\"{}\"/>\n"
        "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n"
        "        <Geometry GeometryType=\"XY\">\n{}"
        "        </Geometry>\n",
        frames[f].step, frames[f].time, grains,
        hyperslab(file, "/particles/all/position/value", vectors, {f, 0, 0}, {1, grains, 2}));
    out += attribute("radius", "/particles/all/radius/value", scalars, {f, 0}, {1, grains});
    out += attribute("vx", "/particles/all/velocity/value", vectors, {f, 0, 0}, {1, grains, 1});
    out += attribute("vy", "/particles/all/velocity/value", vectors, {f, 0, 1}, {1, grains, 1});
    out += attribute("omega", "/particles/all/omega/value", scalars, {f, 0}, {1, grains});
    out += "      </Grid>\n";
  }
  out += "    </Grid>\n";
  if (!outline.empty()) out += intruder_collection(frames, outline);
  out += "  </Domain>\n</Xdmf>\n";
  return out;
}

}  // namespace gd::io
