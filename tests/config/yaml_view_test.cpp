#include <gtest/gtest.h>

#include "arclmi/config/yaml_view.hpp"

using arclmi::config::ConfigError;
using arclmi::config::Range;
using arclmi::config::YamlView;

namespace {

// Runs `f` and returns the ConfigError it throws (fails the test if it does not throw one).
template <class F>
ConfigError CatchConfigError(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return ConfigError("", 0, 0, "", "");
}

}  // namespace

TEST(YamlView, MalformedYamlNamesLineAndColumn) {
  const ConfigError e = CatchConfigError(
      [] { (void)YamlView::LoadString("alpha: 1\nbeta: [1, 2\n", "bad.yaml"); });
  EXPECT_EQ(e.file(), "bad.yaml");
  EXPECT_GE(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos) << e.what();
}

TEST(YamlView, EmptyFileIsAnError) {
  const ConfigError e = CatchConfigError([] { (void)YamlView::LoadString("", "empty.yaml"); });
  EXPECT_NE(e.message().find("empty"), std::string::npos);
  const ConfigError c = CatchConfigError([] { (void)YamlView::LoadString("# only a comment\n", "c.yaml"); });
  EXPECT_NE(c.message().find("empty"), std::string::npos);
}

TEST(YamlView, OutOfRangeValueNamesKeyValueRangeAndUnit) {
  const YamlView root = YamlView::LoadString("sim:\n  duration_s: -3\n", "m.yaml");
  const ConfigError e = CatchConfigError(
      [&] { (void)root.Child("sim").Double("duration_s", Range::Positive("s")); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 15);
  EXPECT_EQ(e.key_path(), "sim.duration_s");
  const std::string what = e.what();
  EXPECT_NE(what.find("m.yaml:2:15: sim.duration_s:"), std::string::npos) << what;
  EXPECT_NE(what.find("-3"), std::string::npos) << what;
  EXPECT_NE(what.find("value > 0 [s]"), std::string::npos) << what;
}

TEST(YamlView, WrongTypeSaysWhatWasFound) {
  const YamlView root = YamlView::LoadString("alpha: ten\nlist: [1, 2]\n", "t.yaml");
  const ConfigError e = CatchConfigError([&] { (void)root.Double("alpha"); });
  EXPECT_NE(e.message().find("found 'ten'"), std::string::npos) << e.what();
  const ConfigError l = CatchConfigError([&] { (void)root.Double("list"); });
  EXPECT_NE(l.message().find("found a list of 2 items"), std::string::npos) << l.what();
}

TEST(YamlView, UnknownKeySuggestsTheNearestOne) {
  const YamlView root = YamlView::LoadString("alpah: 1\n", "k.yaml");
  const ConfigError e = CatchConfigError([&] { root.CheckKeys({"alpha", "A0", "B0", "uncertain"}); });
  EXPECT_EQ(e.line(), 1);
  EXPECT_NE(e.message().find("did you mean 'alpha'"), std::string::npos) << e.what();
  const YamlView far = YamlView::LoadString("zzzzzz: 1\n", "k.yaml");
  const ConfigError f = CatchConfigError([&] { far.CheckKeys({"alpha", "A0"}); });
  EXPECT_EQ(f.message().find("did you mean"), std::string::npos) << "no suggestion for a distant word";
}

TEST(YamlView, MissingKeyIsNamed) {
  const YamlView root = YamlView::LoadString("a: 1\n", "k.yaml");
  const ConfigError e = CatchConfigError([&] { (void)root.Child("alpha"); });
  EXPECT_EQ(e.key_path(), "alpha");
  EXPECT_NE(e.message().find("missing required key 'alpha'"), std::string::npos);
}

TEST(YamlView, MatrixRowsMustHaveEqualLength) {
  const YamlView ok = YamlView::LoadString("A: [[0, 1], [2, 3]]\n", "m.yaml");
  const Eigen::MatrixXd a = ok.Child("A").AsMatrix();
  ASSERT_EQ(a.rows(), 2);
  ASSERT_EQ(a.cols(), 2);
  EXPECT_EQ(a(1, 0), 2.0);
  const YamlView bad = YamlView::LoadString("A: [[0, 1], [2]]\n", "m.yaml");
  const ConfigError e = CatchConfigError([&] { (void)bad.Child("A").AsMatrix(); });
  EXPECT_EQ(e.key_path(), "A[1]");
}

TEST(YamlView, NonFiniteNumbersAreRejected) {
  const YamlView root = YamlView::LoadString("x: .nan\ny: .inf\nz: nan\n", "n.yaml");
  EXPECT_THROW((void)root.Double("x"), ConfigError);
  EXPECT_THROW((void)root.Double("y"), ConfigError);
  EXPECT_THROW((void)root.Double("z"), ConfigError);
}

TEST(YamlView, EnumListsTheChoices) {
  const YamlView root = YamlView::LoadString("type: arc-lmj\n", "e.yaml");
  const ConfigError e = CatchConfigError(
      [&] { (void)root.Child("type").AsEnum({"arc-lmi", "direct-adaptive", "drc"}); });
  EXPECT_NE(e.message().find("did you mean 'arc-lmi'"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("direct-adaptive"), std::string::npos);
}

TEST(YamlView, IntegersAndBooleans) {
  const YamlView root = YamlView::LoadString("seed: 42\nfrac: 4.5\nflag: yes\n", "i.yaml");
  EXPECT_EQ(root.Child("seed").AsInt(0, 100), 42);
  EXPECT_THROW((void)root.Child("frac").AsInt(0, 100), ConfigError);
  EXPECT_THROW((void)root.Child("seed").AsInt(0, 10), ConfigError);
  EXPECT_TRUE(root.Bool("flag", false));
  EXPECT_FALSE(root.Bool("absent", false));
}

// Finding 12: yaml-cpp keeps the first of two equal keys and reads only the first document, so
// `payload: {mass_kg: 0.5, mass_kg: 10}` flew 0.5 kg and a second document was ignored.
TEST(YamlView, ADuplicateKeyIsAnErrorAtTheSecondOne) {
  const ConfigError e = CatchConfigError([] {
    (void)YamlView::LoadString("name: x\npayload: {mass_kg: 0.5, mass_kg: 10}\n", "m.yaml");
  });
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 25);
  EXPECT_NE(std::string(e.what()).find("duplicate key 'mass_kg'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("first at line 2, column 11"), std::string::npos)
      << e.what();
  // Block style, at the top level and in a list item; equal keys in different mappings are fine.
  const ConfigError top =
      CatchConfigError([] { (void)YamlView::LoadString("a: 1\nb: 2\na: 3\n", "m.yaml"); });
  EXPECT_EQ(top.line(), 3);
  const ConfigError item = CatchConfigError([] {
    (void)YamlView::LoadString("w:\n  - {n_m: 1, e_m: 2}\n  - {n_m: 1, n_m: 2}\n", "m.yaml");
  });
  EXPECT_EQ(item.line(), 3);
  EXPECT_NO_THROW((void)YamlView::LoadString("a: {x: 1}\nb: {x: 1}\nc: [x, x]\n", "m.yaml"));
}

TEST(YamlView, ASecondDocumentIsAnError) {
  const ConfigError e =
      CatchConfigError([] { (void)YamlView::LoadString("a: 1\n---\na: 2\n", "m.yaml"); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_GE(e.column(), 1);
  EXPECT_NE(std::string(e.what()).find("second YAML document"), std::string::npos) << e.what();
  EXPECT_NO_THROW((void)YamlView::LoadString("---\na: 1\n...\n", "m.yaml"));  // one document
}

// The check walks the parser's events: an alias is one event, never expanded, so a "billion
// laughs" file costs what its text costs.
TEST(YamlView, TheDuplicateCheckDoesNotExpandAliases) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 30; ++i) {
    std::string name = "a", prev = "*a";
    name += std::to_string(i);
    prev += std::to_string(i - 1);
    text += name;
    text += ": &";
    text += name;
    text += " [";
    for (int k = 0; k < 10; ++k) {
      if (k > 0) text += ", ";
      text += prev;
    }
    text += "]\n";
  }
  EXPECT_NO_THROW((void)YamlView::LoadString(text, "bomb.yaml"));  // 10^30 leaves if expanded
}
