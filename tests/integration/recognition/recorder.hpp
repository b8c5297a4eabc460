#pragma once
// An in-test DDS participant that records the recognition pipeline's outputs (dopamine, motivation,
// diagnostics) while real processes run.

#include "conbe/runtime/node.hpp"
#include "conbe/testing/process.hpp"

#include <chrono>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace conbe::testing {

class PipelineRecorder {
 public:
  PipelineRecorder() {
    setenv("ROS_DOMAIN_ID", std::to_string(unique_domain_id()).c_str(), 1);
    conbe::rt::NodeOptions options;
    options.install_signal_handlers = false;
    options.heartbeat = false;
    char name[] = "recorder";
    char* argv[] = {name, nullptr};
    node_ = std::make_unique<conbe::rt::Node>("recorder", conbe::rt::Parameters{}, 1, argv, options);
    node_->subscribe<conbe_msgs::msg::Dopamine>("dopamine", conbe::rt::Qos::Pipeline, [this](const conbe_msgs::msg::Dopamine& d) {
      std::lock_guard lock(mutex_);
      dopamine_.push_back(d);
    });
    node_->subscribe<conbe_msgs::msg::Motivation>("motivation", conbe::rt::Qos::Pipeline,
                                                  [this](const conbe_msgs::msg::Motivation& m) {
                                                    std::lock_guard lock(mutex_);
                                                    motivation_.push_back(m);
                                                  });
    node_->subscribe<diagnostic_msgs::msg::DiagnosticArray>(
        "/diagnostics", conbe::rt::Qos::Diagnostics, [this](const diagnostic_msgs::msg::DiagnosticArray& a) {
          std::lock_guard lock(mutex_);
          diagnostics_.push_back(a);
        });
    spinner_ = std::thread([this] { node_->spin(); });
  }
  ~PipelineRecorder() {
    node_->shutdown();
    spinner_.join();
  }

  /// Waits until publishers of every listed DDS topic ("rt/conbe/dopamine") from other participants
  /// are discovered.
  bool wait_for_publishers(const std::vector<std::string>& dds_topics, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto eps = node_->endpoints();
      bool all = true;
      for (const auto& t : dds_topics) {
        bool found = false;
        for (const auto& e : eps) found = found || (e.is_publisher && e.topic == t && e.participant != "recorder");
        all = all && found;
      }
      if (all) {
        std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let both sides match
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  void clear() {
    std::lock_guard lock(mutex_);
    dopamine_.clear();
    motivation_.clear();
    diagnostics_.clear();
  }
  std::vector<conbe_msgs::msg::Dopamine> dopamine() {
    std::lock_guard lock(mutex_);
    return dopamine_;
  }
  std::vector<conbe_msgs::msg::Motivation> motivation() {
    std::lock_guard lock(mutex_);
    return motivation_;
  }
  std::vector<diagnostic_msgs::msg::DiagnosticArray> diagnostics() {
    std::lock_guard lock(mutex_);
    return diagnostics_;
  }
  /// Waits until `count` motivation messages arrived.
  bool wait_for_motivation(std::size_t count, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (motivation().size() >= count) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

 private:
  std::unique_ptr<conbe::rt::Node> node_;
  std::thread spinner_;
  std::mutex mutex_;
  std::vector<conbe_msgs::msg::Dopamine> dopamine_;
  std::vector<conbe_msgs::msg::Motivation> motivation_;
  std::vector<diagnostic_msgs::msg::DiagnosticArray> diagnostics_;
};

}  // namespace conbe::testing
