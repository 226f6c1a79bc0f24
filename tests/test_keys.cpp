// The keys of a replica (replica/keys.cpp): each fills a member of ReplicaSpec of its own, the defaults are the
// paper's scene, and config/default.toml states every key, in the schema's order, at the schema's default.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "config/load.hpp"
#include "config/sweep_file.hpp"
#include "config/toml_input.hpp"
#include "replica/key_names.hpp"
#include "tests/replica_support.hpp"

namespace gd::test {

using namespace gd::replica;  // the replica this file reads, writes or runs
namespace {

// A valid value of the key other than its default.
cfg::Value another_value(const cfg::KeySpec& k) {
  switch (k.type) {
    case cfg::Type::Real: {
      const double d = std::get<double>(k.def), up = d == 0 ? 1.0 : 2 * d;
      return k.range.contains(up) ? up : 0.5 * d;
    }
    case cfg::Type::Integer:
      return std::get<std::int64_t>(k.def) + 1;
    case cfg::Type::Boolean:
      return !std::get<bool>(k.def);
    case cfg::Type::Choice:
      return k.choices[0] == std::get<std::string>(k.def) ? k.choices[1] : k.choices[0];
    case cfg::Type::Text:
      return std::get<std::string>(k.def) + "x";
    case cfg::Type::Reals:
      return std::vector<double>{0.5};
  }
  return {};
}

TEST(Keys, EachKeyFillsAMemberOfItsOwn) {
  const cfg::Schema& schema = replica_schema();
  const cfg::Config defaults = cfg::defaults(schema);
  const ReplicaSpec base = spec_of(defaults);
  std::vector<ReplicaSpec> changed;
  for (const cfg::KeySpec& k : schema.keys()) {
    cfg::Config c = defaults;
    c.set(k.key, another_value(k), "test");
    changed.push_back(spec_of(c));
    EXPECT_FALSE(changed.back() == base) << k.key << " fills no member";
  }
  for (std::size_t i = 0; i < changed.size(); ++i)
    for (std::size_t j = i + 1; j < changed.size(); ++j)
      EXPECT_FALSE(changed[i] == changed[j]) << schema.keys()[i].key << " and " << schema.keys()[j].key
                                             << " fill the same member";
}

// The scene of the paper (Potiguar & Ding, "Simulation design"), value by value, each in the member it belongs to.
TEST(Keys, TheDefaultsAreThePapersScene) {
  const ReplicaSpec& s = default_spec();
  EXPECT_EQ(s.bed.grains, 31276u);
  EXPECT_EQ(s.bed.width, 1.0);
  EXPECT_EQ(s.bed.d_small, 0.30e-2);
  EXPECT_EQ(s.bed.m_small, 34.9e-6);
  EXPECT_EQ(s.bed.d_large, 0.34e-2);
  EXPECT_EQ(s.bed.m_large, 50.8e-6);
  EXPECT_EQ(s.bed.fraction_large, 0.5);
  EXPECT_EQ(s.system.box.width, s.bed.width);
  EXPECT_EQ(s.system.law.kappa, 1.04e5);
  EXPECT_EQ(s.system.law.sigma, 7.28e-2);
  EXPECT_EQ(s.system.law.mu_pp, 0.10);
  EXPECT_EQ(s.system.law.mu_pi, 0.27);
  EXPECT_EQ(s.system.g, 9.81);
  EXPECT_EQ(s.shape, Shape::Circle);
  EXPECT_EQ(s.intruder_diameter, 0.0254);
  EXPECT_EQ(s.depth, 0.075);
  EXPECT_EQ(s.drag.speed, 1.03);
}

// The names that sweep/ uses for a table's columns are the keys declared for these members.
TEST(Keys, TheNamesUsedOutsideTheDeclarationsAreTheKeysOfTheirMembers) {
  cfg::Config c = cfg::defaults(replica_schema());
  c.set(key::seed, std::int64_t{7}, "test");
  c.set(key::shape, std::string("half-circle"), "test");
  c.set(key::speed, 0.5, "test");
  c.set(key::depth, 0.125, "test");
  const ReplicaSpec s = spec_of(c);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.shape, Shape::HalfCircle);
  EXPECT_EQ(s.drag.speed, 0.5);
  EXPECT_EQ(s.depth, 0.125);
}

TEST(Keys, DefaultTomlStatesEveryKeyInTheSchemasOrderAtItsDefault) {
  const std::string name = "config/default.toml";
  const cfg::Schema& schema = replica_schema();
  const toml::table document = cfg::detail::parse_document(cfg::read_text(source_path(name)), name);
  const auto entries = cfg::detail::flatten(document, name);  // pointing into document
  std::vector<std::string> stated, declared;
  for (const auto& e : entries) stated.push_back(e.key);
  for (const cfg::KeySpec& k : schema.keys()) declared.push_back(k.key);
  for (const std::string& k : declared)
    if (std::find(stated.begin(), stated.end(), k) == stated.end()) ADD_FAILURE() << name << " does not state " << k;
  for (const std::string& k : stated)
    if (!schema.find(k)) ADD_FAILURE() << name << " states " << k << ", which is not a key";
  EXPECT_EQ(stated, declared) << name << " must list every key of `graindrag keys`, once, in its order";
  for (const auto& e : entries) {
    const cfg::KeySpec* spec = schema.find(e.key);
    if (!spec) continue;
    const cfg::Value value = cfg::detail::read_value(*spec, *e.node, e.source);
    EXPECT_TRUE(value == spec->def) << e.source << ": " << e.key << " = " << cfg::to_toml(value)
                                    << ", but its default is " << cfg::to_toml(spec->def);
  }
}

}  // namespace
}  // namespace gd::test

namespace gd::test {
namespace {

// The paper's model in a spec: its step for the drag too, no drag slip cap of its own, every grain awake, every bed
// settled around its own intruder.
void expect_fidelity(const ReplicaSpec& s, const std::string& what) {
  EXPECT_EQ(s.system.dt, 1.749e-5) << what;  // 1e-3 sqrt(d1 / g), d1 = 3 mm
  EXPECT_EQ(s.drag_dt(), s.system.dt) << what;
  EXPECT_EQ(s.drag.cap_time, 0.0) << what;
  EXPECT_EQ(s.drag.precision, Precision::Double) << what;
  EXPECT_FALSE(s.system.sleep.enabled) << what;
  EXPECT_FALSE(s.shared_bed) << what;
}

// config/fidelity.toml is the paper's model (values from the paper, docs/model.md): its step, its drag, its contact
// law, every grain awake; and the defaults are that model with the one shortcut the accuracy campaign accepted, the
// drag's pairs in float (docs/accuracy.md, "The ninth session"; tests/check_default_setting.py checks the files).
TEST(Keys, FidelityTomlIsThePapersModel) {
  const ReplicaSpec fidelity = spec_of(cfg::load(replica_schema(), source_path("config/fidelity.toml")));
  expect_fidelity(fidelity, "config/fidelity.toml");
  EXPECT_EQ(fidelity.drag.distance, 0.81);  // 270 d1: the default scene's
  EXPECT_EQ(fidelity.system.law.kappa, 1.04e5);
  EXPECT_EQ(fidelity.system.law.sigma, 7.28e-2);
  EXPECT_EQ(fidelity.system.law.mu_pp, 0.10);
  EXPECT_EQ(fidelity.system.law.mu_pi, 0.27);
  EXPECT_EQ(fidelity.bed.grains, 31276u);
  EXPECT_EQ(fidelity.bed.width, 1.0);
  EXPECT_EQ(fidelity.bed.d_small, 3.0e-3);
  EXPECT_EQ(fidelity.bed.d_large, 3.4e-3);
  EXPECT_EQ(fidelity.intruder_diameter, 0.0254);
  ReplicaSpec with_float = fidelity;
  with_float.drag.precision = Precision::Float;
  EXPECT_TRUE(with_float == default_spec()) << "the defaults changed: say so here and in docs/accuracy.md";
}

// Every sweep preset has a fidelity variant (config/sweep-NAME-fidelity.toml) whose replicas are the preset's at the
// paper's model: the same scenes, speeds, depths, shapes and seeds, nothing else changed but the shortcut.
TEST(Keys, EverySweepPresetHasAFidelityVariantAtThePapersModel) {
  const auto dir = source_path("config");
  int presets = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with("sweep-") || !name.ends_with(".toml") || name.ends_with("-fidelity.toml")) continue;
    ++presets;
    const auto variant = dir / (name.substr(0, name.size() - 5) + "-fidelity.toml");
    ASSERT_TRUE(std::filesystem::exists(variant)) << name << " has no fidelity variant " << variant;
    const cfg::Sweep preset = cfg::load_sweep(replica_schema(), entry.path());
    const cfg::Sweep fidelity = cfg::load_sweep(replica_schema(), variant);
    ASSERT_EQ(fidelity.size(), preset.size()) << variant;
    for (std::size_t i = 0; i < preset.size(); ++i) {
      const ReplicaSpec p = spec_of(preset.config(i)), f = spec_of(fidelity.config(i));
      expect_fidelity(f, variant.filename().string() + " replica " + std::to_string(i));
      if (::testing::Test::HasFailure()) return;
      ReplicaSpec shortcut = f;  // the fidelity replica with the preset's drag step and slip cap is the preset's
      shortcut.drag.dt_factor = p.drag.dt_factor;
      shortcut.drag.cap_time = p.drag.cap_time;
      shortcut.drag.precision = p.drag.precision;
      ASSERT_TRUE(shortcut == p) << name << " replica " << i << " differs from its fidelity twin beyond the shortcut";
    }
  }
  EXPECT_GE(presets, 4);
}

}  // namespace
}  // namespace gd::test
