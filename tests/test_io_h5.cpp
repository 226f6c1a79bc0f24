// The HDF5 wrapper: round trips of every element type, dims, units and attribute; the stored types checked
// through the C API itself; errors that name file and object; and byte-identical files from identical calls.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <thread>

#include "io/h5.hpp"
#include "tests/test_io_support.hpp"

namespace gd::test {
namespace {

using io::h5::Dims;

// The type HDF5 itself reports for a dataset, compared with the little-endian type we promise.
bool stored_as(const std::string& file, const char* dataset, hid_t expected) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
  const hid_t t = H5Dget_type(d);
  const bool same = H5Tequal(t, expected) > 0;
  H5Tclose(t), H5Dclose(d), H5Fclose(f);
  return same;
}

template <class T>
std::vector<T> extremes() {
  using L = std::numeric_limits<T>;
  if constexpr (std::is_floating_point_v<T>)
    return {T(0), T(-0.0), L::lowest(), L::max(), L::denorm_min(), L::infinity(), L::quiet_NaN(), T(1) / T(3)};
  else
    return {T(0), T(1), L::lowest(), L::max(), T(L::max() / 3)};
}

template <class T>
void expect_round_trip(const io::h5::Group& g, const char* name) {
  std::vector<T> v;
  for (int copy = 0; copy < 3; ++copy)
    for (T x : extremes<T>()) v.push_back(x);
  const Dims dims{3, v.size() / 3};
  g.write(name, v, dims, "kg m-3");
  Dims read_dims;
  const std::vector<T> back = g.read<T>(name, &read_dims);
  EXPECT_EQ(read_dims, dims) << name;
  ASSERT_EQ(back.size(), v.size()) << name;
  using Bits = std::conditional_t<sizeof(T) == 8, std::uint64_t,
                                  std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint8_t>>;
  for (std::size_t i = 0; i < v.size(); ++i)  // bit for bit, so NaN and -0 count too
    EXPECT_EQ(std::bit_cast<Bits>(back[i]), std::bit_cast<Bits>(v[i])) << name << "[" << i << "]";
  EXPECT_EQ(g.unit(name), "kg m-3");
}

TEST(IoH5, EveryElementTypeRoundTripsWithDimsUnitsAndLittleEndianStorage) {
  const std::string file = (scratch_dir() / "types.h5").string();
  {
    io::h5::File f = io::h5::File::create(file);
    const io::h5::Group g = f.root().group("types");
    expect_round_trip<double>(g, "f64");
    expect_round_trip<float>(g, "f32");
    expect_round_trip<std::int64_t>(g, "i64");
    expect_round_trip<std::uint64_t>(g, "u64");
    expect_round_trip<std::uint32_t>(g, "u32");
    expect_round_trip<std::uint8_t>(g, "u8");
    f.close();
  }
  EXPECT_TRUE(stored_as(file, "/types/f64", H5T_IEEE_F64LE));
  EXPECT_TRUE(stored_as(file, "/types/f32", H5T_IEEE_F32LE));
  EXPECT_TRUE(stored_as(file, "/types/i64", H5T_STD_I64LE));
  EXPECT_TRUE(stored_as(file, "/types/u64", H5T_STD_U64LE));
  EXPECT_TRUE(stored_as(file, "/types/u32", H5T_STD_U32LE));
  EXPECT_TRUE(stored_as(file, "/types/u8", H5T_STD_U8LE));
  EXPECT_FALSE(stored_as(file, "/types/f64", H5T_IEEE_F32LE));  // the probe can tell types apart

  // And the values survive a reopen, read-only.
  const io::h5::File f = io::h5::File::open(file);
  Dims dims;
  const std::vector<std::uint8_t> u8 = f.root().read<std::uint8_t>("types/u8", &dims);
  EXPECT_EQ(dims, (Dims{3, 5}));
  EXPECT_EQ(u8[3], 255);
  EXPECT_EQ(u8[4], 85);
}

TEST(IoH5, ScalarEmptyAndHigherRankShapes) {
  const std::string file = (scratch_dir() / "shapes.h5").string();
  io::h5::File f = io::h5::File::create(file);
  const io::h5::Group g = f.root();
  const std::vector<double> one{9.81}, none;
  std::vector<std::int64_t> cube(2 * 3 * 4);
  for (std::size_t i = 0; i < cube.size(); ++i) cube[i] = static_cast<std::int64_t>(i) - 7;
  g.write("g", one, {}, "m s-2");
  g.write("nothing", none, {0, 3}, "m");
  g.write("cube", cube, {2, 3, 4}, "1");

  Dims dims{99};
  EXPECT_EQ(g.read<double>("g", &dims), one);
  EXPECT_TRUE(dims.empty());
  EXPECT_TRUE(g.read<double>("nothing", &dims).empty());
  EXPECT_EQ(dims, (Dims{0, 3}));
  EXPECT_EQ(g.read<std::int64_t>("cube", &dims), cube);
  EXPECT_EQ(dims, (Dims{2, 3, 4}));
  EXPECT_EQ(g.unit("g"), "m s-2");
  EXPECT_EQ(g.unit("cube"), "1");
}

TEST(IoH5, StringsRoundTripIncludingEmptyAndUtf8) {
  const std::string file = (scratch_dir() / "strings.h5").string();
  const std::string toml = "# résumé\n[grains]\nsmall_diameter = 3.0e-3  # m\nname = \"a \\\"b\\\"\"\n";
  io::h5::File f = io::h5::File::create(file);
  const io::h5::Group g = f.root();
  g.write_string("config", toml);
  g.write_string("empty", "");
  EXPECT_EQ(g.read_string("config"), toml);
  EXPECT_EQ(g.read_string("empty"), "");
  EXPECT_EQ(g.unit("config"), "");  // text is no quantity
}

// The unit attribute as H5MD's units module states it: scalar, fixed-length, ASCII.
TEST(IoH5, UnitsAreScalarAsciiStringsAndNoneForWhatIsNoQuantity) {
  const std::string file = (scratch_dir() / "units.h5").string();
  {
    io::h5::File f = io::h5::File::create(file);
    f.root().write("v", std::vector<double>{1.0}, {1}, "m s-1");
    f.root().write("step", std::vector<std::int64_t>{1}, {1}, "");
    f.close();
  }
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, "v", H5P_DEFAULT);
  const hid_t a = H5Aopen(d, "unit", H5P_DEFAULT);
  const hid_t t = H5Aget_type(a), sp = H5Aget_space(a);
  EXPECT_EQ(H5Tget_class(t), H5T_STRING);
  EXPECT_LE(H5Tis_variable_str(t), 0);
  EXPECT_EQ(H5Tget_cset(t), H5T_CSET_ASCII);
  EXPECT_EQ(H5Sget_simple_extent_type(sp), H5S_SCALAR);
  const hid_t step = H5Dopen2(f, "step", H5P_DEFAULT);
  EXPECT_EQ(H5Aexists(step, "unit"), 0);
  H5Dclose(step), H5Sclose(sp), H5Tclose(t), H5Aclose(a), H5Dclose(d), H5Fclose(f);
}

TEST(IoH5, GroupUnitsRoundTripAndOlderListsAreRead) {
  const std::string file = (scratch_dir() / "group-units.h5").string();
  io::h5::File f = io::h5::File::create(file);
  const io::h5::Group now = f.root().group("now"), before = f.root().group("before");
  now.set_attr("speed", 1.0);
  const std::vector<io::h5::Group::NamedUnit> units{{"speed", "m s-1"}, {"grains", "1"}, {"torque", "N m"}};
  now.set_units(units);
  const std::vector<std::string> list{"speed: m/s", "grains: 1"};
  before.set_attr("units", std::span<const std::string>(list));
  const auto got = now.attr_units();
  ASSERT_EQ(got.size(), 3u);
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].name, units[k].name);
    EXPECT_EQ(got[k].unit, units[k].unit);
  }
  const auto old = before.attr_units();
  ASSERT_EQ(old.size(), 2u);
  EXPECT_EQ(old[0].name, "speed");
  EXPECT_EQ(old[0].unit, "m/s");
  EXPECT_TRUE(f.root().group("none").attr_units().empty());
  // A dataset of a file written before `unit`: its `units`.
  before.write("x", std::vector<double>{1.0}, {1}, "");
  H5LTset_attribute_string(before.id(), "x", "units", "m");
  EXPECT_EQ(before.unit("x"), "m");
}

TEST(IoH5, StringColumnsEnumerationsIntegersReadAsRealsLinksAndDimensionScales) {
  const std::string file = (scratch_dir() / "table.h5").string();
  {
    io::h5::File f = io::h5::File::create(file);
    const io::h5::Group g = f.root();
    const std::vector<std::string> shapes{"circle", "half-circle", ""};
    g.write_strings("shape", shapes);
    g.write_enum("complete", std::vector<std::int8_t>{1, 0, 1}, {3}, {"FALSE", "TRUE"});
    g.write("runs", std::vector<std::uint64_t>{2, 0, 9007199254740992u}, {3}, "1");
    g.write("x", std::vector<double>{-1, 0, 1}, {3}, "m");
    g.write("map", std::vector<double>(6, 2.0), {2, 3}, "1");
    g.make_scale("x", "x (cell centres)");
    g.attach_scale("map", "x", 1);
    g.link("/x", "also_x");
    f.close();
  }
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t map = H5Dopen2(f, "map", H5P_DEFAULT), x = H5Dopen2(f, "x", H5P_DEFAULT);
  EXPECT_GT(H5DSis_scale(x), 0);
  EXPECT_GT(H5DSis_attached(map, x, 1), 0);
  EXPECT_EQ(H5DSis_attached(map, x, 0), 0);
  char label[32] = "";
  H5DSget_scale_name(x, label, sizeof label);
  EXPECT_STREQ(label, "x (cell centres)");
  H5O_info_t a{}, b{};
  H5Oget_info_by_name2(f, "x", &a, H5O_INFO_BASIC, H5P_DEFAULT);
  H5Oget_info_by_name2(f, "also_x", &b, H5O_INFO_BASIC, H5P_DEFAULT);
  EXPECT_EQ(a.addr, b.addr);  // one object, two names
  EXPECT_EQ(a.rc, 2u);
  const hid_t complete = H5Dopen2(f, "complete", H5P_DEFAULT), type = H5Dget_type(complete);
  EXPECT_EQ(H5Tget_class(type), H5T_ENUM);
  char name[8] = "";
  const std::int8_t one = 1;
  H5Tenum_nameof(type, &one, name, sizeof name);
  EXPECT_STREQ(name, "TRUE");
  H5Tclose(type), H5Dclose(complete), H5Dclose(x), H5Dclose(map), H5Fclose(f);

  const io::h5::File r = io::h5::File::open(file);
  const std::vector<double> runs = r.root().read_reals("runs");
  EXPECT_EQ(runs, (std::vector<double>{2.0, 0.0, 9007199254740992.0}));
  EXPECT_THROW(r.root().read_reals("shape"), io::h5::Error);
}

// A view is HDF5's virtual dataset of the same file (source ".") holding the selected block, read as any dataset,
// also after the file is renamed; blocks that do not fit and sources that are not float64 are refused.
TEST(IoH5, ViewsHoldTheirBlockWithoutACopy) {
  const auto dir = scratch_dir();
  const std::string file = (dir / "views.h5").string(), moved = (dir / "moved.h5").string();
  std::vector<double> cube(3 * 4 * 2);
  for (std::size_t k = 0; k < cube.size(); ++k) cube[k] = static_cast<double>(k);  // [f][i][c] = 8 f + 2 i + c
  {
    io::h5::File f = io::h5::File::create(file);
    const io::h5::Group g = f.root().group("frames");
    g.write("cube", cube, {3, 4, 2}, "m");
    g.write("ids", std::vector<std::int64_t>{0, 1, 2, 3}, {4}, "");
    g.write_view("second", {4, 2}, "/frames/cube", {1, 0, 0}, {1, 4, 2}, "m");
    g.write_view("second_y", {4}, "cube", {1, 0, 1}, {1, 4, 1}, "m s-1");
    EXPECT_THROW(g.write_view("beyond", {4}, "cube", {3, 0, 0}, {1, 4, 1}, "m"), io::h5::Error);
    EXPECT_THROW(g.write_view("too_many", {5}, "cube", {0, 0, 0}, {1, 4, 1}, "m"), io::h5::Error);
    EXPECT_THROW(g.write_view("rank", {4}, "cube", {0, 0}, {1, 4}, "m"), io::h5::Error);
    EXPECT_THROW(g.write_view("ints", {4}, "ids", {0}, {4}, "m"), io::h5::Error);
    f.close();
  }
  std::filesystem::rename(file, moved);
  const hid_t f = H5Fopen(moved.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, "frames/second_y", H5P_DEFAULT), plist = H5Dget_create_plist(d);
  EXPECT_EQ(H5Pget_layout(plist), H5D_VIRTUAL);
  size_t count = 0;
  H5Pget_virtual_count(plist, &count);
  EXPECT_EQ(count, 1u);
  char source_file[8] = "", source[32] = "";
  H5Pget_virtual_filename(plist, 0, source_file, sizeof source_file);
  H5Pget_virtual_dsetname(plist, 0, source, sizeof source);
  EXPECT_STREQ(source_file, ".");
  EXPECT_STREQ(source, "/frames/cube");  // a relative source, found from the root
  H5Pclose(plist), H5Dclose(d), H5Fclose(f);
  const io::h5::File r = io::h5::File::open(moved);
  const io::h5::Group g = r.root().open_group("frames");
  Dims dims;
  EXPECT_EQ(g.read<double>("second", &dims), (std::vector<double>{8, 9, 10, 11, 12, 13, 14, 15}));
  EXPECT_EQ(dims, (Dims{4, 2}));
  EXPECT_EQ(g.read<double>("second_y", &dims), (std::vector<double>{9, 11, 13, 15}));
  EXPECT_EQ(dims, (Dims{4}));
  EXPECT_EQ(g.unit("second_y"), "m s-1");
  EXPECT_FALSE(g.exists("beyond") || g.exists("too_many") || g.exists("rank") || g.exists("ints"));
}

TEST(IoH5, AttributesOfEveryKindRoundTripAndReplace) {
  const std::string file = (scratch_dir() / "attrs.h5").string();
  {
    io::h5::File f = io::h5::File::create(file);
    const io::h5::Group g = f.root().group("run");
    g.set_attr("dt", 1.749e-5);
    g.set_attr("steps", std::int64_t{-42});
    g.set_attr("seed", std::numeric_limits<std::uint64_t>::max());
    g.set_attr("law", "Hertz with damping");
    const std::vector<double> gravity{0.0, -9.81}, no_values;
    g.set_attr("gravity", gravity);
    g.set_attr("nothing", no_values);
    const std::vector<std::int64_t> version{1, 1};
    g.set_attr("version", version);
    const std::vector<std::string> walls{"none", "periodic"};
    g.set_attr("boundary", walls);
    g.set_attr("law", "Hooke");  // replaces
    f.close();
  }
  const io::h5::File f = io::h5::File::open(file);
  const io::h5::Group g = f.root().open_group("run");
  EXPECT_EQ(g.attr_f64("dt"), 1.749e-5);
  EXPECT_EQ(g.attr_i64("steps"), -42);
  EXPECT_EQ(g.attr_u64("seed"), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(g.attr_str("law"), "Hooke");
  EXPECT_EQ(g.attr_f64s("gravity"), (std::vector<double>{0.0, -9.81}));
  EXPECT_TRUE(g.attr_f64s("nothing").empty());
  EXPECT_EQ(g.attr_i64s("version"), (std::vector<std::int64_t>{1, 1}));
  EXPECT_EQ(g.attr_strs("boundary"), (std::vector<std::string>{"none", "periodic"}));
  EXPECT_TRUE(g.has_attr("seed"));
  EXPECT_FALSE(g.has_attr("date"));
  EXPECT_EQ(g.attr_names(),
            (std::vector<std::string>{"boundary", "dt", "gravity", "law", "nothing", "seed", "steps", "version"}));
  EXPECT_THROW(g.attr_i64("dt"), io::h5::Error);        // float64, not int64
  EXPECT_THROW(g.attr_f64("gravity"), io::h5::Error);   // a vector, not a scalar
  EXPECT_THROW(g.attr_str("boundary"), io::h5::Error);  // two strings, not one
}

TEST(IoH5, GroupsNestExistAndList) {
  const std::string file = (scratch_dir() / "groups.h5").string();
  io::h5::File f = io::h5::File::create(file);
  const io::h5::Group root = f.root();
  const io::h5::Group c = root.group("a/b/c");
  EXPECT_EQ(c.path(), "/a/b/c");
  c.set_attr("mark", 1.0);
  EXPECT_EQ(root.group("a/b/c").attr_f64("mark"), 1.0);  // opened, not recreated
  EXPECT_EQ(c.group("/a").path(), "/a");                 // absolute from anywhere
  const std::vector<double> v{1, 2};
  root.group("a").write("data", v, {2}, "m");
  root.group("a").group("z");

  EXPECT_TRUE(root.exists("a"));
  EXPECT_TRUE(root.exists("a/b/c"));
  EXPECT_TRUE(c.exists("/a/data"));
  EXPECT_FALSE(root.exists("a/x"));
  EXPECT_FALSE(root.exists("x/y/z"));
  EXPECT_FALSE(root.exists("a/data/below"));  // a dataset has no members
  EXPECT_EQ(root.kind("a/b"), io::h5::Kind::group);
  EXPECT_EQ(root.kind("a/data"), io::h5::Kind::dataset);
  EXPECT_EQ(root.open_group("a").children(), (std::vector<std::string>{"b", "data", "z"}));
  EXPECT_THROW(root.open_group("a/missing"), io::h5::Error);
  EXPECT_THROW(root.group("a/data"), io::h5::Error);  // a dataset is in the way
}

// Runs `f`, which must throw io::h5::Error, and returns its message.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const io::h5::Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no io::h5::Error thrown";
  return "";
}

TEST(IoH5, ErrorsNameFileObjectAndCauseWithoutPrintingHdf5Traces) {
  const std::string file = (scratch_dir() / "errors.h5").string();
  testing::internal::CaptureStderr();
  std::string missing, mismatch, wrong_type, bad_dims, duplicate, closed;
  {
    missing = error_of([&] { io::h5::File::open(file + ".absent"); });
    io::h5::File f = io::h5::File::create(file);
    const io::h5::Group g = f.root().group("grains");
    const std::vector<double> x{1, 2, 3};
    g.write("x", x, {3}, "m");
    mismatch = error_of([&] { g.open_group("y"); });
    wrong_type = error_of([&] { g.read<float>("x"); });
    bad_dims = error_of([&] { g.write("z", x, {2, 2}, "m"); });
    duplicate = error_of([&] { g.write("x", x, {3}, "m"); });
    f.close();
    closed = error_of([&] { g.children(); });  // the file owned the group
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");

  EXPECT_NE(missing.find(file + ".absent"), std::string::npos) << missing;
  EXPECT_NE(missing.find("No such file"), std::string::npos) << missing;  // HDF5's own explanation kept
  EXPECT_NE(mismatch.find(file), std::string::npos) << mismatch;
  EXPECT_NE(mismatch.find("/grains/y"), std::string::npos) << mismatch;
  EXPECT_NE(wrong_type.find("/grains/x: holds float64, read as float32"), std::string::npos) << wrong_type;
  EXPECT_NE(bad_dims.find("/grains/z: 3 values do not fill dims [2, 2]"), std::string::npos) << bad_dims;
  EXPECT_NE(duplicate.find("/grains/x: cannot create the dataset"), std::string::npos) << duplicate;
  EXPECT_FALSE(closed.empty());
}

// Everything a result file holds, written in one fixed order.
void write_sample(const std::string& path) {
  io::h5::File f = io::h5::File::create(path);
  const io::h5::Group root = f.root();
  root.set_attr("title", "determinism");
  const io::h5::Group g = root.group("particles/all");
  std::vector<double> x(1000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.01 * static_cast<double>(i));
  const std::vector<std::uint32_t> ids{3, 1, 2};
  g.write("x", x, {500, 2}, "m");
  g.write("ids", ids, {3}, "1");
  g.write_string("note", "text");
  g.set_attr("dt", 1e-5);
  const std::vector<std::string> b{"none", "none"};
  g.group("box").set_attr("boundary", b);
  f.close();
}

TEST(IoH5, SameCallsGiveByteIdenticalFilesEvenSecondsApart) {
  const auto dir = scratch_dir();
  write_sample((dir / "a.h5").string());
  // HDF5's time stamps have one-second resolution: were any written, these files would differ.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  write_sample((dir / "b.h5").string());
  const std::string a = file_bytes(dir / "a.h5"), b = file_bytes(dir / "b.h5");
  EXPECT_GT(a.size(), 8000u);
  EXPECT_TRUE(a == b) << "files of " << a.size() << " and " << b.size() << " bytes differ";
}

}  // namespace
}  // namespace gd::test
