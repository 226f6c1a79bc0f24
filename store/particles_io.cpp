#include "store/particles_io.hpp"

#include <array>
#include <string>
#include <string_view>

#include "engine/shape.hpp"
#include "store/field_io.hpp"

namespace gd::store {

namespace {

// The stored arrays, one value per grain, with their units; the inverses are recomputed on reading exactly as
// Particles::add computes them.
constexpr std::array<Bound<Particles, AlignedVector<double>>, 11> kArrays{{
    {{"x", "m"}, &Particles::x},
    {{"y", "m"}, &Particles::y},
    {{"vx", "m s-1"}, &Particles::vx},
    {{"vy", "m s-1"}, &Particles::vy},
    {{"omega", "rad s-1"}, &Particles::omega},
    {{"fx", "N"}, &Particles::fx},
    {{"fy", "N"}, &Particles::fy},
    {{"torque", "N m"}, &Particles::torque},
    {{"radius", "m"}, &Particles::radius},
    {{"mass", "kg"}, &Particles::mass},
    {{"inertia", "kg m+2"}, &Particles::inertia}}};
constexpr std::string_view kId = "id";  // uint32, no unit

// The intruder's attributes: its shape's name, and these.
constexpr std::string_view kShape = "shape";
constexpr std::array<Bound<Intruder, double>, 5> kIntruder{{{{"radius", "m"}, &Intruder::radius},
                                                            {{"x", "m"}, &Intruder::x},
                                                            {{"y", "m"}, &Intruder::y},
                                                            {{"vx", "m s-1"}, &Intruder::vx},
                                                            {{"vy", "m s-1"}, &Intruder::vy}}};

Shape shape_from(std::string_view name) {
  if (const std::optional<Shape> shape = shape_named(name)) return *shape;
  throw io::h5::Error("unknown intruder shape '" + std::string(name) + "'");
}

}  // namespace

void write_particles(const io::h5::Group& g, const Particles& p) {
  const io::h5::Dims dims{p.size()};
  for (const auto& [f, v] : kArrays) write_field(g, f, p.*v, dims);
  g.write(kId, std::span<const std::uint32_t>(p.id), dims, "");
}

Particles read_particles(const io::h5::Group& g) {
  Particles p;
  for (const auto& [f, v] : kArrays) {
    const std::vector<double> data = g.read<double>(f.name);
    (p.*v).assign(data.begin(), data.end());
  }
  p.id = g.read<std::uint32_t>(kId);
  const std::size_t n = p.x.size();
  for (const auto& [f, v] : kArrays)
    if ((p.*v).size() != n)
      throw io::h5::Error(g.path() + "/" + std::string(f.name) + " has " + std::to_string((p.*v).size()) +
                      " values, x has " + std::to_string(n));
  p.inv_mass.resize(n);
  p.inv_inertia.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.inv_mass[i] = 1.0 / p.mass[i];
    p.inv_inertia[i] = 1.0 / p.inertia[i];
  }
  return p;
}

void write_intruder(const io::h5::Group& g, const Intruder& in) {
  g.set_attr(kShape, shape_name(in.shape));
  for (const auto& [f, v] : kIntruder) g.set_attr(f.name, in.*v);
  set_units(g, kIntruder);
}

Intruder read_intruder(const io::h5::Group& g) {
  Intruder in;
  in.shape = shape_from(g.attr_str(kShape));
  for (const auto& [f, v] : kIntruder) in.*v = g.attr_f64(f.name);
  return in;
}

}  // namespace gd::store
