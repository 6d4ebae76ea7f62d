// Polytope files (include/arclmi/config/polytope_file.hpp): what is read, and errors that
// point at the offending key with file:line:column.
#include <string>

#include <gtest/gtest.h>

#include "arclmi/config/polytope_file.hpp"

namespace arclmi::config {
namespace {

PolytopeFile Read(const std::string& text) {
  return ReadPolytope(YamlView::LoadString(text, "test.yaml"));
}

// Expects a ConfigError at line:column naming `key_path`, whose message contains `needle`.
void ExpectError(const std::string& text, int line, int column, const std::string& key_path,
                 const std::string& needle) {
  try {
    (void)Read(text);
    ADD_FAILURE() << "no error; expected one at " << line << ":" << column;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_EQ(e.key_path(), key_path) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(
                  "test.yaml:" + std::to_string(line) + ":" + std::to_string(column) + ": ", 0),
              0U)
        << e.what();
  }
}

const char* const kManipulator = R"(name: manipulator
alpha: 10.0
A0: [[0, 1], [0, 0]]
B0: [[0], [1]]
uncertain:
  - dA: [[0, 0], [1, 0]]
    dB: [[0], [0]]
    min: -1.0
    max: 1.0
)";

TEST(PolytopeFile, ReadsTheManipulator) {
  const PolytopeFile f = Read(kManipulator);
  EXPECT_EQ(f.name, "manipulator");
  EXPECT_DOUBLE_EQ(f.options.alpha, 10.0);
  ASSERT_EQ(f.system.n(), 2);
  ASSERT_EQ(f.system.m(), 1);
  EXPECT_DOUBLE_EQ(f.system.A0(0, 1), 1.0);
  EXPECT_DOUBLE_EQ(f.system.A0(1, 0), 0.0);
  EXPECT_DOUBLE_EQ(f.system.B0(1, 0), 1.0);
  ASSERT_EQ(f.system.uncertain.size(), 1U);
  EXPECT_DOUBLE_EQ(f.system.uncertain[0].dA(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(f.system.uncertain[0].dA(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(f.system.uncertain[0].min, -1.0);
  EXPECT_DOUBLE_EQ(f.system.uncertain[0].max, 1.0);
  ASSERT_EQ(f.psi_names.size(), 1U);
  EXPECT_EQ(f.psi_names[0], "psi1");
}

TEST(PolytopeFile, OmittedMatricesAreZerosAndOptionalKeysRead) {
  const PolytopeFile f = Read(R"(alpha: 2
A0: [[0, 1], [0, 0]]
B0: [[0, 0], [1, 2]]
uncertain:
  - name: gain
    dB: [[0, 0], [0, 1]]
    min: 0
    max: 0.5
  - dA: [[1, 0], [0, 1]]
    min: -1
    max: 1
alpha_margin: 0.001
verify_tolerance: 1.0e-7
)");
  EXPECT_EQ(f.name, "");
  ASSERT_EQ(f.system.uncertain.size(), 2U);
  EXPECT_TRUE(f.system.uncertain[0].dA.isZero());
  EXPECT_EQ(f.system.uncertain[0].dA.rows(), 2);
  EXPECT_TRUE(f.system.uncertain[1].dB.isZero());
  EXPECT_EQ(f.system.uncertain[1].dB.cols(), 2);
  EXPECT_EQ(f.psi_names[0], "gain");
  EXPECT_EQ(f.psi_names[1], "psi2");
  EXPECT_DOUBLE_EQ(f.options.alpha_margin, 0.001);
  EXPECT_DOUBLE_EQ(f.options.verify_tolerance, 1e-7);
}

TEST(PolytopeFile, NoUncertaintyIsANominalSystem) {
  const PolytopeFile f = Read("alpha: 1\nA0: [[0]]\nB0: [[1]]\n");
  EXPECT_TRUE(f.system.uncertain.empty());
  const PolytopeFile g = Read("alpha: 1\nA0: [[0]]\nB0: [[1]]\nuncertain: []\n");
  EXPECT_TRUE(g.system.uncertain.empty());
}

TEST(PolytopeFileErrors, UnknownKeySuggestsTheNearest) {
  ExpectError("alpha: 1\nA0: [[0]]\nB0: [[1]]\nuncertian: []\n", 4, 1, "uncertian",
              "did you mean 'uncertain'?");
  ExpectError(R"(alpha: 1
A0: [[0]]
B0: [[1]]
uncertain:
  - dA: [[1]]
    mni: -1
    max: 1
)",
              6, 5, "uncertain[0].mni", "did you mean 'min'?");
}

TEST(PolytopeFileErrors, DimensionsPointAtTheOffendingKey) {
  ExpectError("alpha: 1\nA0: [[0, 1], [0, 0], [1, 1]]\nB0: [[1]]\n", 2, 5, "A0",
              "expected a square");
  ExpectError("alpha: 1\nA0: [[0, 1], [0, 0]]\nB0: [[0], [1], [2]]\n", 3, 5, "B0",
              "has 3 rows, expected 2");
  ExpectError(R"(alpha: 1
A0: [[0, 1], [0, 0]]
B0: [[0], [1]]
uncertain:
  - dA: [[0, 0], [1, 0]]
    dB: [[0, 0], [1, 1]]
    min: -1
    max: 1
)",
              6, 9, "uncertain[0].dB", "is 2 x 2, expected 2 x 1");
  ExpectError(R"(alpha: 1
A0: [[0, 1], [0, 0]]
B0: [[0], [1]]
uncertain:
  - min: -1
    max: 1
    dA: [[0, 0, 0], [1, 0, 0]]
)",
              7, 9, "uncertain[0].dA", "is 2 x 3, expected 2 x 2");
  ExpectError("alpha: 1\nA0: [[0, 1], [0]]\nB0: [[1], [1]]\n", 2, 14, "A0[1]", "row has 1 entries");
}

TEST(PolytopeFileErrors, ValuesOutOfRange) {
  ExpectError("alpha: 0\nA0: [[0]]\nB0: [[1]]\n", 1, 8, "alpha", "out of range");
  ExpectError("alpha: -3\nA0: [[0]]\nB0: [[1]]\n", 1, 8, "alpha", "[1/s]");
  ExpectError("A0: [[0]]\nB0: [[1]]\n", 1, 1, "alpha", "missing required key 'alpha'");
  ExpectError("alpha: 1\nA0: [[0, .nan]]\nB0: [[1]]\n", 2, 10, "A0[0][1]", "a finite number");
  ExpectError(R"(alpha: 1
A0: [[0]]
B0: [[1]]
uncertain:
  - dA: [[1]]
    min: 2
    max: 1
)",
              6, 10, "uncertain[0].min", "min = 2 exceeds max = 1");
  ExpectError(R"(alpha: 1
A0: [[0]]
B0: [[1]]
uncertain:
  - min: -1
    max: 1
)",
              5, 5, "uncertain[0]", "needs dA or dB");
}

}  // namespace
}  // namespace arclmi::config
