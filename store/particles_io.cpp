#include "particles_io.hpp"

#include <array>
#include <string>
#include <utility>

#include "shape.hpp"

namespace gd::store {

namespace {

// The stored arrays; the inverses are recomputed on reading exactly as Particles::add computes them.
template <class P>
auto arrays(P& p) {
  using V = decltype(&p.x);
  return std::array<std::pair<const char*, V>, 11>{{{"x", &p.x},
                                                    {"y", &p.y},
                                                    {"vx", &p.vx},
                                                    {"vy", &p.vy},
                                                    {"omega", &p.omega},
                                                    {"fx", &p.fx},
                                                    {"fy", &p.fy},
                                                    {"torque", &p.torque},
                                                    {"radius", &p.radius},
                                                    {"mass", &p.mass},
                                                    {"inertia", &p.inertia}}};
}

const char* unit(std::string_view name) {
  if (name == "x" || name == "y" || name == "radius") return "m";
  if (name == "vx" || name == "vy") return "m s-1";
  if (name == "omega") return "rad s-1";
  if (name == "fx" || name == "fy") return "N";
  if (name == "torque") return "N m";
  if (name == "mass") return "kg";
  return "kg m+2";
}

Shape shape_from(std::string_view name) {
  if (const std::optional<Shape> shape = shape_named(name)) return *shape;
  throw h5::Error("unknown intruder shape '" + std::string(name) + "'");
}

}  // namespace

void write_particles(const h5::Group& g, const Particles& p) {
  const h5::Dims dims{p.size()};
  for (const auto& [name, v] : arrays(p)) g.write(name, std::span<const double>(v->data(), v->size()), dims, unit(name));
  g.write("id", std::span<const std::uint32_t>(p.id), dims, "");
}

Particles read_particles(const h5::Group& g) {
  Particles p;
  for (const auto& [name, v] : arrays(p)) {
    const std::vector<double> data = g.read<double>(name);
    v->assign(data.begin(), data.end());
  }
  p.id = g.read<std::uint32_t>("id");
  const std::size_t n = p.x.size();
  for (const auto& [name, v] : arrays(p))
    if (v->size() != n) throw h5::Error(g.path() + "/" + name + " has " + std::to_string(v->size()) + " values, x has " + std::to_string(n));
  p.inv_mass.resize(n);
  p.inv_inertia.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.inv_mass[i] = 1.0 / p.mass[i];
    p.inv_inertia[i] = 1.0 / p.inertia[i];
  }
  return p;
}

void write_intruder(const h5::Group& g, const Intruder& in) {
  g.set_attr("shape", shape_name(in.shape));
  g.set_attr("radius", in.radius);
  g.set_attr("x", in.x);
  g.set_attr("y", in.y);
  g.set_attr("vx", in.vx);
  g.set_attr("vy", in.vy);
  g.set_units(std::vector<h5::Group::NamedUnit>{
      {"radius", "m"}, {"x", "m"}, {"y", "m"}, {"vx", "m s-1"}, {"vy", "m s-1"}});
}

Intruder read_intruder(const h5::Group& g) {
  Intruder in;
  in.shape = shape_from(g.attr_str("shape"));
  in.radius = g.attr_f64("radius");
  in.x = g.attr_f64("x");
  in.y = g.attr_f64("y");
  in.vx = g.attr_f64("vx");
  in.vy = g.attr_f64("vy");
  return in;
}

}  // namespace gd::store
