#pragma once
// Values named by result_schema.hpp, written with their units.
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "io/h5.hpp"
#include "replica/result_schema.hpp"

namespace gd::store {

inline void write_field(const io::h5::Group& g, const replica::result::Field& f, std::span<const double> values,
                        const io::h5::Dims& dims) {
  g.write(f.name, values, dims, f.unit);
}

// A count computed in doubles (sums of ones, products of counts below 2^53), stored as the integer it is.
inline void write_count(const io::h5::Group& g, const replica::result::Field& f, std::span<const double> values,
                        const io::h5::Dims& dims) {
  std::vector<std::uint64_t> n(values.begin(), values.end());
  g.write(f.name, std::span<const std::uint64_t>(n), dims, f.unit);
}

// A stored value and the member of S that holds it: a table of these is what a group's writer and its reader
// share, so that each name and unit is written once.
template <class S, class T>
struct Bound {
  replica::result::Field field;
  T S::*member;
};

inline const replica::result::Field& field_of(const replica::result::Field& f) { return f; }
template <class S, class T>
const replica::result::Field& field_of(const Bound<S, T>& b) {
  return b.field;
}

// The group's `unit` compound for the scalar attributes of these fields (Fields or Bounds).
template <class Fields>
void set_units(const io::h5::Group& g, const Fields& fields) {
  std::vector<io::h5::Group::NamedUnit> units;
  for (const auto& entry : fields) {
    const replica::result::Field& f = field_of(entry);
    units.push_back({std::string(f.name), std::string(f.unit)});
  }
  g.set_units(units);
}
inline void set_units(const io::h5::Group& g, std::initializer_list<replica::result::Field> fields) {
  set_units<std::initializer_list<replica::result::Field>>(g, fields);
}

// /profiles' bins on the scale phi (bin centres); /fields' [y][x] maps on the scales y (dimension 0) and x (1).
inline void attach_profile_scale(const io::h5::Group& g) {
  namespace p = replica::result::profiles;
  g.make_scale(p::phi.name, "phi (bin centres)");
  for (const replica::result::Field& f : {p::lift, p::drag, p::contacts}) g.attach_scale(f.name, p::phi.name, 0);
}
inline void attach_field_scales(const io::h5::Group& g) {
  namespace f = replica::result::fields;
  g.make_scale(f::y.name, "y - y_I (cell centres)");
  g.make_scale(f::x.name, "x - x_I (cell centres)");
  for (const replica::result::Field& map : {f::number_density, f::packing_fraction, f::vx, f::vy, f::count}) {
    g.attach_scale(map.name, f::y.name, 0);
    g.attach_scale(map.name, f::x.name, 1);
  }
}

}  // namespace gd::store
