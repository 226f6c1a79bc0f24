#include "io/h5_detail.hpp"

#include <fmt/format.h>

#include <string>
#include <utility>

namespace gd::io::h5 {

// Identifiers may outlive their file (closing a file closes its objects), so check before letting go.
Handle::Handle(const Handle& other) : id_(other.id_) {
  if (id_ >= 0 && H5Iis_valid(id_) > 0) H5Iinc_ref(id_);
}
Handle::Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)) {}
Handle& Handle::operator=(Handle other) noexcept {
  std::swap(id_, other.id_);
  return *this;
}
Handle::~Handle() {
  if (id_ >= 0 && H5Iis_valid(id_) > 0) H5Idec_ref(id_);
}

namespace detail {

// HDF5's exit handler closes what is still open; after a write that failed (a full disk), a file's objects are
// half closed and that handler crashes (SIGSEGV in H5D_close). Every file is closed explicitly here, and a
// failed one is a temporary that is removed, so the handler has nothing to do: it is turned off before the
// library starts.
[[maybe_unused]] const bool kNoExitHandler = H5dont_atexit() >= 0;

void quiet_this_thread() {
  thread_local bool quiet = false;
  if (!quiet) quiet = H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0;
}

std::string hdf5_says() {
  // The innermost entry of HDF5's error stack is the specific one ("object 'y' doesn't exist").
  std::string innermost;
  const auto keep = [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
    *static_cast<std::string*>(out) = e->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, keep, &innermost);
  H5Eclear2(H5E_DEFAULT);
  std::erase(innermost, '\n');
  return innermost.empty() ? std::string() : fmt::format(" [HDF5: {}]", innermost);
}

namespace {

// HDF5's two-call idiom for names: ask for the length, then fill.
template <class F>
std::string name_from(F get) {
  const ssize_t n = get(nullptr, 0);
  if (n <= 0) return "?";
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  get(s.data(), s.size());
  s.resize(static_cast<std::size_t>(n));
  return s;
}

}  // namespace

std::string name_of(Id object) {
  return name_from([&](char* s, std::size_t n) { return H5Iget_name(object, s, n); });
}

void fail(std::string_view file, std::string_view object, std::string_view what) {
  throw Error(fmt::format("{}: {}: {}", file, object, what));
}

void fail_at(Id loc, std::string_view name, std::string_view what) {
  if (H5Iis_valid(loc) <= 0) fail("(file already closed)", name.empty() ? "(object)" : name, what);
  const std::string file = name_from([&](char* s, std::size_t n) { return H5Fget_name(loc, s, n); });
  std::string object = name_of(loc);
  if (name.starts_with('/'))
    object = name;
  else if (!name.empty())
    object = fmt::format("{}{}{}", object, object.ends_with('/') ? "" : "/", name);
  H5Eclear2(H5E_DEFAULT);
  fail(file, object, what);
}

std::string describe_type(Id type) {
  const std::size_t bits = 8 * H5Tget_size(type);
  std::string name;
  switch (H5Tget_class(type)) {
    case H5T_INTEGER: name = fmt::format("{}int{}", H5Tget_sign(type) == H5T_SGN_NONE ? "u" : "", bits); break;
    case H5T_FLOAT: name = fmt::format("float{}", bits); break;
    case H5T_STRING:
      return H5Tis_variable_str(type) > 0 ? "variable-length string" : fmt::format("string[{}]", bits / 8);
    default: return "a compound or other non-scalar type";
  }
  return H5Tget_order(type) == H5T_ORDER_BE ? name + " big-endian" : name;
}

Dims extent(Id space) {
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> d(rank > 0 ? static_cast<std::size_t>(rank) : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space, d.data(), nullptr);
  return Dims(d.begin(), d.end());
}

Handle dataspace(const Dims& dims, Id loc, std::string_view name) {
  if (dims.empty()) return own(H5Screate(H5S_SCALAR), loc, name, "cannot create a scalar dataspace");
  const std::vector<hsize_t> d(dims.begin(), dims.end());
  return own(H5Screate_simple(static_cast<int>(d.size()), d.data(), nullptr), loc, name, "cannot create a dataspace");
}

Handle string_type(std::size_t size, Id loc, std::string_view name, H5T_cset_t cset) {
  Handle t = own(H5Tcopy(H5T_C_S1), loc, name, "cannot copy the string type");
  check(H5Tset_size(t.get(), size), loc, name, "cannot size the string type");
  check(H5Tset_strpad(t.get(), H5T_STR_NULLTERM), loc, name, "cannot set the string padding");
  check(H5Tset_cset(t.get(), cset), loc, name, "cannot set the string encoding");
  return t;
}

}  // namespace detail
}  // namespace gd::io::h5
