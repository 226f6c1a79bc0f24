#include "io/xdmf.hpp"

#include <fmt/format.h>

#include <string_view>

namespace gd::io {

namespace {

// The scalars on each grain of a frame: a component of a 2-vector H5MD element, or a scalar element (-1).
struct PointScalar {
  std::string_view name, element, unit;
  int component;
};
constexpr std::array<PointScalar, 6> kScalars{{{"x", "position", "m", 0},
                                               {"y", "position", "m", 1},
                                               {"radius", "radius", "m", -1},
                                               {"vx", "velocity", "m s-1", 0},
                                               {"vy", "velocity", "m s-1", 1},
                                               {"omega", "omega", "rad s-1", -1}}};

std::string frame_group(std::size_t f) { return fmt::format("/xdmf/frame{}", f); }
std::string value_of(std::string_view element) { return fmt::format("/particles/all/{}/value", element); }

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

// `content`: the values (Format XML) or file:/dataset (HDF). Precision 8 for both types: int64 and float64.
std::string data_item(std::string_view dims, std::string_view type, std::string_view format, std::string_view content) {
  return fmt::format("<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"8\" Format=\"{}\">{}</DataItem>", dims,
                     type, format, content);
}

std::string attribute(std::string_view name, const std::string& item) {
  return fmt::format(
      "        <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Node\">\n"
      "          {}\n"
      "        </Attribute>\n",
      name, item);
}

std::string document(const std::string& grids) {
  return "<?xml version=\"1.0\" ?>\n"
         "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
         "<Xdmf Version=\"3.0\">\n"
         "  <Domain>\n" +
         grids + "  </Domain>\n</Xdmf>\n";
}

// The intruder's outline at each frame, as closed line segments given inline (a few dozen points: no heavy data).
// Segments rather than one polygon: meshio knows no polygons.
std::string intruder_collection(const std::vector<Snapshot>& frames,
                                const std::vector<std::array<double, 2>>& outline) {
  const std::size_t n = outline.size();
  std::vector<std::size_t> segments;
  for (std::size_t k = 0; k < n; ++k) segments.insert(segments.end(), {k, (k + 1) % n});
  const std::string nodes = fmt::format("{}", n), pairs = fmt::format("{} 2", n);
  std::string out = "    <Grid Name=\"intruder\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Snapshot& f : frames) {
    std::vector<double> xy, x, y;
    for (const auto& [dx, dy] : outline) {
      x.push_back(f.intruder_x + dx);
      y.push_back(f.intruder_y + dy);
      xy.insert(xy.end(), {x.back(), y.back()});
    }
    out += fmt::format(
        "      <Grid Name=\"intruder step {0}\" GridType=\"Uniform\">\n"
        "        <Time Value=\"{1}\"/>\n"
        "        <Topology TopologyType=\"Polyline\" NumberOfElements=\"{2}\" NodesPerElement=\"2\">\n"
        "          {3}\n"
        "        </Topology>\n"
        "        <Geometry GeometryType=\"XY\">\n"
        "          {4}\n"
        "        </Geometry>\n",
        f.step, f.time, n, data_item(pairs, "Int", "XML", fmt::format("{}", fmt::join(segments, " "))),
        data_item(pairs, "Float", "XML", fmt::format("{}", fmt::join(xy, " "))));
    out += attribute("x", data_item(nodes, "Float", "XML", fmt::format("{}", fmt::join(x, " "))));
    out += attribute("y", data_item(nodes, "Float", "XML", fmt::format("{}", fmt::join(y, " "))));
    out += "      </Grid>\n";
  }
  return out + "    </Grid>\n";
}

}  // namespace

void write_xdmf_views(h5::Group root, std::size_t frames, const Grains& grains_by_id) {
  if (frames == 0) return;
  const std::size_t grains = grains_by_id.id.size();
  const std::vector<std::int64_t> species(grains_by_id.species.begin(), grains_by_id.species.end());
  root.group("xdmf").write("species", std::span<const std::int64_t>(species), {grains}, "");
  for (std::size_t f = 0; f < frames; ++f) {
    const h5::Group g = root.group(frame_group(f));
    g.write_view("position", {grains, 2}, value_of("position"), {f, 0, 0}, {1, grains, 2}, "m");
    for (const PointScalar& s : kScalars) {
      if (s.component < 0)
        g.write_view(s.name, {grains}, value_of(s.element), {f, 0}, {1, grains}, s.unit);
      else
        g.write_view(s.name, {grains}, value_of(s.element), {f, 0, static_cast<std::size_t>(s.component)},
                     {1, grains, 1}, s.unit);
    }
  }
}

std::string xdmf_for_h5md(std::string_view h5_file_name, std::size_t grains, const std::vector<Snapshot>& frames,
                          const std::vector<std::array<double, 2>>& outline) {
  if (frames.empty()) return "";
  check_frames(frames, grains, "xdmf_for_h5md");
  const std::string file = xml_escaped(h5_file_name), points = fmt::format("{}", grains);
  const auto heavy = [&](std::string_view dims, std::string_view type, const std::string& dataset) {
    return data_item(dims, type, "HDF", file + ":" + dataset);
  };
  std::string grids = outline.empty() ? "" : intruder_collection(frames, outline);
  grids += "    <Grid Name=\"grains\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t f = 0; f < frames.size(); ++f) {
    // The points are in id order, so grain id k is point k: /particles/all/id is the connectivity.
    grids += fmt::format(
        "      <Grid Name=\"step {}\" GridType=\"Uniform\">\n"
        "        <Time Value=\"{}\"/>\n"
        "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\">\n"
        "          {}\n"
        "        </Topology>\n"
        "        <Geometry GeometryType=\"XY\">\n"
        "          {}\n"
        "        </Geometry>\n",
        frames[f].step, frames[f].time, grains, heavy(points, "Int", "/particles/all/id"),
        heavy(fmt::format("{} 2", grains), "Float", frame_group(f) + "/position"));
    for (const PointScalar& s : kScalars)
      grids += attribute(s.name, heavy(points, "Float", frame_group(f) + "/" + std::string(s.name)));
    grids += attribute("id", heavy(points, "Int", "/particles/all/id"));
    grids += attribute("species", heavy(points, "Int", "/xdmf/species"));
    grids += "      </Grid>\n";
  }
  grids += "    </Grid>\n";
  return document(grids);
}

std::string xdmf_for_intruder(const std::vector<Snapshot>& frames, const std::vector<std::array<double, 2>>& outline) {
  if (frames.empty() || outline.empty()) return "";
  return document(intruder_collection(frames, outline));
}

}  // namespace gd::io
