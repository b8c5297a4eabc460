// conbe-eyes: the eye simulator of thesis §3.1.2.
//   in:  emotion, behavior (Qos::State, latched), features/head (Qos::Pipeline)
//   out: eyes/image (sensor_msgs/Image, bgr8, both eyes side by side as a viewer sees them; Qos::Sensor)
//   and, with display: true, one window per LCD (windows: [{name, eye: left|right|pair, x_px, y_px,
//   fullscreen}]), refreshed at refresh_hz. Before any input: neutral, straight ahead.
//   With snapshot_dir set, the eyes are also saved as PNG each time the expressed emotion changes
//   (<dir>/eyes_<frame seq>_<Emotion>.png), so a run leaves pictures of every emotion it showed.
// Inputs update the eyes' state (whose time, for blinks and gaze, comes from the stamps); the image
// is rendered and published at most publish_hz (a wall-clock pace, like a display's), and at least
// min_publish_hz. Rendering on every input would redraw ~90 times a second for nothing new on screen.
#include "conbe/eyes/eye_renderer.hpp"
#include "conbe/eyes/eyes_state.hpp"
#include "conbe/runtime/config.hpp"
#include "conbe/runtime/declared_topics.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/runtime/time.hpp"
#include "conbe/vocabulary/behavior.hpp"
#include "conbe/vocabulary/emotion.hpp"

#include "eye_gui_module.hpp"

#include <opencv2/core.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <memory>
#include <string>
#include <vector>

namespace {

namespace ce = conbe::eyes;
using conbe_msgs::msg::BehaviorState;
using conbe_msgs::msg::EmotionState;
using conbe_msgs::msg::Features;

struct Window {
  std::string name;
  std::string eye;  // left, right or pair
  std::optional<cv::Point> at_px = std::nullopt;  // where the window manager puts it when not given
  bool fullscreen = false;
};

std::vector<Window> read_windows(const conbe::rt::ConfigNode& section) {
  std::vector<Window> out;
  if (section.is_null()) return {{"conbe eyes", "pair"}};
  for (const auto& w : section.elements()) {
    w.expect_only({"name", "eye", "x_px", "y_px", "fullscreen"});
    Window win{w.get<std::string>("name"), w.get_or<std::string>("eye", "pair"), std::nullopt, w.get_or<bool>("fullscreen", false)};
    if (w.has("x_px") || w.has("y_px")) win.at_px = cv::Point(w.get_or<int>("x_px", 0), w.get_or<int>("y_px", 0));
    if (win.eye != "left" && win.eye != "right" && win.eye != "pair") w.fail("eye", "expected left, right or pair");
    out.push_back(win);
  }
  return out;
}

std::optional<ce::Gaze> blob_gaze(const conbe_msgs::msg::ColorClass& c, const Features& f) {
  if (!c.present() || c.blobs().empty()) return std::nullopt;
  return ce::gaze_toward(c.blobs().front().centroid_x(), c.blobs().front().centroid_y(), f.width(), f.height());
}

/// The blob the eyes follow: the object of the behavior (Table 4.2).
std::optional<ce::Target> target_of(unsigned behavior) {
  const auto b = conbe::behavior_from_index(behavior);
  if (!b) return std::nullopt;
  switch (conbe::target_class(*b)) {
    case conbe::ColorClass::Flesh: return ce::Target::Flesh;
    case conbe::ColorClass::Blue: return ce::Target::Blue;
    case conbe::ColorClass::Green:
    case conbe::ColorClass::Red: break;  // no behavior is about the red object
  }
  return ce::Target::Green;
}

struct EyesProcess {
  ce::EyesState state;
  ce::EyeRenderer renderer;
  conbe::rt::Publisher<sensor_msgs::msg::Image> pub;
  std::vector<Window> windows;
  bool display = false;
  cv::Mat pair;
  cv::Mat left;
  cv::Mat right;
  builtin_interfaces::msg::Time stamp;
  uint64_t published = 0;
  std::string snapshot_dir;
  std::optional<unsigned> last_expressed;
  bool dirty = true;  // an input changed the state since the last render
  std::unique_ptr<ce::EyeGui> gui = nullptr;  // only with windows or snapshots (eye_gui.hpp)

  void snapshot_if_changed(const EmotionState& m) {
    if (snapshot_dir.empty() || last_expressed == m.expressed()) return;
    last_expressed = m.expressed();
    const auto emotion = conbe::emotion_from_index(m.expressed());
    const std::string name = emotion ? std::string(conbe::label(*emotion)) : "unknown";
    const std::string file = snapshot_dir + "/eyes_" + std::to_string(m.frame().seq()) + "_" + name + ".png";
    if (!gui->write_image(file, pair)) throw std::runtime_error("cannot write " + file);
  }

  void mark(const builtin_interfaces::msg::Time& t) {
    stamp = t;
    dirty = true;
  }

  void render_and_publish(const builtin_interfaces::msg::Time& t) {
    stamp = t;
    dirty = false;
    const ce::EyesPose pose = state.pose();
    right = renderer.render(ce::Side::Right, pose);
    left = renderer.render(ce::Side::Left, pose);
    cv::hconcat(right, left, pair);
    sensor_msgs::msg::Image img;
    img.header().stamp(stamp);
    img.header().frame_id("eyes");
    img.height(static_cast<uint32_t>(pair.rows));
    img.width(static_cast<uint32_t>(pair.cols));
    img.encoding("bgr8");
    img.is_bigendian(0);
    img.step(static_cast<uint32_t>(pair.cols * 3));
    img.data(std::vector<uint8_t>(pair.data, pair.data + pair.total() * pair.elemSize()));
    pub.publish(img);
    ++published;
  }

  void show() {
    if (!display) return;
    for (const auto& w : windows) gui->show(w.name, w.eye == "left" ? left : w.eye == "right" ? right : pair);
    gui->refresh();
  }
};

/// What this component publishes and subscribes (conbe/runtime/interface.hpp): the runtime refuses
/// any other topic, --help lists them, conbe-launch checks a launch file's wiring with them.
conbe::rt::Interface declared_topics() {
  using conbe::rt::Qos;
  using namespace conbe_msgs::msg;
  return {conbe::rt::publishes<sensor_msgs::msg::Image>("eyes/image", Qos::Sensor, "the eyes as drawn"),
          conbe::rt::subscribes<EmotionState>("emotion", Qos::State, "the emotion the eyes express"),
          conbe::rt::subscribes<BehaviorState>("behavior", Qos::State, "the behavior (blinks)"),
          conbe::rt::subscribes<Features>("features/head", Qos::Pipeline, "the head camera's features (gaze)")};
}

}  // namespace

int main(int argc, char** argv) {
  conbe::rt::Parameters params;
  params.integer("eye_width_px", 240, 8, 4096, "px", "width of one eye's image (one LCD)");
  params.integer("eye_height_px", 240, 8, 4096, "px", "height of one eye's image");
  params.flag("display", false, "show the eyes in windows (the head's LCDs); false: headless, eyes/image only");
  params.section("windows", false, "windows when display is true: [{name, eye: left|right|pair, x_px, y_px, fullscreen}]");
  params.number("refresh_hz", 30.0, 1.0, 240.0, "Hz", "window refresh rate (display only)");
  params.number("publish_hz", 15.0, 0.1, 240.0, "Hz", "eyes/image is rendered and published at most this often");
  params.number("min_publish_hz", 2.0, 0.1, 240.0, "Hz", "eyes/image is republished at least this often");
  params.number("blink_period_s", 4.0, 0.0, 600.0, "s", "time between blinks (stamps); 0: never blink");
  params.number("blink_duration_s", 0.15, 0.0, 5.0, "s", "how long a blink takes");
  params.number("gaze_timeout_s", 0.5, 0.0, 60.0, "s", "the gaze returns to the centre after the object is gone this long");
  params.number("gaze_smoothing", 0.5, 0.01, 1.0, "", "fraction of the way to the object's direction per head frame");
  params.text("snapshot_dir", std::string(""), "save the eyes as PNG here whenever the expressed emotion changes; empty: never");
  return conbe::rt::run_component("eyes", params, argc, argv, [](conbe::rt::Node& node) {
    const auto& pr = node.params();
    ce::EyesConfig cfg{pr.get_double("blink_period_s"), pr.get_double("blink_duration_s"),
                       pr.get_double("gaze_timeout_s"), pr.get_double("gaze_smoothing")};
    auto p = std::make_shared<EyesProcess>(EyesProcess{
        ce::EyesState(cfg),
        ce::EyeRenderer(static_cast<int>(pr.get_int("eye_width_px")), static_cast<int>(pr.get_int("eye_height_px"))),
        node.publisher<sensor_msgs::msg::Image>("eyes/image", conbe::rt::Qos::Sensor),
        read_windows(pr.get_section("windows")), pr.get_bool("display"), {}, {}, {}, {}, 0,
        pr.get_path("snapshot_dir"), std::nullopt});
    if (!p->snapshot_dir.empty()) std::filesystem::create_directories(p->snapshot_dir);
    if (p->display || !p->snapshot_dir.empty()) p->gui = ce::load_eye_gui();
    if (p->display) {
      const char* x = std::getenv("DISPLAY");
      const char* wayland = std::getenv("WAYLAND_DISPLAY");
      if ((x == nullptr || *x == '\0') && (wayland == nullptr || *wayland == '\0')) {
        throw conbe::rt::ConfigError("display: true needs a display, but $DISPLAY is empty (use display:=false for headless)");
      }
      for (const auto& w : p->windows) {
        p->gui->open_window(w.name, w.at_px, w.fullscreen);
        node.log().info("window '", w.name, "' open (", w.eye, ")");
      }
    }
    p->render_and_publish(builtin_interfaces::msg::Time{});
    p->show();

    node.subscribe<EmotionState>("emotion", conbe::rt::Qos::State, [p](const EmotionState& m) {
      const auto e = conbe::emotion_from_index(m.expressed());
      p->state.on_emotion(e, conbe::rt::to_seconds(m.frame().header().stamp()));
      if (!p->snapshot_dir.empty() && p->last_expressed != m.expressed()) p->render_and_publish(m.frame().header().stamp());
      else p->mark(m.frame().header().stamp());
      p->snapshot_if_changed(m);
    });
    node.subscribe<BehaviorState>("behavior", conbe::rt::Qos::State, [p](const BehaviorState& m) {
      p->state.on_target(target_of(m.selected()), conbe::rt::to_seconds(m.frame().header().stamp()));
      p->mark(m.frame().header().stamp());
    });
    node.subscribe<Features>("features/head", conbe::rt::Qos::Pipeline, [p, &node](const Features& f) {
      p->state.on_head_frame({blob_gaze(f.green(), f), blob_gaze(f.blue(), f), blob_gaze(f.flesh(), f)},
                             conbe::rt::to_seconds(f.frame().header().stamp()));
      p->mark(f.frame().header().stamp());
      node.set_value("published", static_cast<double>(p->published));
    });
    const auto refresh = std::chrono::nanoseconds(static_cast<int64_t>(1e9 / pr.get_double("refresh_hz")));
    if (p->display) node.every(refresh, [p] { p->show(); });
    const auto publish = std::chrono::nanoseconds(static_cast<int64_t>(1e9 / pr.get_double("publish_hz")));
    const auto republish = std::chrono::nanoseconds(static_cast<int64_t>(1e9 / pr.get_double("min_publish_hz")));
    // Headless with nobody reading eyes/image, nothing is drawn (the eyes' state still follows
    // every input): a subscriber gets a picture within min_publish_hz's period.
    const auto wanted = [p] { return p->display || p->pub.matched_subscribers() > 0; };
    node.every(publish, [p, wanted] {
      if (p->dirty && wanted()) p->render_and_publish(p->stamp);
    });
    node.every(republish, [p, wanted] {
      if (wanted()) p->render_and_publish(p->stamp);
    });
    node.set_status(conbe::rt::Health::Ok, p->display ? "running, windows open" : "running, headless");
  }, conbe::rt::with_interface(conbe::rt::NodeOptions::described(
         "The eye simulator of thesis 3.1.2: emotion, behavior and gaze -> eyes/image (and windows)"),
     declared_topics()));
}
