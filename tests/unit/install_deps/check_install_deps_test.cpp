// bringup/check-install-deps: every third-party header the sources include must come from a Debian
// package that bringup/install-deps installs (directly or as a dependency). Run on fixture trees with
// their own install-deps, and on the real tree.
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

using conbe::testing::Process;
using conbe::testing::TempDir;
using namespace std::chrono_literals;

const std::string kCheck = std::string(CONBE_SOURCE_DIR) + "/bringup/check-install-deps";

struct Result {
  int code = -1;
  std::string output;
};

Result check(const std::string& tree) {
  Process p({"/bin/bash", kCheck, tree});
  const auto code = p.wait(120s);
  return {code.value_or(-1), p.output()};
}

/// A tree whose install-deps lists `packages` and whose one source includes `header`.
void write_tree(const TempDir& dir, const std::string& packages, const std::string& header) {
  std::filesystem::create_directories(dir.file("bringup"));
  std::filesystem::create_directories(dir.file("src"));
  dir.write("bringup/install-deps",
            "#!/usr/bin/env bash\npackages=(\n  " + packages + "\n)\n"
            "[ \"${1:-}\" = --list ] && printf '%s\\n' \"${packages[@]}\"\n");
  dir.write("src/tool.cpp", "#include <vector>\n#include <" + header + ">\nint main() {}\n");
}

TEST(CheckInstallDeps, NamesTheHeaderItsSourceAndThePackageInstallDepsDoesNotInstall) {
  TempDir dir;
  write_tree(dir, "cmake g++", "CLI/CLI.hpp");
  const Result r = check(dir.path());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("<CLI/CLI.hpp>"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("src/tool.cpp"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("libcli11-dev"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("<vector>"), std::string::npos) << "the compiler's own headers come with g++\n" << r.output;
}

TEST(CheckInstallDeps, PassesWhenThePackageIsListed) {
  TempDir dir;
  write_tree(dir, "cmake g++ libcli11-dev", "CLI/CLI.hpp");
  const Result r = check(dir.path());
  EXPECT_EQ(r.code, 0) << r.output;
}

TEST(CheckInstallDeps, PassesWhenAListedPackageDependsOnIt) {
  TempDir dir;
  write_tree(dir, "g++ libgmock-dev", "gtest/gtest.h");  // libgmock-dev depends on libgtest-dev
  const Result r = check(dir.path());
  EXPECT_EQ(r.code, 0) << r.output;
}

TEST(CheckInstallDeps, PassesOnThisTree) {
  const Result r = check(CONBE_SOURCE_DIR);
  EXPECT_EQ(r.code, 0) << r.output;
}

TEST(CheckInstallDeps, FailsClearlyWithoutAPackageList) {
  TempDir dir;
  const Result r = check(dir.path());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("install-deps"), std::string::npos) << r.output;
}

}  // namespace
