// The schema: declared defaults, the type rules (an integer is a real, a real is not an integer), ranges,
// choices, suggestions for unknown keys, canonical value text, and the Markdown documentation.
#include <cmath>
#include <limits>
#include <stdexcept>

#include "config/config.hpp"
#include "config/schema_doc.hpp"
#include "tests/test_config_support.hpp"

namespace gd::cfg {
namespace {

using test::error_of;
using test::schema;

TEST(ConfigSchema, DefaultsAreTheDeclaredValues) {
  const Config c = defaults(schema());
  EXPECT_EQ(c.integer("bed.grains"), 1000);
  EXPECT_EQ(c.real("bed.width"), 1.0);
  EXPECT_EQ(c.reals("bed.diameters"), (std::vector<double>{0.003, 0.0034}));
  EXPECT_EQ(c.text("intruder.shape"), "circle");
  EXPECT_EQ(c.real("time.dt"), 1e-5);
  EXPECT_TRUE(c.boolean("output.compress"));
  EXPECT_EQ(c.text("output.label"), "run");
  EXPECT_EQ(c.integer("seed"), 1);
  EXPECT_EQ(c, defaults(schema()));
}

TEST(ConfigSchema, ReadingTheWrongTypeOrAnUndeclaredKeyIsABug) {
  const Config c = defaults(schema());
  EXPECT_THROW(c.integer("drag.speed"), std::logic_error);
  EXPECT_THROW(c.real("bed.grains"), std::logic_error);
  EXPECT_THROW(c.real("drag.sped"), std::out_of_range);
}

TEST(ConfigSchema, AnIntegerIsAcceptedForARealKey) {
  Config c = defaults(schema());
  c.set("drag.speed", std::int64_t{2}, "test");
  EXPECT_EQ(c.real("drag.speed"), 2.0);
  EXPECT_TRUE(std::holds_alternative<double>(c.value("drag.speed")));
}

TEST(ConfigSchema, ARealIsRefusedForAnIntegerKey) {
  Config c = defaults(schema());
  const Error e = error_of([&] { c.set("bed.grains", 2000.0, "test"); });
  EXPECT_EQ(e.key(), "bed.grains");
  EXPECT_STREQ(e.what(), "test: bed.grains = 2000.0: must be an integer >= 1");
  EXPECT_EQ(c.integer("bed.grains"), 1000);  // a refused value changes nothing
}

TEST(ConfigSchema, BoundsAreExclusiveOrInclusiveAsDeclared) {
  Config c = defaults(schema());
  EXPECT_STREQ(error_of([&] { c.set("drag.speed", -1.0, "default.toml"); }).what(),
               "default.toml: drag.speed = -1.0: must be a real number > 0 (m/s)");
  EXPECT_THROW(c.set("drag.speed", 0.0, "t"), Error);
  c.set("intruder.depth", 0.0, "t");  // >= 0
  c.set("time.dt", 1e-3, "t");        // (0, 1e-3]
  EXPECT_EQ(c.real("time.dt"), 1e-3);
  EXPECT_STREQ(error_of([&] { c.set("time.dt", 2e-3, "t"); }).what(),
               "t: time.dt = 0.002: must be a real number in (0, 0.001] (s)");
  EXPECT_THROW(c.set("bed.grains", std::int64_t{0}, "t"), Error);
}

TEST(ConfigSchema, NonFiniteRealsAreRefused) {
  Config c = defaults(schema());
  EXPECT_THROW(c.set("bed.width", std::numeric_limits<double>::infinity(), "t"), Error);
  EXPECT_THROW(c.set("bed.width", std::nan(""), "t"), Error);
  EXPECT_THROW(c.set("bed.diameters", std::vector<double>{0.003, std::nan("")}, "t"), Error);
}

TEST(ConfigSchema, EachElementOfAnArrayIsInRange) {
  Config c = defaults(schema());
  const Error e = error_of([&] { c.set("bed.diameters", std::vector<double>{0.003, -0.001}, "t"); });
  EXPECT_EQ(e.key(), "bed.diameters");
  EXPECT_STREQ(e.what(), "t: bed.diameters = [0.003, -0.001]: must be an array of real numbers, each > 0 (m)");
  c.set("bed.diameters", std::vector<double>{}, "t");
  EXPECT_TRUE(c.reals("bed.diameters").empty());
}

TEST(ConfigSchema, AChoiceMustBeOneOfTheChoices) {
  Config c = defaults(schema());
  c.set("intruder.shape", std::string("inverted-half-circle"), "t");
  EXPECT_EQ(c.text("intruder.shape"), "inverted-half-circle");
  const Error e = error_of([&] { c.set("intruder.shape", std::string("square"), "t"); });
  EXPECT_EQ(e.key(), "intruder.shape");
  EXPECT_STREQ(e.what(),
               "t: intruder.shape = \"square\": must be one of \"circle\", \"half-circle\", \"inverted-half-circle\"");
}

TEST(ConfigSchema, WrongTypesAreRefused) {
  Config c = defaults(schema());
  EXPECT_THROW(c.set("output.compress", std::int64_t{1}, "t"), Error);
  EXPECT_THROW(c.set("output.label", 3.0, "t"), Error);
  EXPECT_THROW(c.set("drag.speed", std::string("fast"), "t"), Error);
  EXPECT_THROW(c.set("bed.diameters", 0.003, "t"), Error);
  EXPECT_THROW(c.set("drag.speed", std::vector<double>{1.0}, "t"), Error);
}

TEST(ConfigSchema, NegativeZeroIsStoredAsZeroSoEqualConfigsPrintEqualBytes) {
  Config a = defaults(schema()), b = defaults(schema());
  a.set("intruder.depth", -0.0, "t");
  b.set("intruder.depth", 0.0, "t");
  EXPECT_FALSE(std::signbit(a.real("intruder.depth")));
  EXPECT_EQ(a.to_toml(), b.to_toml());
}

TEST(ConfigSchema, UnknownKeysSuggestTheNearestKey) {
  Config c = defaults(schema());
  const Error typo = error_of([&] { c.set("drag.sped", 1.0, "--set"); });
  EXPECT_EQ(typo.key(), "drag.sped");
  EXPECT_STREQ(typo.what(), "--set: drag.sped: unknown key; did you mean drag.speed?");
  // The right name in the wrong table, or without its table.
  EXPECT_NE(std::string(error_of([&] { c.set("speed", 1.0, "t"); }).what()).find("did you mean drag.speed?"),
            std::string::npos);
  EXPECT_NE(std::string(error_of([&] { c.set("bed.depth", 1.0, "t"); }).what()).find("did you mean intruder.depth?"),
            std::string::npos);
  EXPECT_STREQ(error_of([&] { c.set("colour", 1.0, "t"); }).what(), "t: colour: unknown key");
}

TEST(ConfigSchema, BadDeclarationsAreRefused) {
  EXPECT_THROW(Schema().real("drag speed", 1.0, "m/s", ""), std::invalid_argument);
  EXPECT_THROW(Schema().real("drag.", 1.0, "m/s", ""), std::invalid_argument);
  EXPECT_THROW(Schema().real("a.b", 1.0, "", "").integer("a.b", 1, ""), std::invalid_argument);
  EXPECT_THROW(Schema().real("a.b", 1.0, "", "").integer("a", 1, ""), std::invalid_argument);  // key and table
  EXPECT_THROW(Schema().real("a.b", 1.0, "", "").integer("a.b.c", 1, ""), std::invalid_argument);
  EXPECT_THROW(Schema().real("a", -1.0, "", "", Range::above(0)), std::invalid_argument);
  EXPECT_THROW(Schema().choice("a", "x", {"y", "z"}, ""), std::invalid_argument);
  EXPECT_THROW(Schema().real("a", 1.0, "", "", Range::between(2, 0)), std::invalid_argument);
  EXPECT_NO_THROW(Schema().real("a.b", 1.0, "", "").real("a.bc", 1.0, "", "").real("ab.c", 1.0, "", ""));
}

TEST(ConfigValue, CanonicalText) {
  EXPECT_EQ(to_toml(2.0), "2.0");
  EXPECT_EQ(to_toml(0.1), "0.1");
  EXPECT_EQ(to_toml(-2.5e-7), "-2.5e-07");
  EXPECT_EQ(to_toml(1e300), "1e+300");
  EXPECT_EQ(to_toml(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(to_toml(std::int64_t{-7}), "-7");
  EXPECT_EQ(to_toml(false), "false");
  EXPECT_EQ(to_toml(std::string("a\"b\\c\n")), "\"a\\\"b\\\\c\\u000A\"");
  EXPECT_EQ(to_toml(std::vector<double>{}), "[]");
  EXPECT_EQ(to_toml(std::vector<double>{1.0, 0.25}), "[1.0, 0.25]");
}

TEST(ConfigSchema, MarkdownHasOneRowPerKeyInSchemaOrder) {
  const std::string md = schema_markdown(schema());
  EXPECT_EQ(md.substr(0, md.find('\n')), "| Key | Type | Default | Units | Allowed | Description |");
  EXPECT_NE(md.find("| `drag.speed` | real | `1.0` | m/s | > 0 | Drag speed |\n"), std::string::npos);
  EXPECT_NE(md.find("| `intruder.shape` | choice | `\"circle\"` |  | `circle`, `half-circle`, "
                    "`inverted-half-circle` | Outline of the intruder |\n"),
            std::string::npos);
  EXPECT_NE(md.find("| `bed.diameters` | array of reals | `[0.003, 0.0034]` | m | each > 0 | Grain diameters |\n"),
            std::string::npos);
  EXPECT_NE(md.find("| `time.dt` | real | `1e-05` | s | in (0, 0.001] | Time step |\n"), std::string::npos);
  EXPECT_LT(md.find("`bed.grains`"), md.find("`drag.speed`"));
  EXPECT_LT(md.find("`output.label`"), md.find("`seed`"));
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 2 + 11);
}

}  // namespace
}  // namespace gd::cfg
