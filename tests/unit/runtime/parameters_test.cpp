// Parameters: each kind of bad input fails with a message naming the file, the line and the key.
#include "conbe/runtime/parameters.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using conbe::rt::ConfigError;
using conbe::rt::ConfigNode;
using conbe::rt::Parameters;
using ::testing::HasSubstr;

namespace {

Parameters declared() {
  Parameters p;
  p.number("omega_n", 2.0, 0.01, 100.0, "rad/s", "natural frequency")
      .integer("depth", 4, 1, 64, "", "queue depth")
      .flag("loop", false, "loop the dataset")
      .text("dataset", std::nullopt, "dataset folder (required)")
      .numbers("gains", std::vector<double>{1, 2}, "", "gains")
      .choice("mode", "realtime", {"realtime", "scaled", "lockstep"}, "replay mode")
      .section("joints", false, "joint list");
  return p;
}

std::string load_error(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  conbe::testing::TempDir dir;
  const std::string file = dir.write("params.yaml", yaml);
  Parameters p = declared();
  try {
    p.load(file, overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Parameters, LoadsValuesDefaultsAndOverrides) {
  conbe::testing::TempDir dir;
  const std::string file = dir.write("p.yaml", "dataset: data/c1\nomega_n: 3.5\njoints:\n  - {name: a}\n");
  Parameters p = declared();
  p.load(file, {"depth:=8", "loop:=true"});
  EXPECT_DOUBLE_EQ(p.get_double("omega_n"), 3.5);
  EXPECT_EQ(p.get_int("depth"), 8);
  EXPECT_TRUE(p.get_bool("loop"));
  EXPECT_EQ(p.get_string("dataset"), "data/c1");
  EXPECT_EQ(p.get_doubles("gains"), (std::vector<double>{1, 2}));
  EXPECT_EQ(p.get_section("joints").elements().size(), 1u);
  EXPECT_EQ(p.get_path("dataset"), dir.path() + "/data/c1");
}

TEST(Parameters, CommandLineOverridesTheFile) {
  conbe::testing::TempDir dir;
  const std::string file = dir.write("p.yaml", "dataset: a\nomega_n: 3.5\n");
  Parameters p = declared();
  p.load(file, {"omega_n:=7", "dataset:=/abs/b"});
  EXPECT_DOUBLE_EQ(p.get_double("omega_n"), 7.0);
  EXPECT_EQ(p.get_path("dataset"), "/abs/b");
}

// `conbe-launch bringup/sim.yaml dataset:=build/datasets/condition1` from the source folder: a
// relative path typed on the command line means the working directory, not the parameter file's.
TEST(Parameters, ARelativePathResolvesWhereItWasWritten) {
  conbe::testing::TempDir dir;
  const std::string file = dir.write("config/p.yaml", "dataset: ../data/c1\nvision: v.yaml\n");
  Parameters p;
  p.text("dataset", std::string(""), "a folder").text("vision", std::string(""), "a file");
  p.load(file, {"dataset:=build/datasets/condition1"});
  EXPECT_EQ(p.get_path("dataset"), "build/datasets/condition1");
  EXPECT_EQ(p.get_path("vision"), dir.path() + "/config/v.yaml");
  p.load(file);
  EXPECT_EQ(p.get_path("dataset"), dir.path() + "/data/c1");
  p.load("", {"vision:=v.yaml"});
  EXPECT_EQ(p.get_path("vision"), "v.yaml");
}

TEST(Parameters, MalformedYamlNamesFileAndLine) {
  const std::string e = load_error("dataset: x\nomega_n: [1, 2\n");
  EXPECT_THAT(e, HasSubstr("params.yaml:"));
  EXPECT_THAT(e, HasSubstr("YAML syntax error"));
}

TEST(Parameters, WrongTypeNamesFileLineAndKey) {
  const std::string e = load_error("dataset: x\n\nomega_n: fast\n");
  EXPECT_THAT(e, HasSubstr("params.yaml:3: key 'omega_n': expected a number, got 'fast'"));
}

TEST(Parameters, OutOfRangeNamesFileLineAndKey) {
  const std::string e = load_error("dataset: x\ndepth: 100\n");
  EXPECT_THAT(e, HasSubstr("params.yaml:2: key 'depth': expected a value in [1, 64]"));
  EXPECT_THAT(e, HasSubstr("got 100"));
}

TEST(Parameters, ChoiceOutsideItsValuesNamesFileLineAndKey) {
  const std::string e = load_error("dataset: x\nmode: fast\n");
  EXPECT_THAT(e, HasSubstr("params.yaml:2: key 'mode': expected realtime, scaled or lockstep, got 'fast'"));
  EXPECT_EQ(load_error("dataset: x\nmode: lockstep\n"), "no error");
}

TEST(Parameters, MissingRequiredKeyIsNamed) {
  const std::string e = load_error("omega_n: 1\n");
  EXPECT_THAT(e, HasSubstr("params.yaml: key 'dataset': missing required parameter"));
}

TEST(Parameters, UnknownKeyNamesFileLineAndKey) {
  const std::string e = load_error("dataset: x\nomega: 1\n");
  EXPECT_THAT(e, HasSubstr("params.yaml:2: key 'omega': unknown key"));
}

TEST(Parameters, BadCommandLineOverrideIsNamed) {
  const std::string e = load_error("dataset: x\n", {"omega_n:=abc"});
  EXPECT_THAT(e, HasSubstr("command line (omega_n:=abc)"));
  EXPECT_THAT(e, HasSubstr("key 'omega_n': expected a number"));
  EXPECT_THAT(load_error("dataset: x\n", {"nosuch:=1"}), HasSubstr("key 'nosuch': unknown key"));
}

TEST(Parameters, MissingFileIsNamed) {
  Parameters p = declared();
  try {
    p.load("/nonexistent/params.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/params.yaml: cannot open the file"));
  }
}

TEST(ConfigNode, NestedErrorsCarryTheKeyPathAndLine) {
  const ConfigNode root = ConfigNode::load_string("joints:\n  - name: a\n    min_rad: low\n", "joints.yaml");
  const auto joints = root.child("joints").elements();
  try {
    static_cast<void>(joints[0].get<double>("min_rad"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("joints.yaml:3: key 'joints[0].min_rad': expected a number, got 'low'"));
  }
  EXPECT_THROW(static_cast<void>(joints[0].get_in("name", 0, 1)), ConfigError);
  EXPECT_THROW(joints[0].expect_only({"min_rad"}), ConfigError);
}

TEST(ConfigNode, RejectsNonFiniteNumbers) {
  const ConfigNode root = ConfigNode::load_string("x: .nan\ny: .inf\n", "t.yaml");
  EXPECT_THROW(static_cast<void>(root.get<double>("x")), ConfigError);
  EXPECT_THROW(static_cast<void>(root.get<double>("y")), ConfigError);
}

TEST(ConfigNode, ADuplicateKeyIsRefusedNamingBothLines) {
  // Issue 13: a second `omega_n:` was silently accepted (and one of the two values lost).
  try {
    static_cast<void>(ConfigNode::load_string("omega_n: 2.0\ndepth: 4\nomega_n: 3.0\n", "motivation.yaml"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("motivation.yaml:3: key 'omega_n': duplicate key (first at line 1)"));
  }
  // Nested, in a list, in a params file loaded by Parameters.
  conbe::testing::TempDir dir;
  const std::string file = dir.write("p.yaml", "servos:\n  - {joint: a, id: 1, id: 2}\n");
  try {
    static_cast<void>(ConfigNode::load_file(file));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("p.yaml:2: key 'servos[0].id': duplicate key (first at line 2)"));
  }
  Parameters p = declared();
  const std::string params = dir.write("m.yaml", "dataset: d\ndepth: 4\ndepth: 5\n");
  EXPECT_THROW(p.load(params, {}), ConfigError);
}

TEST(ConfigNode, AFolderIsNotAYamlFile) {
  conbe::testing::TempDir dir;
  try {
    static_cast<void>(ConfigNode::load_file(dir.path()));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(dir.path() + ": is a folder, not a YAML file"));
  }
}
