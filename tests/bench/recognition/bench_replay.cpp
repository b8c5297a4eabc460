// conbe-bench-replay: lockstep replay throughput through conbe-dopamine and conbe-motivation, as real
// processes on this host, in frames per second (all cameras' frames, and hand frames through the
// whole pipeline). Usage: conbe-bench-replay [DATASET_DIR | seconds of a generated dataset, default 20]
// [window, default 8]

#include "conbe/dataset/generator.hpp"
#include "conbe/runtime/command_line.hpp"

#include <CLI/CLI.hpp>
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <thread>

using namespace std::chrono_literals;

int main(int argc, char** argv) {
  std::string arg = "20";
  std::string window = "8";
  conbe::rt::CommandLine cli("conbe-bench-replay", "Lockstep replay throughput through conbe-dopamine and conbe-motivation");
  cli.app()
      .add_option("dataset", arg, "a dataset folder, or the seconds of a generated dataset (default 20)")
      ->check(CLI::ExistingDirectory | CLI::PositiveNumber);
  cli.app().add_option("window", window, "replay's lockstep window in frames (default 8)")->check(CLI::Range(1, 31));
  if (const auto exit_code = cli.parse(argc, argv)) return *exit_code;
  conbe::testing::TempDir dir;
  std::string dataset = dir.file("ds");
  long frames = 0;
  double seconds = 0;
  if (std::filesystem::is_directory(arg)) {
    dataset = arg;
    const auto m = conbe::dataset::load_manifest(arg);
    frames = m.cameras.at(0).frames;
    seconds = frames / m.cameras.at(0).rate_hz;
  } else {
    conbe::dataset::ScenarioOptions o;
    o.duration_s = seconds = std::atof(arg.c_str());
    frames = conbe::dataset::generate_dataset(o, dataset, "bench", conbe::dataset::FrameFormat::Avi);
  }
  conbe::testing::Process dopamine({conbe::testing::bin("conbe-dopamine")});
  conbe::testing::Process motivation({conbe::testing::bin("conbe-motivation")});
  std::this_thread::sleep_for(1s);
  conbe::testing::Process replay({conbe::testing::bin("conbe-replay"), "dataset:=" + dataset, "mode:=lockstep",
                                  "window:=" + window, "progress:=false"});
  if (!replay.wait_for_output("playing", 60s)) {
    std::fprintf(stderr, "replay did not start:\n%s\n", replay.output().c_str());
    return 1;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto code = replay.wait(600s);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (code != 0) {
    std::fprintf(stderr, "replay failed:\n%s\n", replay.output().c_str());
    return 1;
  }
  std::printf("conbe-bench-replay: lockstep, window %s, %ld frames per camera (2 cameras, 640x480 MJPG)\n", window.c_str(), frames);
  std::printf("  wall time %.2f s: %.1f frames/s published (head + hand), %.1f hand frames/s through dopamine and motivation\n",
              wall_s, 2.0 * frames / wall_s, frames / wall_s);
  std::printf("  = %.1f x real time\n", seconds / wall_s);
  return 0;
}
