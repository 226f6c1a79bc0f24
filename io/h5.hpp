#pragma once
// A thin RAII layer over the HDF5 C API: files, groups, row-major datasets that carry their unit, and
// attributes. Files are deterministic: the same calls give the same bytes (no time stamps, pinned format).
// Units are strings in H5MD's notation (its units module: "m s-1", "kg m+2", "1" for a pure number); a dataset
// holds its unit in the scalar ASCII attribute `unit`, a group of scalar attributes holds theirs in one compound
// attribute `unit` with a member per attribute (set_units).
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gd::io::h5 {

// The message names the file, the object path and what went wrong, followed by HDF5's own explanation.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Id = std::int64_t;  // hid_t
using Dims = std::vector<std::size_t>;

// The element types a dataset may hold; they are stored little-endian.
template <class T>
concept Element = std::same_as<T, double> || std::same_as<T, float> || std::same_as<T, std::int64_t> ||
    std::same_as<T, std::uint64_t> || std::same_as<T, std::uint32_t> || std::same_as<T, std::uint8_t>;

// One reference to an HDF5 identifier; copies share the object, the last one closes it.
class Handle {
 public:
  Handle() = default;
  explicit Handle(Id id) : id_(id) {}
  Handle(const Handle& other);
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle other) noexcept;
  ~Handle();
  Id get() const { return id_; }
  Id release() { return std::exchange(id_, -1); }  // the caller now owns the reference

 private:
  Id id_ = -1;
};

enum class Kind { group, dataset, other };

class Group {
 public:
  explicit Group(Handle h) : h_(std::move(h)) {}

  // Opens the group at a relative (or absolute, "/...") path, creating it and any missing parents.
  Group group(std::string_view path) const;
  Group open_group(std::string_view path) const;  // throws if it is missing
  bool exists(std::string_view path) const;
  Kind kind(std::string_view path) const;
  std::vector<std::string> children() const;  // names of the direct members, sorted
  std::string path() const;                   // this group's path in its file

  // Datasets hold values.size() == product(dims) elements in row-major order; empty dims make a scalar. An empty
  // unit writes no `unit` attribute: for what is not a quantity (H5MD's step, id, species; text).
  void write(std::string_view name, std::span<const double> values, const Dims& dims, std::string_view unit) const;
  void write(std::string_view name, std::span<const float> values, const Dims& dims, std::string_view unit) const;
  void write(std::string_view name, std::span<const std::int64_t> values, const Dims& dims,
             std::string_view unit) const;
  void write(std::string_view name, std::span<const std::uint64_t> values, const Dims& dims,
             std::string_view unit) const;
  void write(std::string_view name, std::span<const std::uint32_t> values, const Dims& dims,
             std::string_view unit) const;
  void write(std::string_view name, std::span<const std::uint8_t> values, const Dims& dims,
             std::string_view unit) const;
  void write_string(std::string_view name, std::string_view text) const;
  // A 1-D dataset of fixed-length UTF-8 strings, each padded with NULs to the longest (with the unit of the
  // numbers they spell, if they do).
  void write_strings(std::string_view name, std::span<const std::string> texts, std::string_view unit = "") const;
  // An HDF5 enumeration over int8: labels[k] names the value k. With the labels {"FALSE", "TRUE"} it is what
  // h5py reads as numpy booleans.
  void write_enum(std::string_view name, std::span<const std::int8_t> values, const Dims& dims,
                  const std::vector<std::string>& labels) const;

  // Dimension scales (HDF5's H5DS, as h5py's Dataset.dims and netCDF-4 read them): `scale` becomes the scale
  // named `label`, then is attached to dimension `dim` of `dataset` (both members of this group).
  void make_scale(std::string_view scale, std::string_view label) const;
  void attach_scale(std::string_view dataset, std::string_view scale, unsigned dim) const;
  // A second name, `name`, in this group for the existing object at `target` (a hard link: no copy).
  void link(std::string_view target, std::string_view name) const;
  // A float64 dataset `name` of `dims` that is a view (HDF5's virtual dataset: no copy) of the block of the
  // float64 dataset `source` (in this file: absolute, or relative to this group) from `start` with `count` values
  // per dimension, unit stride, in row-major order; product(count) == product(dims). For readers that take whole
  // datasets only (XDMF's meshio and Xdmf3 readers: one frame of a [frames][grains] array).
  void write_view(std::string_view name, const Dims& dims, std::string_view source, const Dims& start,
                  const Dims& count, std::string_view unit) const;

  // The element type must match the stored one exactly: no silent conversions.
  template <Element T>
  std::vector<T> read(std::string_view name, Dims* dims = nullptr) const;
  // Any integer or real dataset as doubles (integers beyond 2^53 would round: counts here never are).
  std::vector<double> read_reals(std::string_view name, Dims* dims = nullptr) const;
  std::string read_string(std::string_view name) const;
  // The dataset's `unit`, or in a file written before it, its `units`; "" when it has neither.
  std::string unit(std::string_view dataset) const;

  // Attributes of this group; setting an existing one replaces it.
  void set_attr(std::string_view name, double value) const;
  void set_attr(std::string_view name, std::int64_t value) const;
  void set_attr(std::string_view name, std::uint64_t value) const;
  void set_attr(std::string_view name, std::string_view value) const;
  void set_attr(std::string_view name, std::span<const double> values) const;
  void set_attr(std::string_view name, std::span<const std::int64_t> values) const;
  void set_attr(std::string_view name, std::span<const std::string> values) const;
  double attr_f64(std::string_view name) const;
  std::int64_t attr_i64(std::string_view name) const;
  std::uint64_t attr_u64(std::string_view name) const;
  std::string attr_str(std::string_view name) const;
  std::vector<double> attr_f64s(std::string_view name) const;
  std::vector<std::int64_t> attr_i64s(std::string_view name) const;
  std::vector<std::string> attr_strs(std::string_view name) const;
  bool has_attr(std::string_view name) const;
  std::vector<std::string> attr_names() const;  // sorted

  // The units of this group's scalar attributes: the compound attribute `unit`, one fixed-length ASCII string
  // member per attribute, in the order given.
  struct NamedUnit {
    std::string name, unit;
  };
  void set_units(std::span<const NamedUnit> units) const;
  // The unit of each attribute that has one: from `unit`, or in a file written before it, from the list of
  // "name: unit" strings `units`.
  std::vector<NamedUnit> attr_units() const;

  // The raw identifier, for io/ code that needs the C API directly.
  Id id() const;

 private:
  Handle h_;
};

// A file owns its groups: closing it closes them, and a group used after that throws.
class File {
 public:
  static File create(const std::string& path);  // truncates an existing file
  static File open(const std::string& path);    // read-only
  File(File&&) = default;
  File& operator=(File&&) = default;
  File(const File&) = delete;  // one owner, so that close() does close
  File& operator=(const File&) = delete;
  Group root() const;
  void flush() const;
  // Closing happens on destruction too, but only close() reports a failure (a full disk, say).
  void close();
  const std::string& path() const { return path_; }

 private:
  File(Handle h, std::string path) : h_(std::move(h)), path_(std::move(path)) {}
  Handle h_;
  std::string path_;
};

}  // namespace gd::io::h5
