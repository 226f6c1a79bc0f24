#include "io/compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "io/h5_detail.hpp"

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
    // Who ran it, where and when: H5MD's author is the person, as /provenance holds the machine.
    for (const char* who : {"/provenance", "/h5md/author"})
      for (std::vector<std::string>* n : {&names, &names_b})
        std::erase_if(*n, [&](const std::string& name) { return join(path, name) == who; });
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

  // The stored bytes of a dataset or attribute, read in the type it has in the file. Object references (the
  // dimension scales' DIMENSION_LIST and REFERENCE_LIST) become the paths they point to: their bytes are
  // addresses, which differ between files that hold the same objects.
  template <class Read>
  static std::string bytes(Id type, Id space, Id object, std::string_view name, Read read) {
    if (H5Tdetect_class(type, H5T_REFERENCE) > 0) return references(type, space, object, name, read);
    if (H5Tdetect_class(type, H5T_VLEN) > 0 || H5Tis_variable_str(type) > 0)
      fail_at(object, name, "holds variable-length data: cannot compare bytes");
    std::string out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)) * H5Tget_size(type), '\0');
    if (!out.empty()) check(read(out.data()), object, name, "cannot read for comparison");
    return out;
  }

  static std::string path_of(Id object, const hobj_ref_t& ref) {
    char name[1024] = "";
    H5Rget_name(object, H5R_OBJECT, &ref, name, sizeof name);
    return name;
  }

  // A vlen of object references (DIMENSION_LIST) or a compound holding them (REFERENCE_LIST), as text.
  template <class Read>
  static std::string references(Id type, Id space, Id object, std::string_view name, Read read) {
    const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
    std::string out;
    if (H5Tget_class(type) == H5T_VLEN) {
      std::vector<hvl_t> lists(n);
      if (n > 0) check(read(lists.data()), object, name, "cannot read for comparison");
      for (const hvl_t& l : lists) {
        for (std::size_t k = 0; k < l.len; ++k) out += path_of(object, static_cast<const hobj_ref_t*>(l.p)[k]) + ";";
        out += "\n";
      }
      H5Dvlen_reclaim(type, space, H5P_DEFAULT, lists.data());
      return out;
    }
    if (H5Tget_class(type) != H5T_COMPOUND) fail_at(object, name, "holds references in a form not compared");
    const std::size_t size = H5Tget_size(type);
    std::string raw(n * size, '\0');
    if (n > 0) check(read(raw.data()), object, name, "cannot read for comparison");
    for (std::size_t i = 0; i < n; ++i)
      for (unsigned m = 0; m < static_cast<unsigned>(H5Tget_nmembers(type)); ++m) {
        const char* at = raw.data() + i * size + H5Tget_member_offset(type, m);
        Handle member(H5Tget_member_type(type, m));
        if (H5Tget_class(member.get()) == H5T_REFERENCE) {
          hobj_ref_t ref;
          std::memcpy(&ref, at, sizeof ref);
          out += path_of(object, ref) + ";";
        } else {
          out += std::string(at, H5Tget_size(member.get())) + ";";
        }
      }
    return out;
  }

  // Type, dims and bytes of two stored values (datasets or attributes) already known to exist.
  static std::string same_values(Id ta, Id tb, Id sa, Id sb, const std::string& bytes_a, const std::string& bytes_b,
                                 const std::string& where) {
    if (H5Tequal(ta, tb) <= 0)
      return fmt::format("{}: types differ ({} vs {})", where, describe_type(ta), describe_type(tb));
    const h5::Dims da = extent(sa), db = extent(sb);
    if (da != db) return fmt::format("{}: dims differ ([{}] vs [{}])", where, fmt::join(da, ", "), fmt::join(db, ", "));
    if (H5Tdetect_class(ta, H5T_REFERENCE) > 0)
      return bytes_a == bytes_b ? "" : fmt::format("{}: refers to other objects", where);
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
