// conbe-dataset: writes a deterministic synthetic dataset (docs/dataset.md) of thesis experiment I
// (condition 1) or II (condition 2), with ground truth.

#include "conbe/dataset/generator.hpp"
#include "conbe/runtime/command_line.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  conbe::rt::CommandLine cli("conbe-dataset", "Synthetic head/hand camera scenes with ground truth (docs/dataset.md)");
  CLI::App& app = cli.app();
  conbe::dataset::ScenarioOptions o;
  std::string out;
  std::string name;
  std::string format = "avi";
  app.add_option("--out", out, "dataset folder to write")->required();
  app.add_option("--name", name, "dataset name (default: conditionN)");
  app.add_option("--condition", o.condition, "1: green ball approaches and is grasped; 2: blue object approaches, then is withdrawn")
      ->check(CLI::IsMember({1, 2}));
  app.add_option("--duration", o.duration_s, "seconds")->check(CLI::PositiveNumber);
  app.add_option("--rate", o.rate_hz, "frames per second, both cameras")->check(CLI::PositiveNumber);
  app.add_option("--width", o.width_px, "px")->check(CLI::Range(80, 4096));
  app.add_option("--height", o.height_px, "px")->check(CLI::Range(60, 4096));
  app.add_option("--seed", o.seed, "noise seed");
  app.add_option("--noise", o.noise_sigma, "gaussian noise sigma, 8-bit levels")->check(CLI::Range(0.0, 64.0));
  app.add_option("--lighting", o.lighting_amplitude, "brightness swing, fraction (0.25 = +-25 %)")->check(CLI::Range(0.0, 0.9));
  app.add_option("--lighting-period", o.lighting_period_s, "s")->check(CLI::PositiveNumber);
  app.add_flag("--distractors", o.distractors, "add a red cube and objects of no colour class");
  app.add_option("--start-stamp-ns", o.start_stamp_ns, "dataset time of frame 0, ns")->check(CLI::NonNegativeNumber);
  app.add_option("--start-distance", o.start_distance_cm, "cm, where the object enters the hand camera's view");
  app.add_option("--grasp-distance", o.grasp_distance_cm, "cm, condition 1: distance of the held ball");
  app.add_option("--near-distance", o.near_distance_cm, "cm, condition 2: closest approach");
  app.add_option("--scenario", o.scenario, "instead of the condition: empty, two_objects, person, slow_approach (docs/dataset.md)");
  app.add_option("--blur", o.blur_sigma_px, "gaussian blur sigma, px at full resolution")->check(CLI::Range(0.0, 50.0));
  app.add_option("--ball-scale", o.ball_scale, "green ball's apparent diameter / the calibration ball's")->check(CLI::Range(0.1, 3.0));
  app.add_option("--occlusion", o.occlusion, "fraction of the green ball's width hidden")->check(CLI::Range(0.0, 0.9));
  app.add_option("--face-ratio", o.face_ratio, "person: the face's share of the hand camera's pixels")->check(CLI::Range(0.001, 0.4));
  app.add_option("--format", format, "avi (MJPG) or png (lossless sequence)")->check(CLI::IsMember({"avi", "png"}));
  if (const auto exit_code = cli.parse(argc, argv)) return *exit_code;
  if (name.empty()) name = o.scenario.empty() ? "condition" + std::to_string(o.condition) : o.scenario;
  try {
    const long frames = conbe::dataset::generate_dataset(
        o, out, name, format == "png" ? conbe::dataset::FrameFormat::Png : conbe::dataset::FrameFormat::Avi);
    std::cout << "conbe-dataset: wrote " << frames << " frames per camera to " << out << "\n";
  } catch (const std::exception& e) {
    std::cerr << "conbe-dataset: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
