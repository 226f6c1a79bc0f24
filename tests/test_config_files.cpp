// Config files and --set: precedence, the spellings of a key, every kind of bad input, and the canonical TOML
// (exact bytes, independent of the file's layout, read back to an equal Config).
#include <cstring>

#include "config/load.hpp"
#include "tests/test_config_support.hpp"

namespace gd::cfg {
namespace {

using test::data;
using test::error_of;
using test::schema;

Config parse_text(std::string_view text, const std::vector<std::string>& sets = {}) {
  return parse(schema(), text, "t.toml", sets);
}

TEST(ConfigFile, OverridesSomeKeysAndLeavesTheRestAtTheirDefaults) {
  const Config c = load(schema(), data("partial.toml"));
  EXPECT_EQ(c.integer("seed"), 7);
  EXPECT_EQ(c.real("drag.speed"), 2.06);
  EXPECT_EQ(c.text("intruder.shape"), "half-circle");
  EXPECT_EQ(c.real("intruder.depth"), 3.0);
  Config expected = defaults(schema());
  expected.set("seed", std::int64_t{7}, "t");
  expected.set("drag.speed", 2.06, "t");
  expected.set("intruder.shape", std::string("half-circle"), "t");
  expected.set("intruder.depth", 3.0, "t");
  EXPECT_EQ(c, expected);
}

TEST(ConfigFile, SetOverridesTheFileAndTheLastSetWins) {
  const Config c = load(schema(), data("partial.toml"),
                        {"drag.speed=0.618", "seed = 3", "intruder.shape=inverted-half-circle", "seed=4"});
  EXPECT_EQ(c.real("drag.speed"), 0.618);
  EXPECT_EQ(c.integer("seed"), 4);
  EXPECT_EQ(c.text("intruder.shape"), "inverted-half-circle");
  EXPECT_EQ(c.real("intruder.depth"), 3.0);  // from the file, not --set
}

TEST(ConfigFile, SetValuesAreTomlAndBareWordsAreStringsForStringKeys) {
  const Config c = parse_text("", {"bed.diameters=[0.001, 2]", "output.compress=false", "drag.speed=2",
                                   "output.label=a b", "intruder.shape=\"half-circle\"", "bed.grains=0x10"});
  EXPECT_EQ(c.reals("bed.diameters"), (std::vector<double>{0.001, 2.0}));
  EXPECT_FALSE(c.boolean("output.compress"));
  EXPECT_EQ(c.real("drag.speed"), 2.0);
  EXPECT_EQ(c.text("output.label"), "a b");
  EXPECT_EQ(c.text("intruder.shape"), "half-circle");
  EXPECT_EQ(c.integer("bed.grains"), 16);
  // A bare word that looks like another type is still the string itself.
  EXPECT_EQ(parse_text("", {"output.label=true"}).text("output.label"), "true");
}

TEST(ConfigFile, TablesDottedKeysAndQuotedDottedKeysAreTheSameKey) {
  const Config tables = parse_text("[drag]\nspeed = 2.5\n[bed]\ngrains = 10\n");
  const Config dotted = parse_text("drag.speed = 2.5\nbed.grains = 10\n");
  const Config quoted = parse_text("\"drag.speed\" = 2.5\n\"bed.grains\" = 10\n");
  const Config inline_table = parse_text("drag = { speed = 2.5 }\nbed = { grains = 10 }\n");
  EXPECT_EQ(tables.real("drag.speed"), 2.5);
  EXPECT_EQ(tables.integer("bed.grains"), 10);
  EXPECT_EQ(tables, dotted);
  EXPECT_EQ(tables, quoted);
  EXPECT_EQ(tables, inline_table);
}

TEST(ConfigFile, AKeyGivenTwiceInTwoSpellingsIsAnError) {
  const Error e = error_of([] { parse_text("\"drag.speed\" = 1\n[drag]\nspeed = 2\n"); });
  EXPECT_EQ(e.key(), "drag.speed");
  EXPECT_STREQ(e.what(), "t.toml:3: drag.speed: given twice");
}

TEST(ConfigFile, MalformedTomlGivesLineAndColumn) {
  const Error e = error_of([] { parse_text("seed = 1\ndrag.speed = = 2\n"); });
  EXPECT_EQ(e.key(), "");
  EXPECT_EQ(e.source().rfind("t.toml:2:", 0), 0u) << e.what();
  EXPECT_NE(std::string(e.what()).find("malformed TOML"), std::string::npos);
  EXPECT_EQ(std::strchr(e.what(), '\n'), nullptr);
}

TEST(ConfigFile, BadValuesNameFileLineKeyValueAndWhatIsAllowed) {
  Error e = error_of([] { parse_text("seed = 1\n[drag]\nspeed = -1\n"); });
  EXPECT_EQ(e.key(), "drag.speed");
  EXPECT_STREQ(e.what(), "t.toml:3: drag.speed = -1: must be a real number > 0 (m/s)");

  e = error_of([] { parse_text("bed.grains = 2000.0\n"); });
  EXPECT_STREQ(e.what(), "t.toml:1: bed.grains = 2000.0: must be an integer >= 1");

  e = error_of([] { parse_text("intruder.shape = \"square\"\n"); });
  EXPECT_EQ(e.key(), "intruder.shape");
  EXPECT_NE(std::string(e.what()).find("\"square\": must be one of \"circle\""), std::string::npos);

  e = error_of([] { parse_text("drag.speed = 1979-05-27\n"); });  // a TOML date: no Value holds it
  EXPECT_STREQ(e.what(), "t.toml:1: drag.speed = 1979-05-27: must be a real number > 0 (m/s)");

  e = error_of([] { parse_text("bed.diameters = [0.1, \"x\"]\n"); });
  EXPECT_EQ(e.key(), "bed.diameters");

  e = error_of([] { parse_text("time.dt = inf\n"); });
  EXPECT_EQ(e.key(), "time.dt");
}

TEST(ConfigFile, UnknownKeysInTheFileNameTheLine) {
  Error e = error_of([] { parse_text("seed = 1\n\n[intruder]\nshap = \"circle\"\n"); });
  EXPECT_EQ(e.key(), "intruder.shap");
  EXPECT_STREQ(e.what(), "t.toml:4: intruder.shap: unknown key; did you mean intruder.shape?");
  // A table name used as a key, and a key used as a table.
  EXPECT_EQ(error_of([] { parse_text("drag = 1\n"); }).key(), "drag");
  EXPECT_EQ(error_of([] { parse_text("[seed]\nvalue = 1\n"); }).key(), "seed.value");
}

TEST(ConfigFile, TheFirstMistakeInTheFileIsTheOneReported) {
  // toml++ sorts keys; a.* would come first alphabetically.
  EXPECT_EQ(error_of([] { parse_text("time.dt = -1\nbed.grains = -1\n"); }).key(), "time.dt");
}

TEST(ConfigFile, MalformedSets) {
  Error e = error_of([] { parse_text("", {"drag.speed"}); });
  EXPECT_EQ(e.source(), "--set");
  EXPECT_EQ(e.key(), "drag.speed");
  EXPECT_NE(std::string(e.what()).find("expected key=value"), std::string::npos);

  EXPECT_THROW(parse_text("", {"=2"}), Error);

  e = error_of([] { parse_text("", {"drag.sped=2"}); });
  EXPECT_STREQ(e.what(), "--set: drag.sped: unknown key; did you mean drag.speed?");

  e = error_of([] { parse_text("", {"drag.speed=fast"}); });
  EXPECT_STREQ(e.what(), "--set: drag.speed = fast: must be a real number > 0 (m/s)");

  e = error_of([] { parse_text("", {"intruder.shape=square"}); });
  EXPECT_EQ(e.key(), "intruder.shape");
  EXPECT_NE(std::string(e.what()).find("--set: intruder.shape = \"square\": must be one of"), std::string::npos);

  // Only one value: no way to smuggle in a second key.
  EXPECT_EQ(error_of([] { parse_text("", {"seed=1\nbed.grains = 3"}); }).key(), "seed");
  EXPECT_EQ(error_of([] { parse_text("", {"drag.speed="}); }).key(), "drag.speed");
  EXPECT_EQ(error_of([] { parse_text("", {"bed.grains=2.5"}); }).key(), "bed.grains");
}

TEST(ConfigFile, AMissingFileIsAnError) {
  const Error e = error_of([] { load(schema(), data("no-such-file.toml")); });
  EXPECT_NE(std::string(e.what()).find("no-such-file.toml: cannot read file"), std::string::npos);
  EXPECT_THROW(load(schema(), data("")), Error);  // a directory
}

TEST(ConfigToml, CanonicalBytesOfTheDefaults) {
  // Top-level keys first (TOML would put them in the last table), then tables in schema order.
  EXPECT_EQ(defaults(schema()).to_toml(),
            "seed = 1\n"
            "\n[bed]\ngrains = 1000\nwidth = 1.0\ndiameters = [0.003, 0.0034]\n"
            "\n[intruder]\nshape = \"circle\"\ndepth = 0.05\n"
            "\n[drag]\nspeed = 1.0\ndistance = 0.5\n"
            "\n[time]\ndt = 1e-05\n"
            "\n[output]\ncompress = true\nlabel = \"run\"\n");
}

// A key declared after results were written prints only when set, so that the configs of those results print the
// bytes they were written with; either way the text reads back to the same config.
TEST(ConfigToml, AKeyDeclaredLaterPrintsOnlyAwayFromItsDefault) {
  Schema s;
  s.real("drag.speed", 1.0, "m/s", "V").real("drag.every", 0.0, "s", "added later").later();
  const Config at_default = defaults(s);
  EXPECT_EQ(at_default.to_toml(), "[drag]\nspeed = 1.0\n");
  EXPECT_EQ(parse(s, at_default.to_toml(), "t.toml"), at_default);
  const Config set = parse(s, "[drag]\nevery = 0.5\n", "t.toml");
  EXPECT_EQ(set.to_toml(), "[drag]\nspeed = 1.0\nevery = 0.5\n");
  EXPECT_EQ(parse(s, set.to_toml(), "t.toml"), set);
}

// Once such a key's default changes, the configs written before still mean the value they were made with: a stored
// config without the key reads at that value (parse_stored), a user's file without it at today's default (parse),
// and the canonical text names the key at every value, so a config written now reads the same either way and the
// older ones, read and printed again, name the old value (how a sweep recognises what they were computed with).
TEST(ConfigToml, AKeyWhoseDefaultChangedReadsOldConfigsAtTheValueTheyWereMadeWith) {
  Schema s;
  s.real("drag.speed", 1.0, "m/s", "V").real("drag.every", 0.5, "s", "default changed").later(0.0);
  const std::string old_text = "[drag]\nspeed = 1.0\n";  // written when drag.every was 0 by default
  EXPECT_EQ(parse_stored(s, old_text, "stored").real("drag.every"), 0.0);
  EXPECT_EQ(parse(s, old_text, "user.toml").real("drag.every"), 0.5);
  EXPECT_EQ(defaults(s).to_toml(), "[drag]\nspeed = 1.0\nevery = 0.5\n");
  const Config old = parse_stored(s, old_text, "stored");
  EXPECT_EQ(old.to_toml(), "[drag]\nspeed = 1.0\nevery = 0.0\n");
  EXPECT_EQ(parse(s, old.to_toml(), "user.toml"), old);
  EXPECT_EQ(parse_stored(s, defaults(s).to_toml(), "stored"), defaults(s));
  EXPECT_EQ(parse(s, defaults(s).to_toml(), "user.toml"), defaults(s));
  EXPECT_THROW(Schema().real("a.b", 1.0, "", "x", Range::above(0)).later(-1.0), Error);  // absent must be valid
}

TEST(ConfigToml, EqualConfigsPrintIdenticalBytesWhateverTheFileLooksLike) {
  const Config a = parse_text("seed = 3\n[drag]\nspeed = 2\n\n[bed]\ngrains = 5   # comment\nwidth = 2.0e0\n");
  const Config b = parse_text("bed = { width = 2, grains = 5 }\n\"drag.speed\" = 2.000\nseed = 3\n");
  ASSERT_EQ(a, b);
  EXPECT_EQ(a.to_toml(), b.to_toml());
  EXPECT_NE(a.to_toml(), defaults(schema()).to_toml());
}

TEST(ConfigToml, ReadsBackToAnEqualConfigBitForBit) {
  Config c = defaults(schema());
  c.set("bed.width", 123456789.123456789, "t");
  c.set("intruder.depth", 5e-324, "t");  // the smallest subnormal
  c.set("drag.distance", 1.7976931348623157e308, "t");
  c.set("drag.speed", 0.1 + 0.2, "t");
  c.set("time.dt", 1e-4 / 3.0, "t");
  c.set("bed.diameters", std::vector<double>{0.1, 2.0 / 3.0, 1e-20}, "t");
  c.set("output.label", std::string("quote \" backslash \\ tab \t newline \n unicode \u00e9"), "t");
  c.set("seed", std::int64_t{9007199254740993}, "t");  // 2^53 + 1: not a double
  const Config back = parse_text(c.to_toml());
  EXPECT_EQ(back, c);
  EXPECT_EQ(back.real("drag.speed"), 0.1 + 0.2);
  EXPECT_EQ(back.integer("seed"), 9007199254740993);
  EXPECT_EQ(back.to_toml(), c.to_toml());
}

}  // namespace
}  // namespace gd::cfg
