// Sweep files: the issue's example, base resolution, the order and content of the expansion, and each error.
#include <map>
#include <set>
#include <tuple>

#include "config/load.hpp"
#include "config/sweep_file.hpp"
#include "tests/test_config_support.hpp"

namespace gd::cfg {
namespace {

using test::data;
using test::error_of;
using test::schema;

// A sweep whose text is given here but which lives next to the test data, so "default.toml" is found.
Sweep sweep_of(std::string_view text) { return parse_sweep(schema(), text, data("sweep/inline.toml")); }

std::string base_line() { return "base = \"default.toml\"\n"; }

// overrides(i) for every i.
std::vector<std::vector<Override>> expand(const Sweep& s) {
  std::vector<std::vector<Override>> all;
  for (std::size_t i = 0; i < s.size(); ++i) all.push_back(s.overrides(i));
  return all;
}

TEST(ConfigSweep, TheIssueExampleResolvesItsBaseNextToTheSweepFile) {
  const Sweep s = load_sweep(schema(), data("sweep/issue.toml"));
  EXPECT_EQ(s.grids()[0].bases().front(), data("sweep/default.toml").lexically_normal());
  EXPECT_EQ(s.grids()[0].base_config().real("drag.distance"), 0.25);
  EXPECT_EQ(s.grids()[0].set(), (std::vector<Override>{{"bed.grains", std::int64_t{2000}}}));
  EXPECT_EQ(s.size(), 2u * 2u * 3u * 5u);
  ASSERT_EQ(s.grids()[0].axes().size(), 4u);
  // Schema order, not the file's.
  EXPECT_EQ(s.grids()[0].axes()[0].key, "intruder.shape");
  EXPECT_EQ(s.grids()[0].axes()[1].key, "intruder.depth");
  EXPECT_EQ(s.grids()[0].axes()[2].key, "drag.speed");
  EXPECT_EQ(s.grids()[0].axes()[3].key, "seed");
}

TEST(ConfigSweep, TheLastAxisInSchemaOrderVariesFastest) {
  const Sweep s = load_sweep(schema(), data("sweep/issue.toml"));
  const auto replica = [](std::string shape, double depth, double speed, std::int64_t seed) {
    return std::vector<Override>{{"bed.grains", std::int64_t{2000}},
                                 {"intruder.shape", shape},
                                 {"intruder.depth", depth},
                                 {"drag.speed", speed},
                                 {"seed", seed}};
  };
  EXPECT_EQ(s.overrides(0), replica("circle", 0.03, 0.618, 1));
  EXPECT_EQ(s.overrides(1), replica("circle", 0.03, 0.618, 2));
  EXPECT_EQ(s.overrides(5), replica("circle", 0.03, 2.06, 1));
  EXPECT_EQ(s.overrides(10), replica("circle", 0.075, 0.618, 1));
  EXPECT_EQ(s.overrides(20), replica("half-circle", 0.03, 0.618, 1));
  EXPECT_EQ(s.overrides(37), replica("half-circle", 0.075, 2.06, 3));
  EXPECT_EQ(s.overrides(59), replica("inverted-half-circle", 0.075, 2.06, 5));
  EXPECT_THROW(s.overrides(60), std::out_of_range);
}

TEST(ConfigSweep, ExpansionIsTheFullProductOnce) {
  const Sweep s = load_sweep(schema(), data("sweep/issue.toml"));
  const auto all = expand(s);
  ASSERT_EQ(all.size(), 60u);
  std::set<std::string> distinct;
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i], s.overrides(i));
    distinct.insert(s.config(i).to_toml());
  }
  EXPECT_EQ(distinct.size(), 60u);
}

TEST(ConfigSweep, AReplicaIsItsBaseWithItsOverridesAsSets) {
  const Sweep s = load_sweep(schema(), data("sweep/issue.toml"));
  const Config c = s.config(37);
  EXPECT_EQ(c.text("intruder.shape"), "half-circle");
  EXPECT_EQ(c.real("intruder.depth"), 0.075);
  EXPECT_EQ(c.real("drag.speed"), 2.06);
  EXPECT_EQ(c.integer("seed"), 3);
  EXPECT_EQ(c.integer("bed.grains"), 2000);
  EXPECT_EQ(c.real("drag.distance"), 0.25);  // from the base
  EXPECT_EQ(c.text("output.label"), "sweep");
  // The overrides, as a user would type them, reproduce the replica.
  std::vector<std::string> sets;
  for (const auto& o : s.overrides(37)) sets.push_back(o.key + "=" + to_toml(o.value));
  EXPECT_EQ(load(schema(), s.grids()[0].bases().front(), sets), c);
}

TEST(ConfigSweep, WithoutAxesThereIsOneReplica) {
  const Sweep s = sweep_of(base_line() + "[set]\nbed.grains = 7\n");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s.config(0).integer("bed.grains"), 7);
  EXPECT_EQ(sweep_of(base_line()).config(0), s.grids()[0].base_config());
}

TEST(ConfigSweep, AnAbsoluteBaseIsTakenAsIs) {
  const auto base = data("sweep/default.toml");
  const Sweep s = parse_sweep(schema(), "base = \"" + base.string() + "\"\n", "/nonexistent/dir/s.toml");
  EXPECT_EQ(s.grids()[0].bases().front(), base);
  EXPECT_EQ(s.grids()[0].base_config().real("drag.distance"), 0.25);
}

TEST(ConfigSweep, ARelativeBaseMayLeaveTheSweepDirectory) {
  const Sweep s = sweep_of("base = \"../partial.toml\"\n");
  EXPECT_EQ(s.grids()[0].bases().front(), data("partial.toml").lexically_normal());
  EXPECT_EQ(s.grids()[0].base_config().integer("seed"), 7);
}

TEST(ConfigSweep, AnAxisOfAnArrayKeyIsAListOfArrays) {
  const Sweep s = sweep_of(base_line() + "[axes]\n\"bed.diameters\" = [[0.003], [0.002, 4]]\n");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.config(1).reals("bed.diameters"), (std::vector<double>{0.002, 4.0}));
  EXPECT_EQ(error_of([] { sweep_of(base_line() + "[axes]\n\"bed.diameters\" = [0.003, 0.004]\n"); }).key(),
            "bed.diameters");
}

TEST(ConfigSweep, AxesAndSetAcceptTablesAndDottedKeys) {
  const Sweep a = sweep_of(base_line() + "[axes]\ndrag.speed = [1, 2]\n[set.bed]\ngrains = 3\n");
  const Sweep b = sweep_of(base_line() + "[axes.drag]\nspeed = [1.0, 2.0]\n[set]\n\"bed.grains\" = 3\n");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(expand(a), expand(b));
}

TEST(ConfigSweep, Errors) {
  struct Case {
    std::string text, key, message;  // message: a part of what()
  };
  const std::vector<Case> cases = {
      {base_line() + "replicas = 3\n", "replicas", "inline.toml:2: replicas: not a sweep key"},
      {"[axes]\nseed = [1]\n", "base", "inline.toml: base: missing"},
      {"base = 3\n", "base", "inline.toml:1: base: must be a string"},
      {"base = \"nope.toml\"\n", "base", "inline.toml:1: base = \"nope.toml\": no such file"},
      {base_line() + "[axes]\nseed = []\n", "seed", "inline.toml:3: seed: an axis must be a non-empty list"},
      {base_line() + "[axes]\nseed = 3\n", "seed", "a fixed value goes in [set]"},
      {base_line() + "[axes]\nseed = [1, 2, 1]\n", "seed", "seed: 1 appears twice"},
      {base_line() + "[axes]\n\"drag.sped\" = [1]\n", "drag.sped", "did you mean drag.speed?"},
      {base_line() + "[axes]\n\"drag.speed\" = [1, -1]\n", "drag.speed",
       "inline.toml:3: drag.speed = -1: must be a real number > 0 (m/s)"},
      {base_line() + "[axes]\n\"intruder.shape\" = [\"circle\", \"square\"]\n", "intruder.shape", "\"square\""},
      {base_line() + "[axes]\n\"bed.grains\" = [10, 20.5]\n", "bed.grains", "bed.grains = 20.5: must be an integer"},
      {base_line() + "[set]\n\"bed.grains\" = 0\n", "bed.grains", "inline.toml:3: bed.grains = 0"},
      {base_line() + "[axes]\nseed = [1, 2]\n[set]\nseed = 3\n", "seed",
       "inline.toml:5: seed: in both [axes] and [set]"},
      {base_line() + "axes = [1]\n", "axes", "axes: must be a table"},
      {"base = \"default.toml\"\nbase = \"x\"\n", "", "malformed TOML"},
  };
  for (const auto& c : cases) {
    const Error e = error_of([&] { sweep_of(c.text); });
    EXPECT_EQ(e.key(), c.key) << c.text;
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what() << "\nfor\n" << c.text;
  }
}

TEST(ConfigSweep, ErrorsInTheBaseNameTheBaseFile) {
  const Error e = error_of([] { sweep_of("base = \"../bad.toml\"\n"); });
  EXPECT_EQ(e.key(), "drag.speed");
  EXPECT_EQ(e.source(), data("bad.toml").lexically_normal().string() + ":3");
  const Error missing = error_of([] { load_sweep(schema(), data("sweep/no-such-sweep.toml")); });
  EXPECT_NE(std::string(missing.what()).find("cannot read file"), std::string::npos);
}

}  // namespace
}  // namespace gd::cfg

namespace gd::cfg {
namespace {

TEST(ConfigSweep, GridsFollowOneAnotherEachFromItsOwnBase) {
  const Sweep s = sweep_of(
      "[[grid]]\nbase = \"default.toml\"\n[grid.axes]\nseed = [1, 2]\n\"drag.speed\" = [1.0, 2.0, 3.0]\n"
      "[[grid]]\nbase = \"../partial.toml\"\n[grid.axes]\n\"drag.speed\" = [4.0, 5.0]\n[grid.set]\n"
      "\"bed.grains\" = 9\n");
  ASSERT_EQ(s.grids().size(), 2u);
  ASSERT_EQ(s.size(), 6u + 2u);
  // The first grid's replicas in its own order (this schema declares seed last: it varies fastest), then
  // the second's.
  EXPECT_EQ(s.config(0).integer("seed"), 1);
  EXPECT_EQ(s.config(1).integer("seed"), 2);
  EXPECT_EQ(s.config(2).real("drag.speed"), 2.0);
  EXPECT_EQ(s.config(4).real("drag.speed"), 3.0);
  EXPECT_EQ(s.config(5).real("drag.distance"), 0.25);  // default.toml's
  EXPECT_EQ(s.config(6).real("drag.speed"), 4.0);
  EXPECT_EQ(s.config(7).real("drag.speed"), 5.0);
  EXPECT_EQ(s.config(7).integer("bed.grains"), 9);
  EXPECT_EQ(s.config(7).integer("seed"), 7);  // partial.toml's
  EXPECT_EQ(&s.locate(7).first, &s.grids()[1]);
  EXPECT_EQ(s.locate(7).second, 1u);
  EXPECT_THROW(s.locate(8), std::out_of_range);
  // Overrides reproduce each replica from its own grid's base.
  std::vector<std::string> sets;
  for (const auto& o : s.overrides(7)) sets.push_back(o.key + "=" + to_toml(o.value));
  EXPECT_EQ(load(schema(), s.grids()[1].bases().front(), sets), s.config(7));
}

TEST(ConfigSweep, GridErrors) {
  const std::string grid = "[[grid]]\nbase = \"default.toml\"\n";
  EXPECT_EQ(error_of([&] { sweep_of(base_line() + grid); }).key(), "base");               // both forms
  EXPECT_EQ(error_of([&] { sweep_of("grid = 3\n"); }).key(), "grid");                     // not tables
  EXPECT_EQ(error_of([&] { sweep_of(grid + "speed = 1\n"); }).key(), "speed");            // unknown in a grid
  EXPECT_EQ(error_of([&] { sweep_of("[[grid]]\n[grid.axes]\nseed = [1]\n"); }).key(), "base");  // no base
  EXPECT_EQ(error_of([&] { sweep_of(grid + "[grid.axes]\nseed = [1]\n[grid.set]\nseed = 2\n"); }).key(), "seed");
}

}  // namespace
}  // namespace gd::cfg

namespace gd::cfg {
namespace {

// A variant (of, with): the replicas of the sweep it names, each config its grid's base, then the with-file, then
// the grid's set and axes, so a key the with-file alone sets takes its value and the set and axes still win.
TEST(ConfigSweep, AVariantIsItsSweepWithAFileAfterEachBase) {
  const Sweep original = load_sweep(schema(), data("sweep/issue.toml"));
  const Sweep variant = load_sweep(schema(), data("sweep/variant.toml"));
  ASSERT_EQ(variant.size(), original.size());
  ASSERT_EQ(variant.grids().size(), 1u);
  EXPECT_EQ(variant.grids()[0].bases(), (std::vector<std::filesystem::path>{
                                            data("sweep/default.toml").lexically_normal(),
                                            data("sweep/overlay.toml").lexically_normal()}));
  for (std::size_t i = 0; i < variant.size(); ++i) {
    EXPECT_EQ(variant.overrides(i), original.overrides(i));
    Config expected = original.config(i);
    expected.set("time.dt", 5e-6, "test");
    EXPECT_EQ(variant.config(i), expected) << "replica " << i;
  }
  EXPECT_EQ(variant.config(0).integer("bed.grains"), 2000);  // issue.toml's [set], not overlay.toml's 3000
  EXPECT_EQ(variant.config(0).real("drag.distance"), 0.25);  // the base's, which the overlay leaves alone
}

TEST(ConfigSweep, VariantErrors) {
  const std::string of = "of = \"issue.toml\"\n";
  EXPECT_EQ(error_of([&] { sweep_of(of); }).key(), "with");                                      // no with
  EXPECT_EQ(error_of([&] { sweep_of(of + "with = \"nothing.toml\"\n"); }).key(), "with");        // no such file
  EXPECT_EQ(error_of([&] { sweep_of("of = \"nothing.toml\"\nwith = \"overlay.toml\"\n"); }).key(), "of");
  EXPECT_EQ(error_of([&] { sweep_of(of + "with = \"overlay.toml\"\n" + base_line()); }).key(), "base");  // mixed
  EXPECT_EQ(error_of([&] { sweep_of("of = \"variant.toml\"\nwith = \"overlay.toml\"\n"); }).key(), "of");  // nested
  const Error bad = error_of([&] { sweep_of(of + "with = \"overlay.toml\"\n[axes]\nseed = [1]\n"); });
  EXPECT_EQ(bad.key(), "axes");
  EXPECT_NE(std::string(bad.what()).find("a variant has only of"), std::string::npos) << bad.what();
}

}  // namespace
}  // namespace gd::cfg
