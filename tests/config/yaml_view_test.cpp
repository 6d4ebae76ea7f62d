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
