// conbe-vision IMAGE...: runs the vision library (§4.1.1) on image files and prints one JSON line per
// image; --annotate DIR also writes each image with its blobs drawn, to calibrate the thresholds of
// Table 4.1 on one's own pictures. Images are taken as consecutive frames of one camera ("moved"
// compares each with the previous one).

#include "conbe/runtime/command_line.hpp"
#include "conbe/runtime/config.hpp"
#include "conbe/vision/annotate.hpp"
#include "conbe/vision/bounded_image.hpp"
#include "conbe/vision/feature_extractor.hpp"
#include "conbe/vision/features_json.hpp"
#include "conbe/vision/vision_config_yaml.hpp"

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::string config_path;
  std::string annotate_dir;
  std::vector<std::string> images;
  conbe::rt::CommandLine cli("conbe-vision",
                             "Prints one JSON line per image: the features of thesis 4.1.1 (80x60, Table 4.1 classes); "
                             "the images are consecutive frames of one camera");
  cli.app().add_option("images", images, "image files (anything OpenCV reads)")->required();
  cli.app()
      .add_option("--config", config_path, "the vision: block of bringup/config/vision.yaml (default: thesis values)")
      ->check(CLI::ExistingFile.description(""))
      ->type_name("FILE");
  cli.app().add_option("--annotate", annotate_dir, "write DIR/<image name>.png with bounding boxes, circles, centroids")
      ->type_name("DIR");
  if (const auto exit_code = cli.parse(argc, argv)) return *exit_code;
  conbe::vision::VisionConfig config;
  try {
    config = conbe::vision::load_vision_config_file(config_path);
  } catch (const std::exception& e) {
    std::cerr << "conbe-vision: " << e.what() << "\n";
    return 2;
  }
  if (!annotate_dir.empty()) std::filesystem::create_directories(annotate_dir);

  conbe::vision::FeatureExtractor extractor(config);
  int failures = 0;
  for (const std::string& path : images) {
    // Bounded: a small file may announce a huge image (see bounded_image.hpp).
    conbe::vision::BoundedImage bounded = conbe::vision::read_bounded_image(path);
    const cv::Mat image = std::move(bounded.bgr);
    if (bounded.status != conbe::vision::ImageReadStatus::Ok) {
      std::cerr << "conbe-vision: cannot read image '" << path << "': " << bounded.problem << "\n";
      ++failures;
      extractor.reset();
      continue;
    }
    const auto features = extractor.process(image);
    auto json = conbe::vision::to_json(features);
    json["image"] = path;
    std::cout << json.dump() << "\n";
    if (!annotate_dir.empty()) {
      const auto out = std::filesystem::path(annotate_dir) / (std::filesystem::path(path).stem().string() + ".png");
      if (!cv::imwrite(out.string(), conbe::vision::annotate(image, features, extractor.labels()))) {
        std::cerr << "conbe-vision: cannot write '" << out.string() << "'\n";
        ++failures;
      }
    }
  }
  std::cout.flush();
  return failures == 0 ? 0 : 1;
}
