// Provenance and the comparison of results outside it: the provenance checked against the build tree and the
// clock, and same_except_provenance shown to catch each kind of difference while ignoring /provenance.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <regex>

#include "io/compare.hpp"
#include "io/h5.hpp"
#include "io/provenance.hpp"
#include "tests/test_io_support.hpp"

namespace gd::test {
namespace {

namespace fs = std::filesystem;

std::string shell(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    std::array<char, 256> buf;
    while (fgets(buf.data(), buf.size(), p)) out += buf.data();
    pclose(p);
  }
  return out;
}

TEST(IoProvenance, DescribesThisBuildThisMachineAndNow) {
  const io::Provenance p = io::current_provenance();
  std::smatch m;
  const std::string top = file_bytes(fs::path(GRAINDRAG_SOURCE_DIR) / "CMakeLists.txt");
  ASSERT_TRUE(std::regex_search(top, m, std::regex(R"(project\(graindrag VERSION ([0-9.]+))")));
  const std::string version = m[1];
  EXPECT_EQ(p.version, version);
  EXPECT_EQ(io::project_version(), version);

  if (p.commit != "unknown") {  // a commit of this repository, as git abbreviates it
    ASSERT_TRUE(std::regex_match(p.commit, m, std::regex("([0-9a-f]{12})(-dirty)?"))) << p.commit;
    EXPECT_EQ(shell("git -C " GRAINDRAG_SOURCE_DIR " cat-file -t " + m[1].str() + " 2>/dev/null"), "commit\n");
  }

  char host[256] = {};
  gethostname(host, sizeof host - 1);
  EXPECT_EQ(p.host, host);
  EXPECT_FALSE(p.cpu_model.empty());

  ASSERT_TRUE(std::regex_match(p.date_utc, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)"))) << p.date_utc;
  std::tm utc{};
  strptime(p.date_utc.c_str(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  EXPECT_LE(std::abs(std::difftime(timegm(&utc), std::time(nullptr))), 5.0);
}

TEST(IoProvenance, WritesItsGroupAndTheConfig) {
  const fs::path file = scratch_dir() / "p.h5";
  const io::Provenance p{"1.2.3", "0123456789ab-dirty", "Some CPU @ 3 GHz", "2024-05-01T12:00:00Z", "node7"};
  const std::string toml = "[run]\nseed = 42\n";
  {
    io::h5::File f = io::h5::File::create(file);
    io::write_provenance(f.root(), p, toml, 42);
    f.close();
  }
  const io::h5::File f = io::h5::File::open(file);
  const io::h5::Group g = f.root().open_group("provenance");
  EXPECT_EQ(g.attr_str("version"), "1.2.3");
  EXPECT_EQ(g.attr_str("commit"), "0123456789ab-dirty");
  EXPECT_EQ(g.attr_str("cpu_model"), "Some CPU @ 3 GHz");
  EXPECT_EQ(g.attr_str("date_utc"), "2024-05-01T12:00:00Z");
  EXPECT_EQ(g.attr_str("host"), "node7");
  EXPECT_EQ(g.attr_u64("seed"), 42u);
  EXPECT_EQ(f.root().read_string("config"), toml);
  EXPECT_EQ(f.root().unit("config"), "");
}

// What a small result file holds; each test changes one thing in the second file.
struct Result {
  std::string config = "[run]\n";
  std::vector<double> force{1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  io::h5::Dims force_dims{2, 3};
  std::string force_units = "N";
  bool steps_unsigned = false;
  bool with_steps = true;
  double mean_force = 0.125;
  double wall_seconds = 3.5;  // a timing: differs from run to run
  bool timings_in_provenance = false;
  bool scales_swapped = false;     // the map's dimension scales attached the other way round
  std::string author = "A. Person";
};

void write_result(const fs::path& path, const io::Provenance& p, std::uint64_t seed, const Result& r) {
  io::h5::File f = io::h5::File::create(path);
  const io::h5::Group root = f.root();
  io::write_provenance(root, p, r.config, seed);
  if (r.timings_in_provenance) root.group("provenance/timings").set_attr("total_seconds", 9.0);
  const io::h5::Group drag = root.group("drag");
  drag.set_attr("mean_force", r.mean_force);
  drag.set_attr("wall_seconds", r.wall_seconds);
  drag.write("force", r.force, r.force_dims, r.force_units);
  const std::vector<std::int64_t> steps{10, 20};
  const std::vector<std::uint64_t> usteps{10, 20};
  if (r.with_steps && r.steps_unsigned) drag.write("step", usteps, {2}, "");
  if (r.with_steps && !r.steps_unsigned) drag.write("step", steps, {2}, "");
  const std::vector<double> axis{0.5, 1.5};
  for (const char* scale : {"x", "y"}) {
    drag.write(scale, axis, {2}, "m");
    drag.make_scale(scale, scale);
  }
  drag.write("map", std::vector<double>(4, 1.0), {2, 2}, "1");
  drag.attach_scale("map", r.scales_swapped ? "x" : "y", 0);
  drag.attach_scale("map", r.scales_swapped ? "y" : "x", 1);
  root.group("h5md/author").set_attr("name", r.author);
  f.close();
}

class IoCompare : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = scratch_dir();
    write_result(dir / "a.h5", {"0.1.0", "aaaaaaaaaaaa", "cpu A", "2024-01-01T00:00:00Z", "host-a"}, 1, {});
  }
  // Whether a file holding `b`, with other provenance and seed, compares equal to a.h5.
  bool same(const Result& b, const std::vector<std::string>& ignored = {}) {
    write_result(dir / "b.h5", {"0.1.1", "bbbbbbbbbbbb", "cpu B", "2025-06-30T23:59:59Z", "host-b"}, 2, b);
    difference = "not set";
    return io::same_except_provenance(dir / "a.h5", dir / "b.h5", ignored, &difference);
  }
  void expect_difference(const Result& b, const std::string& expected) {
    EXPECT_FALSE(same(b));
    EXPECT_EQ(difference, expected);
  }
  fs::path dir;
  std::string difference;
};

TEST_F(IoCompare, IgnoresEverythingUnderProvenance) {
  EXPECT_TRUE(same({}));
  EXPECT_EQ(difference, "");
  EXPECT_TRUE(same({.timings_in_provenance = true}));
}

TEST_F(IoCompare, DetectsAValueOneUlpAway) {
  Result b;
  b.force[4] = std::nextafter(5.0, 6.0);
  expect_difference(b, "/drag/force: values differ at element 4 (row-major)");
}

TEST_F(IoCompare, DetectsNegativeZero) {
  Result b;
  b.force[0] = 0.0;
  Result c = b;
  c.force[0] = -0.0;
  write_result(dir / "a.h5", {}, 1, b);
  expect_difference(c, "/drag/force: values differ at element 0 (row-major)");
}

TEST_F(IoCompare, DetectsDimsTypeAndUnits) {
  expect_difference({.force_dims = {3, 2}}, "/drag/force: dims differ ([2, 3] vs [3, 2])");
  expect_difference({.steps_unsigned = true}, "/drag/step: types differ (int64 vs uint64)");
  expect_difference({.force_units = "kN"}, "/drag/force: attribute 'unit': types differ (string[2] vs string[3])");
  expect_difference({.force_units = "M"}, "/drag/force: attribute 'unit': values differ at element 0 (row-major)");
}

// Dimension scales are compared by the objects they refer to; who ran it (H5MD's author) is provenance.
TEST_F(IoCompare, ComparesDimensionScalesByWhatTheyReferToAndLeavesOutTheAuthor) {
  expect_difference({.scales_swapped = true}, "/drag/map: attribute 'DIMENSION_LIST': refers to other objects");
  EXPECT_TRUE(same({.author = "Somebody Else"}));
}

TEST_F(IoCompare, DetectsAChangedAttributeUnlessIgnored) {
  expect_difference({.mean_force = 0.25}, "/drag: attribute 'mean_force': values differ at element 0 (row-major)");
  const Result timing{.wall_seconds = 4.0};
  expect_difference(timing, "/drag: attribute 'wall_seconds': values differ at element 0 (row-major)");
  EXPECT_TRUE(same(timing, {"wall_seconds"}));
}

TEST_F(IoCompare, DetectsAMissingDatasetAndAChangedConfig) {
  expect_difference({.with_steps = false}, "/drag: member 'step' only in the first file");
  EXPECT_FALSE(same({.config = "[run]\nseed = 3\n"}));
  EXPECT_TRUE(difference.starts_with("/config: types differ")) << difference;
}

}  // namespace
}  // namespace gd::test
