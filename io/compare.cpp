#include "compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "h5_detail.hpp"

namespace gd::io {

using namespace h5::detail;
using h5::Handle;
using h5::Id;

namespace {

// Each step returns "" when its objects agree, else the first difference.
class Comparison {
 public:
  explicit Comparison(const std::vector<std::string>& ignored) : ignored_(ignored) {}

  std::string groups(const h5::Group& a, const h5::Group& b, const std::string& path) const {
    if (std::string d = attributes(a.id(), b.id(), path); !d.empty()) return d;
    std::vector<std::string> names = a.children(), names_b = b.children();
    if (path == "/") {
      std::erase(names, "provenance");
      std::erase(names_b, "provenance");
    }
    if (std::string d = same_names(names, names_b, path, "member"); !d.empty()) return d;
    for (const std::string& name : names) {
      const std::string child = join(path, name);
      const h5::Kind kind = a.kind(name);
      if (kind != b.kind(name)) return child + ": a group in one file, a dataset in the other";
      if (kind == h5::Kind::other) fail_at(a.id(), name, "neither a group nor a dataset: cannot compare");
      const std::string d = kind == h5::Kind::group ? groups(a.open_group(name), b.open_group(name), child)
                                                    : datasets(a.id(), b.id(), name, child);
      if (!d.empty()) return d;
    }
    return "";
  }

 private:
  static std::string join(const std::string& path, const std::string& name) {
    return path == "/" ? "/" + name : path + "/" + name;
  }

  static std::string same_names(const std::vector<std::string>& a, const std::vector<std::string>& b,
                                const std::string& path, std::string_view what) {
    for (const std::string& n : a)
      if (!std::binary_search(b.begin(), b.end(), n))
        return fmt::format("{}: {} '{}' only in the first file", path, what, n);
    for (const std::string& n : b)
      if (!std::binary_search(a.begin(), a.end(), n))
        return fmt::format("{}: {} '{}' only in the second file", path, what, n);
    return "";
  }

  // The stored bytes of a dataset or attribute, read in the type it has in the file.
  template <class Read>
  static std::string bytes(Id type, Id space, Id object, std::string_view name, Read read) {
    if (H5Tdetect_class(type, H5T_VLEN) > 0 || H5Tis_variable_str(type) > 0)
      fail_at(object, name, "holds variable-length data: cannot compare bytes");
    std::string out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)) * H5Tget_size(type), '\0');
    if (!out.empty()) check(read(out.data()), object, name, "cannot read for comparison");
    return out;
  }

  // Type, dims and bytes of two stored values (datasets or attributes) already known to exist.
  static std::string same_values(Id ta, Id tb, Id sa, Id sb, const std::string& bytes_a, const std::string& bytes_b,
                                 const std::string& where) {
    if (H5Tequal(ta, tb) <= 0)
      return fmt::format("{}: types differ ({} vs {})", where, describe_type(ta), describe_type(tb));
    const h5::Dims da = extent(sa), db = extent(sb);
    if (da != db) return fmt::format("{}: dims differ ([{}] vs [{}])", where, fmt::join(da, ", "), fmt::join(db, ", "));
    const auto mismatch = std::mismatch(bytes_a.begin(), bytes_a.end(), bytes_b.begin()).first;
    if (mismatch != bytes_a.end())
      return fmt::format("{}: values differ at element {} (row-major)", where,
                         static_cast<std::size_t>(mismatch - bytes_a.begin()) / H5Tget_size(ta));
    return "";
  }

  std::string datasets(Id ga, Id gb, const std::string& name, const std::string& path) const {
    const auto open = [&](Id g) {
      return own(H5Dopen2(g, name.c_str(), H5P_DEFAULT), g, name, "cannot open the dataset");
    };
    Handle a = open(ga), b = open(gb);
    Handle ta = own(H5Dget_type(a.get()), ga, name, "cannot get the type");
    Handle tb = own(H5Dget_type(b.get()), gb, name, "cannot get the type");
    Handle sa = own(H5Dget_space(a.get()), ga, name, "cannot get the dataspace");
    Handle sb = own(H5Dget_space(b.get()), gb, name, "cannot get the dataspace");
    const auto read = [](Id ds, Id type) {
      return [=](void* buf) { return H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); };
    };
    std::string d = same_values(ta.get(), tb.get(), sa.get(), sb.get(),
                                bytes(ta.get(), sa.get(), ga, name, read(a.get(), ta.get())),
                                bytes(tb.get(), sb.get(), gb, name, read(b.get(), tb.get())), path);
    return d.empty() ? attributes(a.get(), b.get(), path) : d;
  }

  std::string attributes(Id a, Id b, const std::string& path) const {
    const auto kept = [&](Id object) {
      std::vector<std::string> names = attribute_names(object);
      std::erase_if(names, [&](const std::string& n) { return std::ranges::count(ignored_, n) > 0; });
      return names;
    };
    const std::vector<std::string> names = kept(a);
    if (std::string d = same_names(names, kept(b), path, "attribute"); !d.empty()) return d;
    for (const std::string& name : names) {
      const std::string where = fmt::format("{}: attribute '{}'", path, name);
      const auto open = [&](Id o) {
        return own(H5Aopen(o, name.c_str(), H5P_DEFAULT), o, "", where + ": cannot open");
      };
      Handle xa = open(a), xb = open(b);
      Handle ta = own(H5Aget_type(xa.get()), a, "", where), tb = own(H5Aget_type(xb.get()), b, "", where);
      Handle sa = own(H5Aget_space(xa.get()), a, "", where), sb = own(H5Aget_space(xb.get()), b, "", where);
      const auto read = [](Id attr, Id type) { return [=](void* buf) { return H5Aread(attr, type, buf); }; };
      const std::string d = same_values(ta.get(), tb.get(), sa.get(), sb.get(),
                                        bytes(ta.get(), sa.get(), a, "", read(xa.get(), ta.get())),
                                        bytes(tb.get(), sb.get(), b, "", read(xb.get(), tb.get())), where);
      if (!d.empty()) return d;
    }
    return "";
  }

  const std::vector<std::string>& ignored_;
};

}  // namespace

bool same_except_provenance(const std::filesystem::path& a, const std::filesystem::path& b,
                            const std::vector<std::string>& ignored_attributes, std::string* first_difference) {
  const h5::File fa = h5::File::open(a), fb = h5::File::open(b);
  const std::string d = Comparison(ignored_attributes).groups(fa.root(), fb.root(), "/");
  if (first_difference) *first_difference = d;
  return d.empty();
}

}  // namespace gd::io
