// conbe-camera: one process per camera (head, hand). Captures from a device index, a file or a URL,
// runs the vision library (the same CameraFrameProcessor as conbe-replay) and publishes
// features/<camera> (Qos::Pipeline); optionally a small image on image/<camera> (Qos::Sensor) and a
// recording in the dataset format (docs/dataset.md). Its stamps are the wall clock at capture: the
// camera is one of the two components that may read it.

#include "capture_source.hpp"
#include "conbe/dataset/dataset_writer.hpp"
#include "conbe/runtime/declared_topics.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/runtime/time.hpp"
#include "conbe/vision/camera_frame_processor.hpp"
#include "conbe/vision/image_msg.hpp"
#include "conbe/vision/opencv_threads.hpp"
#include "conbe/vision/vision_config_yaml.hpp"

#include <opencv2/imgproc.hpp>

#include <memory>

namespace {

struct Camera {
  conbe::rt::Node* node = nullptr;
  std::unique_ptr<conbe::camera::CaptureSource> source;
  std::unique_ptr<conbe::vision::CameraFrameProcessor> processor;
  std::unique_ptr<conbe::dataset::DatasetWriter> recorder;
  conbe::rt::Publisher<conbe_msgs::msg::Features> features;
  std::optional<conbe::rt::Publisher<sensor_msgs::msg::Image>> image;
  std::string camera, frame_id;
  int image_width = 160, image_height = 120;
  double rate_hz = 30.0;
  bool loop = false;
  uint64_t seq = 0;
  int failures = 0;
  cv::Mat frame;

  void tick() {
    if (!source->read(frame)) {
      if (!source->is_device()) {
        if (loop) {
          source->reopen();
          processor->reset();
          return;
        }
        node->log().info("end of '", source->device(), "' after ", seq, " frames");
        if (recorder) recorder->finish();
        node->shutdown(0);
        return;
      }
      node->set_value("failed_reads", static_cast<double>(++failures));
      if (failures >= 30) {
        node->log().error("camera '", source->device(), "' stopped delivering frames");
        node->shutdown(1);
      }
      return;
    }
    failures = 0;
    const int64_t stamp_ns = conbe::rt::wall_clock_ns();
    if (recorder) {
      if (seq == 0) recorder->add_camera(camera, frame_id, rate_hz, stamp_ns, frame.cols, frame.rows);
      recorder->write(camera, frame);
    }
    auto msg = processor->process(frame, seq, stamp_ns);
    msg.frame().source_publish_time_ns(conbe::rt::wall_clock_ns());
    features.publish(msg);
    if (image && image->matched_subscribers() > 0) image->publish(conbe::vision::monitoring_image(frame, image_width, image_height, msg.frame().header()));
    ++seq;
    if (seq % 30 == 0) node->set_value("frames", static_cast<double>(seq));
  }
};

/// What this component publishes and subscribes (conbe/runtime/interface.hpp): the runtime refuses
/// any other topic, --help lists them, conbe-launch checks a launch file's wiring with them.
conbe::rt::Interface declared_topics() {
  using conbe::rt::Qos;
  using namespace conbe_msgs::msg;
  return {conbe::rt::publishes<Features>("features/{camera}", Qos::Pipeline, "the features of every frame (4.1.1)"),
          conbe::rt::publishes<sensor_msgs::msg::Image>("image/{camera}", Qos::Sensor, "a small image (publish_image)")};
}

}  // namespace

int main(int argc, char** argv) {
  conbe::vision::run_opencv_on_calling_threads();
  conbe::rt::Parameters params;
  params.choice("camera", "hand", {"head", "hand"}, "head or hand: publishes features/<camera>")
      .text("frame_id", std::string(""), "header.frame_id (default <camera>_camera)")
      .text("device", std::string("0"), "a device index (0), a video file or a URL")
      .integer("width", 640, 16, 4096, "px", "capture width (the thesis's cameras: 640x480)")
      .integer("height", 480, 16, 4096, "px", "capture height")
      .number("rate_hz", 30.0, 0.1, 240.0, "Hz", "capture rate")
      .flag("loop", false, "a file source starts again at its end")
      .text("vision_config", std::string(""), "vision.yaml (its vision: block); empty: thesis defaults")
      .flag("publish_image", false, "also publish a small image on image/<camera> (Sensor QoS) for monitoring")
      .integer("image_width", 160, 16, 1920, "px", "monitoring image width")
      .integer("image_height", 120, 16, 1080, "px", "monitoring image height")
      .text("record_dir", std::string(""), "record what the camera sees there, in the dataset format (empty: off)")
      .text("record_format", std::string("avi"), "avi (MJPG) or png");
  return conbe::rt::run_component("camera", params, argc, argv, [](conbe::rt::Node& node) {
    const auto& p = node.params();
    auto c = std::make_shared<Camera>();
    c->node = &node;
    c->camera = p.get_string("camera");
    c->frame_id = p.get_string("frame_id").empty() ? c->camera + "_camera" : p.get_string("frame_id");
    c->rate_hz = p.get_double("rate_hz");
    c->loop = p.get_bool("loop");
    c->image_width = static_cast<int>(p.get_int("image_width"));
    c->image_height = static_cast<int>(p.get_int("image_height"));
    const auto vision = conbe::vision::load_vision_config_file(p.get_path("vision_config"));
    c->processor = std::make_unique<conbe::vision::CameraFrameProcessor>(c->camera, c->frame_id, vision);
    c->source = std::make_unique<conbe::camera::CaptureSource>(p.get_string("device"), static_cast<int>(p.get_int("width")),
                                                               static_cast<int>(p.get_int("height")), c->rate_hz);
    const auto& format = p.get_string("record_format");
    if (format != "avi" && format != "png")
      throw conbe::rt::ConfigError("parameter 'record_format': expected avi or png, got '" + format + "'");
    if (!p.get_string("record_dir").empty())
      c->recorder = std::make_unique<conbe::dataset::DatasetWriter>(
          p.get_string("record_dir"), c->camera, format == "png" ? conbe::dataset::FrameFormat::Png : conbe::dataset::FrameFormat::Avi);
    c->features = node.publisher<conbe_msgs::msg::Features>("features/" + c->camera, conbe::rt::Qos::Pipeline);
    if (p.get_bool("publish_image"))
      c->image = node.publisher<sensor_msgs::msg::Image>("image/" + c->camera, conbe::rt::Qos::Sensor);
    node.set_status(conbe::rt::Health::Ok, "capturing from " + p.get_string("device"));
    node.every(std::chrono::nanoseconds(static_cast<int64_t>(1e9 / c->rate_hz)), [c] { c->tick(); });
  }, conbe::rt::with_interface(conbe::rt::NodeOptions::described(
         "One camera (head or hand): captures, runs the vision of thesis 4.1.1 and publishes features/<camera>"),
     declared_topics()));
}
