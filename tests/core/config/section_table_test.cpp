#include "core/config/section_table.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <variant>

#include "core/config/config_error.hpp"
#include "core/config/schema.hpp"

namespace evocpg::config {
namespace {

enum class Shape { round, square };

struct Inner {
  double depth = 0.25;
};

struct Section {
  double width = 1.5;
  int count = 3;
  bool enabled = true;
  std::string label = "plain";
  Shape shape = Shape::square;
  std::optional<double> band;
  Inner inner;
  double wired_default = 0.0;  // the config's default is 2 (config_default below)
};

SectionTable<Section> table() {
  using namespace declare;
  SectionTable<Section> t;
  t.real(
       "s.width", [](auto& s) -> auto& { return s.width; }, above(0), {}, "m", "Width.")
      .integer(
          "s.count", [](auto& s) -> auto& { return s.count; }, at_least(0), at_most(9), "Count.")
      .boolean(
          "s.enabled", [](auto& s) -> auto& { return s.enabled; }, "Enabled.")
      .text(
          "s.label", [](auto& s) -> auto& { return s.label; }, "Label.")
      .presentation()
      .choice<Shape>(
          "s.shape", [](auto& s) -> auto& { return s.shape; },
          {{"round", Shape::round}, {"square", Shape::square}}, "Shape.")
      .nullable_real(
          "s.band", [](auto& s) -> auto& { return s.band; }, at_least(0), {}, "",
          "Band; null: none.")
      .real(
          "s.inner.depth", [](auto& s) -> auto& { return s.inner.depth; }, {}, {}, "m", "Depth.")
      .added_later()
      .real(
          "s.wired", [](auto& s) -> auto& { return s.wired_default; }, {}, {}, "", "Wired.")
      .config_default(2.0, "the struct's zero is what the engine does unconfigured");
  return t;
}

TEST(SectionTable, TheStructsInitialisersAreTheKeysDefaults) {
  const Schema schema(table().keys());
  ASSERT_EQ(schema.fields().size(), 8u);
  EXPECT_EQ(std::get<double>(schema.find("s.width")->default_value), 1.5);
  EXPECT_EQ(schema.find("s.width")->unit, "m");
  EXPECT_EQ(std::get<std::int64_t>(schema.find("s.count")->default_value), 3);
  EXPECT_EQ(std::get<bool>(schema.find("s.enabled")->default_value), true);
  EXPECT_EQ(std::get<std::string>(schema.find("s.label")->default_value), "plain");
  EXPECT_FALSE(schema.find("s.label")->affects_results);
  EXPECT_TRUE(schema.find("s.width")->affects_results);
  EXPECT_EQ(std::get<std::string>(schema.find("s.shape")->default_value), "square");
  EXPECT_EQ(schema.find("s.shape")->choices, (std::vector<std::string>{"round", "square"}));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(schema.find("s.band")->default_value));
  EXPECT_EQ(std::get<double>(schema.find("s.inner.depth")->default_value), 0.25);
  EXPECT_FALSE(schema.find("s.inner.depth")->hashed_at_default);
  EXPECT_EQ(std::get<double>(schema.find("s.wired")->default_value), 2.0);
}

TEST(SectionTable, DecodesEveryMemberFromTheConfig) {
  const SectionTable<Section> t = table();
  const Schema schema(t.keys());
  const Config config = Config::parse(
      "s:\n  width: 2.5\n  count: 7\n  enabled: false\n  label: bold\n  shape: round\n"
      "  band: 0.125\n  inner:\n    depth: -1.0\n",
      "section.yaml", {}, schema);
  const Section s = t.decode(config);
  EXPECT_EQ(s.width, 2.5);
  EXPECT_EQ(s.count, 7);
  EXPECT_FALSE(s.enabled);
  EXPECT_EQ(s.label, "bold");
  EXPECT_EQ(s.shape, Shape::round);
  EXPECT_EQ(s.band, 0.125);
  EXPECT_EQ(s.inner.depth, -1.0);
  EXPECT_EQ(s.wired_default, 2.0);  // the config's default, not the struct's

  const Section defaults = t.decode(Config::defaults(schema));
  EXPECT_EQ(defaults.width, 1.5);
  EXPECT_EQ(defaults.shape, Shape::square);
  EXPECT_FALSE(defaults.band.has_value());
}

TEST(SectionTable, TheRealKeysAreTheParameterSetters) {
  const SectionTable<Section> t = table();
  Section s;
  const auto depth = t.setter("s.inner.depth");
  ASSERT_TRUE(depth);
  depth(s, 4.0);
  EXPECT_EQ(s.inner.depth, 4.0);
  const auto band = t.setter("s.band");
  ASSERT_TRUE(band);
  band(s, 0.5);
  EXPECT_EQ(s.band, 0.5);
  EXPECT_FALSE(t.setter("s.count"));  // an integer is not optimised
  EXPECT_FALSE(t.setter("s.nothing"));
}

TEST(SectionTable, ADeclarationThatCannotHoldIsRefused) {
  struct Named {
    Shape shape = Shape::round;
    std::optional<double> band = 1.0;
  };
  SectionTable<Named> t;
  EXPECT_THROW(t.choice<Shape>(
                   "n.shape", [](auto& s) -> auto& { return s.shape; }, {{"square", Shape::square}},
                   "The default has no name."),
               std::logic_error);
  EXPECT_THROW(t.nullable_real(
                   "n.band", [](auto& s) -> auto& { return s.band; }, {}, {}, "",
                   "Defaults to 1, not null."),
               std::logic_error);
  SectionTable<Section> u;
  u.real(
      "s.width", [](auto& s) -> auto& { return s.width; }, {}, {}, "", "Width.");
  EXPECT_THROW(u.config_default(1.0, ""), std::logic_error);
  EXPECT_THROW(u.config_default(true, "a flag is no width"), std::logic_error);
}

}  // namespace
}  // namespace evocpg::config
