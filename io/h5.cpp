// Files, groups and datasets.
#include <fmt/format.h>
#include <hdf5_hl.h>

#include <cstring>
#include <functional>
#include <numeric>

#include "io/h5_detail.hpp"

namespace gd::io::h5 {

using namespace detail;

namespace {

std::string str(std::string_view s) { return std::string(s); }

std::vector<std::string> components(std::string_view path) {
  std::vector<std::string> out;
  for (std::size_t begin = 0; begin < path.size();) {
    const std::size_t end = std::min(path.find('/', begin), path.size());
    if (end > begin) out.emplace_back(path.substr(begin, end - begin));
    begin = end + 1;
  }
  return out;
}

// Time stamps would make two otherwise identical files differ.
Handle creation_plist(Id cls, Id loc, std::string_view name) {
  Handle p = own(H5Pcreate(cls), loc, name, "cannot create a property list");
  check(H5Pset_obj_track_times(p.get(), false), loc, name, "cannot turn off time tracking");
  return p;
}

Handle access_plist(const std::string& path) {
  Handle p(H5Pcreate(H5P_FILE_ACCESS));
  // A pinned format version keeps the bytes stable across library upgrades; 1.8's is read everywhere. Objects
  // are written in it; only what 1.8 cannot store (virtual datasets: write_view) takes 1.10's.
  if (p.get() < 0 || H5Pset_libver_bounds(p.get(), H5F_LIBVER_V18, H5F_LIBVER_V110) < 0 ||
      H5Pset_fclose_degree(p.get(), H5F_CLOSE_STRONG) < 0)
    fail(path, "/", "cannot set up file access" + hdf5_says());
  return p;
}

}  // namespace

// ---- File

File File::create(const std::string& path) {
  quiet_this_thread();
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE));  // a group creation list too: it governs the root group
  if (fcpl.get() < 0 || H5Pset_obj_track_times(fcpl.get(), false) < 0)
    fail(path, "/", "cannot set up file creation" + hdf5_says());
  const Handle fapl = access_plist(path);  // named: closing a temporary would clear HDF5's error report
  const Id id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
  if (id < 0) fail(path, "/", "cannot create the file" + hdf5_says());
  return File(Handle(id), path);
}

File File::open(const std::string& path) {
  quiet_this_thread();
  const Handle fapl = access_plist(path);
  const Id id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get());
  if (id < 0) fail(path, "/", "cannot open the file for reading" + hdf5_says());
  return File(Handle(id), path);
}

Group File::root() const {
  quiet_this_thread();
  const Id id = H5Gopen2(h_.get(), "/", H5P_DEFAULT);
  if (id < 0) fail(path_, "/", "cannot open the root group (is the file closed?)" + hdf5_says());
  return Group(Handle(id));
}

void File::flush() const {
  quiet_this_thread();
  if (H5Fflush(h_.get(), H5F_SCOPE_GLOBAL) < 0) fail(path_, "/", "cannot flush" + hdf5_says());
}

void File::close() {
  quiet_this_thread();
  const Id id = h_.release();
  if (id < 0 || H5Iis_valid(id) <= 0) return;
  if (H5Fclose(id) < 0) fail(path_, "/", "cannot close the file" + hdf5_says());
}

// ---- Group structure

Id Group::id() const {
  quiet_this_thread();
  return h_.get();
}

std::string Group::path() const { return name_of(id()); }

Group Group::group(std::string_view path) const {
  Group g = path.starts_with('/') ? open_group("/") : *this;
  for (const std::string& name : components(path)) {
    const Id loc = g.id();
    const bool present = check(H5Lexists(loc, name.c_str(), H5P_DEFAULT), loc, name, "cannot look up") > 0;
    // Created one level at a time: intermediate groups made by HDF5 itself would carry time stamps.
    g = Group(present ? own(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), loc, name, "cannot open the group")
                      : own(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT,
                                       creation_plist(H5P_GROUP_CREATE, loc, name).get(), H5P_DEFAULT),
                            loc, name, "cannot create the group"));
  }
  return g;
}

Group Group::open_group(std::string_view path) const {
  return Group(own(H5Gopen2(id(), str(path).c_str(), H5P_DEFAULT), id(), path, "cannot open the group"));
}

bool Group::exists(std::string_view path) const {
  const std::vector<std::string> parts = components(path);
  std::string prefix = path.starts_with('/') ? "/" : "";
  for (std::size_t i = 0; i < parts.size(); ++i) {
    prefix += (i > 0 ? "/" : "") + parts[i];
    // H5Lexists wants every parent to be a group, so descend one level at a time.
    if (H5Lexists(id(), prefix.c_str(), H5P_DEFAULT) <= 0 || H5Oexists_by_name(id(), prefix.c_str(), H5P_DEFAULT) <= 0)
      return false;
    if (i + 1 < parts.size() && kind(prefix) != Kind::group) return false;
  }
  return true;
}

Kind Group::kind(std::string_view path) const {
  Handle object = own(H5Oopen(id(), str(path).c_str(), H5P_DEFAULT), id(), path, "cannot open the object");
  switch (H5Iget_type(object.get())) {
    case H5I_GROUP: return Kind::group;
    case H5I_DATASET: return Kind::dataset;
    default: return Kind::other;
  }
}

std::vector<std::string> Group::children() const {
  std::vector<std::string> names;
  const auto collect = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  check(H5Literate(id(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names), id(), "", "cannot list the members");
  return names;
}

// ---- Datasets

namespace {

void write_unit(Id dataset, std::string_view unit) {
  if (!unit.empty()) write_string_attr(dataset, "unit", unit, H5T_CSET_ASCII);
}

Handle create_dataset(Id loc, std::string_view name, Id type, const Dims& dims) {
  return own(H5Dcreate2(loc, str(name).c_str(), type, dataspace(dims, loc, name).get(), H5P_DEFAULT,
                        creation_plist(H5P_DATASET_CREATE, loc, name).get(), H5P_DEFAULT),
             loc, name, "cannot create the dataset");
}

void check_fills(Id loc, std::string_view name, std::size_t values, const Dims& dims) {
  const std::size_t n = std::accumulate(dims.begin(), dims.end(), std::size_t{1}, std::multiplies<>());
  if (n != values) fail_at(loc, name, fmt::format("{} values do not fill dims [{}]", values, fmt::join(dims, ", ")));
}

template <Element T>
void write_numeric(const Group& g, std::string_view name, std::span<const T> values, const Dims& dims,
                   std::string_view unit) {
  const Id loc = g.id();
  check_fills(loc, name, values.size(), dims);
  Handle ds = create_dataset(loc, name, file_type<T>(), dims);
  if (!values.empty())
    check(H5Dwrite(ds.get(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), loc, name,
          "cannot write the dataset");
  write_unit(ds.get(), unit);
}

Handle open_dataset(Id loc, std::string_view name) {
  return own(H5Dopen2(loc, str(name).c_str(), H5P_DEFAULT), loc, name, "cannot open the dataset");
}

}  // namespace

void Group::write(std::string_view name, std::span<const double> v, const Dims& dims, std::string_view unit) const {
  write_numeric(*this, name, v, dims, unit);
}
void Group::write(std::string_view name, std::span<const float> v, const Dims& dims, std::string_view unit) const {
  write_numeric(*this, name, v, dims, unit);
}
void Group::write(std::string_view name, std::span<const std::int64_t> v, const Dims& dims,
                  std::string_view unit) const {
  write_numeric(*this, name, v, dims, unit);
}
void Group::write(std::string_view name, std::span<const std::uint64_t> v, const Dims& dims,
                  std::string_view unit) const {
  write_numeric(*this, name, v, dims, unit);
}
void Group::write(std::string_view name, std::span<const std::uint32_t> v, const Dims& dims,
                  std::string_view unit) const {
  write_numeric(*this, name, v, dims, unit);
}
void Group::write(std::string_view name, std::span<const std::uint8_t> v, const Dims& dims,
                  std::string_view unit) const {
  write_numeric(*this, name, v, dims, unit);
}

void Group::write_string(std::string_view name, std::string_view text) const {
  const Id loc = id();
  Handle type = string_type(text.size() + 1, loc, name);
  Handle ds = create_dataset(loc, name, type.get(), {});
  check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, str(text).c_str()), loc, name,
        "cannot write the dataset");
}

void Group::write_strings(std::string_view name, std::span<const std::string> texts, std::string_view unit) const {
  const Id loc = id();
  std::size_t size = 1;
  for (const std::string& t : texts) size = std::max(size, t.size() + 1);
  std::string packed(texts.size() * size, '\0');
  for (std::size_t i = 0; i < texts.size(); ++i) texts[i].copy(packed.data() + i * size, texts[i].size());
  Handle type = string_type(size, loc, name);
  Handle ds = create_dataset(loc, name, type.get(), {texts.size()});
  if (!texts.empty())
    check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, packed.data()), loc, name,
          "cannot write the dataset");
  write_unit(ds.get(), unit);
}

void Group::write_enum(std::string_view name, std::span<const std::int8_t> values, const Dims& dims,
                       const std::vector<std::string>& labels) const {
  const Id loc = id();
  check_fills(loc, name, values.size(), dims);
  Handle type = own(H5Tenum_create(H5T_NATIVE_INT8), loc, name, "cannot create the enumeration type");
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const auto value = static_cast<std::int8_t>(k);
    check(H5Tenum_insert(type.get(), labels[k].c_str(), &value), loc, name, "cannot name an enumeration value");
  }
  Handle ds = create_dataset(loc, name, type.get(), dims);
  if (!values.empty())
    check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), loc, name,
          "cannot write the dataset");
}

void Group::make_scale(std::string_view scale, std::string_view label) const {
  Handle ds = open_dataset(id(), scale);
  check(H5DSset_scale(ds.get(), str(label).c_str()), id(), scale, "cannot make a dimension scale");
}

void Group::attach_scale(std::string_view dataset, std::string_view scale, unsigned dim) const {
  Handle ds = open_dataset(id(), dataset), sc = open_dataset(id(), scale);
  check(H5DSattach_scale(ds.get(), sc.get(), dim), id(), dataset,
        fmt::format("cannot attach the dimension scale {} to dimension {}", scale, dim));
}

void Group::link(std::string_view target, std::string_view name) const {
  check(H5Lcreate_hard(id(), str(target).c_str(), id(), str(name).c_str(), H5P_DEFAULT, H5P_DEFAULT), id(), name,
        fmt::format("cannot link to {}", target));
}

void Group::write_view(std::string_view name, const Dims& dims, std::string_view source, const Dims& start,
                       const Dims& count, std::string_view unit) const {
  const Id loc = id();
  Handle src = open_dataset(loc, source);
  Handle type = own(H5Dget_type(src.get()), loc, source, "cannot get the type");
  if (H5Tequal(type.get(), file_type<double>()) <= 0)
    fail_at(loc, source, fmt::format("holds {}, viewed as float64", describe_type(type.get())));
  Handle src_space = own(H5Dget_space(src.get()), loc, source, "cannot get the dataspace");
  const Dims src_dims = extent(src_space.get());
  const auto product = [](const Dims& d) {
    return std::accumulate(d.begin(), d.end(), std::size_t{1}, std::multiplies<>());
  };
  bool inside = start.size() == src_dims.size() && count.size() == src_dims.size();
  for (std::size_t k = 0; inside && k < start.size(); ++k) inside = count[k] > 0 && start[k] + count[k] <= src_dims[k];
  if (!inside || product(count) != product(dims))
    fail_at(loc, name, fmt::format("a view of [{}] from [{}] of {} [{}] does not fit", fmt::join(dims, ", "),
                                   fmt::join(start, ", "), source, fmt::join(src_dims, ", ")));
  const std::vector<hsize_t> first(start.begin(), start.end()), block(count.begin(), count.end());
  check(H5Sselect_hyperslab(src_space.get(), H5S_SELECT_SET, first.data(), nullptr, block.data(), nullptr), loc,
        source, "cannot select the block");
  Handle view_space = dataspace(dims, loc, name);
  Handle dcpl = creation_plist(H5P_DATASET_CREATE, loc, name);
  // "." names this very file, whatever it is called later (written under a temporary name, then renamed); HDF5
  // looks the source up from the root.
  const std::string here = path() == "/" ? "" : path();
  const std::string absolute = source.starts_with('/') ? str(source) : fmt::format("{}/{}", here, source);
  check(H5Pset_virtual(dcpl.get(), view_space.get(), ".", absolute.c_str(), src_space.get()), loc, name,
        "cannot map the view");
  Handle ds = own(H5Dcreate2(loc, str(name).c_str(), file_type<double>(), view_space.get(), H5P_DEFAULT, dcpl.get(),
                             H5P_DEFAULT),
                  loc, name, "cannot create the view");
  write_unit(ds.get(), unit);
}

template <Element T>
std::vector<T> Group::read(std::string_view name, Dims* dims) const {
  const Id loc = id();
  Handle ds = open_dataset(loc, name);
  Handle type = own(H5Dget_type(ds.get()), loc, name, "cannot get the type");
  if (H5Tequal(type.get(), file_type<T>()) <= 0)
    fail_at(loc, name, fmt::format("holds {}, read as {}", describe_type(type.get()), describe_type(file_type<T>())));
  Handle space = own(H5Dget_space(ds.get()), loc, name, "cannot get the dataspace");
  const hssize_t n = check(H5Sget_simple_extent_npoints(space.get()), loc, name, "cannot count the elements");
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n > 0)
    check(H5Dread(ds.get(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), loc, name,
          "cannot read the dataset");
  if (dims) *dims = extent(space.get());
  return out;
}
template std::vector<double> Group::read(std::string_view, Dims*) const;
template std::vector<float> Group::read(std::string_view, Dims*) const;
template std::vector<std::int64_t> Group::read(std::string_view, Dims*) const;
template std::vector<std::uint64_t> Group::read(std::string_view, Dims*) const;
template std::vector<std::uint32_t> Group::read(std::string_view, Dims*) const;
template std::vector<std::uint8_t> Group::read(std::string_view, Dims*) const;

std::vector<double> Group::read_reals(std::string_view name, Dims* dims) const {
  const Id loc = id();
  Handle ds = open_dataset(loc, name);
  Handle type = own(H5Dget_type(ds.get()), loc, name, "cannot get the type");
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_INTEGER && cls != H5T_FLOAT)
    fail_at(loc, name, fmt::format("holds {}, read as numbers", describe_type(type.get())));
  Handle space = own(H5Dget_space(ds.get()), loc, name, "cannot get the dataspace");
  const hssize_t n = check(H5Sget_simple_extent_npoints(space.get()), loc, name, "cannot count the elements");
  std::vector<double> out(static_cast<std::size_t>(n));
  if (n > 0)
    check(H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), loc, name,
          "cannot read the dataset");
  if (dims) *dims = extent(space.get());
  return out;
}

std::string Group::read_string(std::string_view name) const {
  const Id loc = id();
  Handle ds = open_dataset(loc, name);
  Handle type = own(H5Dget_type(ds.get()), loc, name, "cannot get the type");
  Handle space = own(H5Dget_space(ds.get()), loc, name, "cannot get the dataspace");
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0 ||
      H5Sget_simple_extent_type(space.get()) != H5S_SCALAR)
    fail_at(loc, name, fmt::format("holds {}, read as one fixed-length string", describe_type(type.get())));
  std::string text(H5Tget_size(type.get()), '\0');
  check(H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), loc, name,
        "cannot read the dataset");
  text.resize(strnlen(text.data(), text.size()));
  return text;
}

std::string Group::unit(std::string_view dataset) const {
  Handle ds = open_dataset(id(), dataset);
  for (const char* attribute : {"unit", "units"}) {  // "units": files written before the H5MD notation
    if (check(H5Aexists(ds.get(), attribute), id(), dataset, "cannot look up the unit") <= 0) continue;
    const std::vector<std::string> u = read_string_attr(ds.get(), attribute);
    if (u.size() != 1) fail_at(id(), dataset, fmt::format("attribute '{}' is not a single string", attribute));
    return u.front();
  }
  return "";
}

}  // namespace gd::io::h5
