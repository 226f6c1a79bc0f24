// Attributes: small named values on groups and datasets.
#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "io/h5_detail.hpp"

namespace gd::io::h5 {

using namespace detail;

namespace {

std::string about(std::string_view attribute, std::string_view what) {
  return fmt::format("attribute '{}': {}", attribute, what);
}

Handle open_attr(Id object, std::string_view name) {
  return own(H5Aopen(object, std::string(name).c_str(), H5P_DEFAULT), object, "", about(name, "cannot open"));
}

template <Element T>
std::vector<T> read_attr(Id object, std::string_view name, bool scalar) {
  Handle a = open_attr(object, name);
  Handle type = own(H5Aget_type(a.get()), object, "", about(name, "cannot get the type"));
  if (H5Tequal(type.get(), file_type<T>()) <= 0)
    fail_at(object, "",
            about(name, fmt::format("holds {}, read as {}", describe_type(type.get()), describe_type(file_type<T>()))));
  Handle space = own(H5Aget_space(a.get()), object, "", about(name, "cannot get the dataspace"));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank != (scalar ? 0 : 1))
    fail_at(object, "", about(name, fmt::format("has rank {}, read as {}", rank, scalar ? "a scalar" : "a vector")));
  std::vector<T> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())));
  if (!out.empty()) check(H5Aread(a.get(), memory_type<T>(), out.data()), object, "", about(name, "cannot read"));
  return out;
}

template <Element T>
void write_attr_numbers(Id object, std::string_view name, std::span<const T> values, bool scalar) {
  write_attr(object, name, file_type<T>(), memory_type<T>(), scalar ? Dims{} : Dims{values.size()}, values.data());
}

}  // namespace

namespace detail {

void write_attr(Id object, std::string_view name, Id type_in_file, Id type_in_memory, const Dims& dims,
                const void* data) {
  const std::string key(name);
  if (check(H5Aexists(object, key.c_str()), object, "", about(name, "cannot look up")) > 0)
    check(H5Adelete(object, key.c_str()), object, "", about(name, "cannot replace"));
  Handle a =
      own(H5Acreate2(object, key.c_str(), type_in_file, dataspace(dims, object, "").get(), H5P_DEFAULT, H5P_DEFAULT),
          object, "", about(name, "cannot create"));
  const bool empty = std::find(dims.begin(), dims.end(), 0) != dims.end();
  if (!empty) check(H5Awrite(a.get(), type_in_memory, data), object, "", about(name, "cannot write"));
}

void write_string_attr(Id object, std::string_view name, std::string_view value, H5T_cset_t cset) {
  Handle type = string_type(value.size() + 1, object, "", cset);
  write_attr(object, name, type.get(), type.get(), {}, std::string(value).c_str());
}

// An array of fixed-length strings: each one padded with NULs to the longest.
void write_string_attr(Id object, std::string_view name, std::span<const std::string> values) {
  std::size_t size = 1;
  for (const std::string& v : values) size = std::max(size, v.size() + 1);
  std::string packed(values.size() * size, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) values[i].copy(packed.data() + i * size, values[i].size());
  Handle type = string_type(size, object, "");
  write_attr(object, name, type.get(), type.get(), {values.size()}, packed.data());
}

std::vector<std::string> read_string_attr(Id object, std::string_view name) {
  Handle a = open_attr(object, name);
  Handle type = own(H5Aget_type(a.get()), object, "", about(name, "cannot get the type"));
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
    fail_at(object, "", about(name, fmt::format("holds {}, read as fixed-length strings", describe_type(type.get()))));
  Handle space = own(H5Aget_space(a.get()), object, "", about(name, "cannot get the dataspace"));
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
  const std::size_t size = H5Tget_size(type.get());
  std::string packed(n * size, '\0');
  if (n > 0) check(H5Aread(a.get(), type.get(), packed.data()), object, "", about(name, "cannot read"));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n; ++i) {
    const char* s = packed.data() + i * size;
    out.emplace_back(s, strnlen(s, size));
  }
  return out;
}

std::vector<std::string> attribute_names(Id object) {
  std::vector<std::string> names;
  const auto collect = [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  check(H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names), object, "",
        "cannot list the attributes");
  return names;
}

}  // namespace detail

void Group::set_attr(std::string_view name, double value) const {
  write_attr_numbers<double>(id(), name, {&value, 1}, true);
}
void Group::set_attr(std::string_view name, std::int64_t value) const {
  write_attr_numbers<std::int64_t>(id(), name, {&value, 1}, true);
}
void Group::set_attr(std::string_view name, std::uint64_t value) const {
  write_attr_numbers<std::uint64_t>(id(), name, {&value, 1}, true);
}
void Group::set_attr(std::string_view name, std::string_view value) const { write_string_attr(id(), name, value); }
void Group::set_attr(std::string_view name, std::span<const double> values) const {
  write_attr_numbers(id(), name, values, false);
}
void Group::set_attr(std::string_view name, std::span<const std::int64_t> values) const {
  write_attr_numbers(id(), name, values, false);
}
void Group::set_attr(std::string_view name, std::span<const std::string> values) const {
  write_string_attr(id(), name, values);
}

double Group::attr_f64(std::string_view name) const { return read_attr<double>(id(), name, true).front(); }
std::int64_t Group::attr_i64(std::string_view name) const { return read_attr<std::int64_t>(id(), name, true).front(); }
std::uint64_t Group::attr_u64(std::string_view name) const {
  return read_attr<std::uint64_t>(id(), name, true).front();
}
std::string Group::attr_str(std::string_view name) const {
  std::vector<std::string> s = read_string_attr(id(), name);
  if (s.size() != 1) fail_at(id(), "", about(name, fmt::format("holds {} strings, read as one", s.size())));
  return s.front();
}
std::vector<double> Group::attr_f64s(std::string_view name) const { return read_attr<double>(id(), name, false); }
std::vector<std::int64_t> Group::attr_i64s(std::string_view name) const {
  return read_attr<std::int64_t>(id(), name, false);
}
std::vector<std::string> Group::attr_strs(std::string_view name) const { return read_string_attr(id(), name); }

bool Group::has_attr(std::string_view name) const {
  return check(H5Aexists(id(), std::string(name).c_str()), id(), "", about(name, "cannot look up")) > 0;
}
std::vector<std::string> Group::attr_names() const { return attribute_names(id()); }

void Group::set_units(std::span<const NamedUnit> units) const {
  std::size_t size = 0;
  for (const NamedUnit& u : units) size += u.unit.size() + 1;
  Handle type = own(H5Tcreate(H5T_COMPOUND, std::max<std::size_t>(size, 1)), id(), "", about("unit", "cannot create"));
  std::string packed(size, '\0');
  std::size_t offset = 0;
  for (const NamedUnit& u : units) {
    Handle member = string_type(u.unit.size() + 1, id(), "", H5T_CSET_ASCII);
    check(H5Tinsert(type.get(), u.name.c_str(), offset, member.get()), id(), "",
          about("unit", fmt::format("cannot add the member {}", u.name)));
    u.unit.copy(packed.data() + offset, u.unit.size());
    offset += u.unit.size() + 1;
  }
  write_attr(id(), "unit", type.get(), type.get(), {}, packed.data());
}

std::vector<Group::NamedUnit> Group::attr_units() const {
  std::vector<NamedUnit> out;
  if (!has_attr("unit")) {
    // Files written before the H5MD notation: "name: unit" strings.
    if (!has_attr("units")) return out;
    for (const std::string& item : attr_strs("units")) {
      const std::size_t colon = item.find(": ");
      if (colon != std::string::npos) out.push_back({item.substr(0, colon), item.substr(colon + 2)});
    }
    return out;
  }
  Handle a = open_attr(id(), "unit");
  Handle type = own(H5Aget_type(a.get()), id(), "", about("unit", "cannot get the type"));
  if (H5Tget_class(type.get()) != H5T_COMPOUND)
    fail_at(id(), "", about("unit", fmt::format("holds {}, read as a compound of units", describe_type(type.get()))));
  std::string packed(H5Tget_size(type.get()), '\0');
  check(H5Aread(a.get(), type.get(), packed.data()), id(), "", about("unit", "cannot read"));
  const int members = H5Tget_nmembers(type.get());
  for (int m = 0; m < members; ++m) {
    char* name = H5Tget_member_name(type.get(), static_cast<unsigned>(m));
    const std::size_t offset = H5Tget_member_offset(type.get(), static_cast<unsigned>(m));
    Handle member = own(H5Tget_member_type(type.get(), static_cast<unsigned>(m)), id(), "", about("unit", name));
    const std::size_t size = H5Tget_size(member.get());
    out.push_back({name, std::string(packed.data() + offset, strnlen(packed.data() + offset, size))});
    H5free_memory(name);
  }
  return out;
}

}  // namespace gd::io::h5
