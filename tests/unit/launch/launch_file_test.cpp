// Launch files: arguments (NAME:=VALUE): switches that start components only `if:` one is true
// (record:=true starts the recorder beside the robot), values substituted as ${NAME} (servos:=x
// picks the X-series configs); the launch files of bringup/ load.
#include "conbe/launch/launch_file.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>

using conbe::launch::apply_arguments;
using conbe::launch::apply_overrides;
using conbe::launch::load_launch_file;
using conbe::rt::ConfigError;
using ::testing::HasSubstr;

namespace {

constexpr const char* kWithRecorder = R"(arguments:
  record: false
components:
  - name: robot
    executable: conbe-robot
  - name: record
    executable: conbe-record
    if: record
    overrides: ["launch_file:=x"]
)";

std::vector<std::string> names(const conbe::launch::LaunchFile& l) {
  std::vector<std::string> out;
  for (const auto& c : l.components) out.push_back(c.name);
  return out;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

struct LaunchFileTest : ::testing::Test {
  conbe::testing::TempDir dir;
  std::string write(const std::string& text) {
    const std::string path = dir.file("launch.yaml");
    std::ofstream(path) << text;
    return path;
  }
  /// The error loading `text` as a launch file gives ("" when it loads).
  std::string error_loading(const std::string& text) {
    const std::string path = write(text);
    return error_of([&] { (void)load_launch_file(path, dir.path()); });
  }
};

}  // namespace

TEST_F(LaunchFileTest, AComponentWithAFalseConditionIsLeftOutAndTheArgumentSwitchesItOn) {
  const std::string path = write(kWithRecorder);
  auto off = load_launch_file(path, dir.path());
  std::vector<std::string> none;
  apply_arguments(off, none);
  EXPECT_EQ(names(off), (std::vector<std::string>{"robot"}));

  auto on = load_launch_file(path, dir.path());
  std::vector<std::string> overrides = {"record:=true", "record.output:=run.mcap"};
  apply_arguments(on, overrides);
  EXPECT_EQ(names(on), (std::vector<std::string>{"robot", "record"}));
  EXPECT_EQ(overrides, (std::vector<std::string>{"record.output:=run.mcap"}));  // the argument is taken out
  apply_overrides(on, overrides);
  EXPECT_EQ(on.components[1].overrides, (std::vector<std::string>{"launch_file:=x", "output:=run.mcap"}));
}

TEST_F(LaunchFileTest, AnOverrideForALeftOutComponentIsDropped) {
  auto l = load_launch_file(write(kWithRecorder), dir.path());
  std::vector<std::string> overrides = {"record:=false", "record.output:=run.mcap"};
  apply_arguments(l, overrides);
  EXPECT_NO_THROW(apply_overrides(l, overrides));
  EXPECT_EQ(names(l), (std::vector<std::string>{"robot"}));
  // ... but a component that is not in the file at all is still an error.
  std::vector<std::string> typo = {"recorder.output:=run.mcap"};
  EXPECT_THAT(error_of([&] { apply_overrides(l, typo); }), HasSubstr("no component named 'recorder'"));
}

TEST_F(LaunchFileTest, BadArgumentsAreClearErrors) {
  auto l = load_launch_file(write(kWithRecorder), dir.path());
  std::vector<std::string> maybe = {"record:=yes"};
  EXPECT_THAT(error_of([&] { apply_arguments(l, maybe); }), HasSubstr("argument 'record' of"));
  EXPECT_THAT(error_of([&] { apply_arguments(l, maybe); }), HasSubstr("true or false"));
  // An unknown name: no component takes it and it is no argument; the message lists the arguments.
  std::vector<std::string> unknown = {"recrod:=true"};
  apply_arguments(l, unknown);
  EXPECT_EQ(unknown.size(), 1u);
  const std::string e = error_of([&] { apply_overrides(l, unknown); });
  EXPECT_THAT(e, HasSubstr("'recrod'"));
  EXPECT_THAT(e, HasSubstr("arguments: record"));
}

TEST_F(LaunchFileTest, AConditionOnAnUndeclaredArgumentNamesFileLineAndKey) {
  const std::string path = write("components:\n  - name: record\n    executable: conbe-record\n    if: record\n");
  const std::string e = error_of([&] { (void)load_launch_file(path, dir.path()); });
  EXPECT_THAT(e, HasSubstr(path));
  EXPECT_THAT(e, HasSubstr(":4"));
  EXPECT_THAT(e, HasSubstr("'record' is no argument"));
  const std::string not_bool = write("arguments:\n  record: maybe\ncomponents:\n  - name: a\n    executable: b\n");
  EXPECT_THAT(error_of([&] { (void)load_launch_file(not_bool, dir.path()); }), HasSubstr("true or false"));
}

TEST_F(LaunchFileTest, TheRobotsLaunchFilesStartTheRecorderOnlyWithRecordTrue) {
  for (const char* file : {"sim.yaml", "robot.yaml"}) {
    const std::string path = std::string(CONBE_SOURCE_DIR) + "/bringup/" + file;
    auto off = load_launch_file(path, dir.path());
    std::vector<std::string> none;
    apply_arguments(off, none);
    const auto without = names(off);
    EXPECT_EQ(std::count(without.begin(), without.end(), "record"), 0) << file;
    auto on = load_launch_file(path, dir.path());
    std::vector<std::string> record = {"record:=true"};
    apply_arguments(on, record);
    ASSERT_EQ(on.components.size(), without.size() + 1) << file;
    EXPECT_EQ(on.components.front().name, "record") << file << ": first, so it hears every topic from the start";
    EXPECT_EQ(on.components.front().executable, "conbe-record") << file;
  }
}

namespace {

/// A value argument with a map of choices (what ${servos} stands for) and one with a list (the value
/// itself), used in params, args, overrides, env and wait_for_file.
constexpr const char* kWithValues = R"(arguments:
  record: false
  servos:
    default: thesis
    choices: {thesis: "", x: _x}
  mode:
    default: realtime
    choices: [realtime, lockstep]
components:
  - name: sim
    executable: conbe-dxl-sim
    args: [--config, "${config_dir}/dxl_sim${servos}.yaml", --mode, "${mode}"]
    wait_for_file: "${run_dir}/dxl${servos}"
    env: {CHAIN: "chain${servos}"}
  - name: hw
    executable: conbe-hw-dynamixel
    params: hw_dynamixel${servos}.yaml
    overrides: ["mode:=${mode}", "record:=${record}"]
)";

}  // namespace

TEST_F(LaunchFileTest, AValueArgumentIsSubstitutedWithItsDefaultOrTheCommandLinesChoice) {
  for (const char* f : {"hw_dynamixel.yaml", "hw_dynamixel_x.yaml"}) std::ofstream(dir.file(f)) << "mode: realtime\n";
  const std::string path = write(kWithValues);
  // kWithValues with ${servos} = `suffix`, ${mode} = `mode`, ${record} = `record`, everywhere.
  auto expect_substituted = [&](std::vector<std::string> overrides, const std::string& suffix, const std::string& mode,
                                const std::string& record) {
    SCOPED_TRACE(suffix + " " + mode + " " + record);
    auto l = load_launch_file(path, dir.path());
    apply_arguments(l, overrides);
    EXPECT_EQ(l.components.size(), 2u);
    if (l.components.size() != 2) return overrides;
    EXPECT_EQ(l.components[0].args,
              (std::vector<std::string>{"--config", dir.path() + "/dxl_sim" + suffix + ".yaml", "--mode", mode}));
    EXPECT_EQ(l.components[0].wait_for_file, dir.path() + "/dxl" + suffix);
    EXPECT_EQ(l.components[0].env.at("CHAIN"), "chain" + suffix);
    EXPECT_EQ(l.components[1].params_file, dir.path() + "/hw_dynamixel" + suffix + ".yaml");
    EXPECT_EQ(l.components[1].overrides, (std::vector<std::string>{"mode:=" + mode, "record:=" + record}));
    return overrides;
  };
  expect_substituted({}, "", "realtime", "false");  // the defaults
  const auto rest = expect_substituted({"servos:=x", "mode:=lockstep", "hw.mode:=realtime", "record:=true"}, "_x",
                                       "lockstep", "true");
  EXPECT_EQ(rest, (std::vector<std::string>{"hw.mode:=realtime"}));  // the arguments are taken out
}

TEST_F(LaunchFileTest, AValueNotAmongTheChoicesIsAnErrorNamingTheArgumentAndItsChoices) {
  std::ofstream(dir.file("hw_dynamixel.yaml")) << "mode: realtime\n";
  auto l = load_launch_file(write(kWithValues), dir.path());
  std::vector<std::string> bad = {"servos:=xm430"};
  const std::string e = error_of([&] { apply_arguments(l, bad); });
  EXPECT_THAT(e, HasSubstr("'servos:=xm430'"));
  EXPECT_THAT(e, HasSubstr("argument 'servos' of"));
  EXPECT_THAT(e, HasSubstr("one of: thesis, x"));
  std::vector<std::string> bad_mode = {"mode:=fast"};
  EXPECT_THAT(error_of([&] { apply_arguments(l, bad_mode); }), HasSubstr("one of: realtime, lockstep"));
  // A chosen value whose file is missing is the file's error, as for a default.
  std::vector<std::string> x = {"servos:=x"};
  const std::string missing = error_of([&] { apply_arguments(l, x); });
  EXPECT_THAT(missing, HasSubstr("hw_dynamixel_x.yaml' does not exist"));
  EXPECT_THAT(missing, HasSubstr(":17"));  // the line of its params:
}

TEST_F(LaunchFileTest, AnUnknownArgumentIsAnErrorListingTheFilesArguments) {
  std::ofstream(dir.file("hw_dynamixel.yaml")) << "mode: realtime\n";
  auto l = load_launch_file(write(kWithValues), dir.path());
  std::vector<std::string> typo = {"servo:=x"};
  apply_arguments(l, typo);
  ASSERT_EQ(typo, (std::vector<std::string>{"servo:=x"}));  // no argument: left for the components
  const std::string e = error_of([&] { apply_overrides(l, typo); });
  EXPECT_THAT(e, HasSubstr("'servo'"));
  EXPECT_THAT(e, HasSubstr("arguments: mode, record, servos"));
}

TEST_F(LaunchFileTest, BadDeclarationsAndSubstitutionsNameFileLineAndKey) {
  const std::string unknown = error_loading("components:\n  - name: a\n    executable: b\n    args: [\"${servos}\"]\n");
  EXPECT_THAT(unknown, HasSubstr(":4"));
  EXPECT_THAT(unknown, HasSubstr("'${servos}' names nothing of this file (it has ${config_dir}, ${run_dir})"));
  EXPECT_THAT(error_loading("arguments:\n  s: {default: z, choices: [a, b]}\ncomponents:\n  - name: a\n    executable: b\n"),
              HasSubstr("'z' is none of its choices"));
  EXPECT_THAT(error_loading("arguments:\n  s: {default: a}\ncomponents:\n  - name: a\n    executable: b\n"),
              HasSubstr("choices"));
  EXPECT_THAT(error_loading("arguments:\n  run_dir: false\ncomponents:\n  - name: a\n    executable: b\n"),
              HasSubstr("the launcher's own ${run_dir}"));
  EXPECT_THAT(error_loading("arguments:\n  s: {default: a, choices: [a, b]}\ncomponents:\n  - name: a\n"
                            "    executable: b\n    if: s\n"),
              HasSubstr("'s' is a value, not a switch"));
}

TEST_F(LaunchFileTest, ServosXPicksTheXSeriesConfigsOfTheRobotsLaunchFiles) {
  const std::string bringup = std::string(CONBE_SOURCE_DIR) + "/bringup/";
  auto params_of = [](const conbe::launch::LaunchFile& l, const std::string& component) {
    for (const auto& c : l.components)
      if (c.name == component) return std::filesystem::path(c.params_file).filename().string();
    return std::string("(no ") + component + ")";
  };
  for (const char* file : {"sim.yaml", "robot.yaml"}) {
    auto thesis = load_launch_file(bringup + file, dir.path());
    std::vector<std::string> none;
    apply_arguments(thesis, none);
    EXPECT_EQ(params_of(thesis, "hw_dynamixel"), "hw_dynamixel.yaml") << file;
    auto x = load_launch_file(bringup + file, dir.path());
    std::vector<std::string> servos = {"servos:=x"};
    apply_arguments(x, servos);
    EXPECT_EQ(params_of(x, "hw_dynamixel"), "hw_dynamixel_x.yaml") << file;
  }
  auto sim = load_launch_file(bringup + "sim.yaml", dir.path());
  std::vector<std::string> servos = {"servos:=x"};
  apply_arguments(sim, servos);
  const auto& args = sim.components[0].args;  // dxl_sim (no recorder without record:=true)
  ASSERT_EQ(sim.components[0].name, "dxl_sim");
  EXPECT_NE(std::find(args.begin(), args.end(), bringup + "config/dxl_sim_x.yaml"), args.end());
}

TEST_F(LaunchFileTest, InOrderEachComponentStartsAfterTheOneAboveItInParallelOnlyAfterItsAfter) {
  const std::string components =
      "components:\n  - {name: a, executable: x}\n  - {name: b, executable: x}\n"
      "  - {name: c, executable: x, after: [a]}\n  - {name: d, executable: x, after: all}\n";
  const auto in_order = load_launch_file(write(components), dir.path());
  EXPECT_TRUE(in_order.components[1].after_previous);
  EXPECT_FALSE(in_order.components[2].after_previous);  // its own `after:` replaces the default
  EXPECT_THAT(in_order.components[2].after, ::testing::ElementsAre("a"));
  const auto parallel = load_launch_file(write("start: parallel\n" + components), dir.path());
  EXPECT_FALSE(parallel.components[0].after_previous);
  EXPECT_FALSE(parallel.components[1].after_previous);
  EXPECT_TRUE(parallel.components[1].after.empty());
  EXPECT_THAT(parallel.components[3].after, ::testing::ElementsAre("a", "b", "c"));  // all: every one above it
}

TEST_F(LaunchFileTest, AnAfterOfAComponentNotAboveItOrABadStartNamesFileLineAndKey) {
  const std::string below = error_loading(
      "start: parallel\ncomponents:\n  - name: a\n    executable: x\n    after: [b]\n  - name: b\n    executable: x\n");
  EXPECT_THAT(below, HasSubstr(":5"));
  EXPECT_THAT(below, HasSubstr("'b' is no component above 'a'"));
  EXPECT_THAT(error_loading("components:\n  - name: a\n    executable: x\n    after: everything\n"),
              HasSubstr("expected all or a list of components above 'a', got 'everything'"));
  EXPECT_THAT(error_loading("start: sometimes\ncomponents:\n  - name: a\n    executable: x\n"),
              HasSubstr("expected in-order or parallel, got 'sometimes'"));
}
