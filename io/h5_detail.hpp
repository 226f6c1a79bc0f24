#pragma once
// Shared by io/'s sources that call the HDF5 C API: error reporting and the element types.
#include <hdf5.h>

#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "io/h5.hpp"

namespace gd::io::h5::detail {

static_assert(std::is_same_v<Id, hid_t>);

// HDF5 prints its error stack to stderr by default; the setting is per thread in a thread-safe build.
void quiet_this_thread();

// Throws Error naming the file holding `loc` and the object `name` relative to it.
[[noreturn]] void fail_at(Id loc, std::string_view name, std::string_view what);
[[noreturn]] void fail(std::string_view file, std::string_view object, std::string_view what);
// HDF5's description of the failure just reported by the library, or "" if there is none.
std::string hdf5_says();
std::string name_of(Id object);  // its path in its file, or "?"

// A negative HDF5 return value means failure.
template <class R>
R check(R result, Id loc, std::string_view name, std::string_view what) {
  if (result < 0) fail_at(loc, name, std::string(what) + hdf5_says());
  return result;
}
inline Handle own(Id id, Id loc, std::string_view name, std::string_view what) {
  return Handle(check(id, loc, name, what));
}

std::string describe_type(Id type);  // e.g. "float64", "uint8", "string[12]"
Dims extent(Id space);
Handle dataspace(const Dims& dims, Id loc, std::string_view name);
// Fixed length, NUL-terminated, UTF-8 (ASCII where a standard asks for it: H5MD's unit strings).
Handle string_type(std::size_t size, Id loc, std::string_view name, H5T_cset_t cset = H5T_CSET_UTF8);

// Attributes of any object (group or dataset); errors name the object and the attribute.
void write_attr(Id object, std::string_view name, Id type_in_file, Id type_in_memory, const Dims& dims,
                const void* data);
void write_string_attr(Id object, std::string_view name, std::string_view value,
                       H5T_cset_t cset = H5T_CSET_UTF8);  // scalar
void write_string_attr(Id object, std::string_view name, std::span<const std::string> values);
std::vector<std::string> read_string_attr(Id object, std::string_view name);  // a scalar gives one
std::vector<std::string> attribute_names(Id object);                          // sorted

template <Element T>
Id file_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_IEEE_F64LE;
  if constexpr (std::is_same_v<T, float>) return H5T_IEEE_F32LE;
  if constexpr (std::is_same_v<T, std::int64_t>) return H5T_STD_I64LE;
  if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_STD_U64LE;
  if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_STD_U32LE;
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_STD_U8LE;
}
template <Element T>
Id memory_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
  if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
  if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_NATIVE_UINT64;
  if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_NATIVE_UINT32;
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
}

}  // namespace gd::io::h5::detail
