#pragma once
// The test's own participant, spun on a thread: publishers for what the process under test reads,
// and the samples it publishes, collected under a lock.
#include "conbe/runtime/node.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace conbe::testing {

class TestNode {
 public:
  /// `options`: what the test's participant announces (a recorder's NodeOptions::records).
  explicit TestNode(const std::string& name, rt::NodeOptions options = {}) : name_(name) {
    std::vector<std::string> args{name};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    options.install_signal_handlers = false;
    options.heartbeat = false;
    node_ = std::make_unique<rt::Node>(name, rt::Parameters{}, static_cast<int>(argv.size()), argv.data(), options);
  }
  ~TestNode() {
    node_->shutdown();
    if (spinner_.joinable()) spinner_.join();
  }
  void start() { spinner_ = std::thread([this] { node_->spin(); }); }
  rt::Node& node() { return *node_; }

  /// Collects every sample of `topic` into `out` (guarded by this node's mutex).
  template <class T> void collect(const std::string& topic, rt::Qos qos, std::vector<T>& out) {
    node_->subscribe<T>(topic, qos, [this, &out](const T& m) {
      std::lock_guard lock(mutex_);
      out.push_back(m);
      cv_.notify_all();
    });
  }
  /// Waits until `done()` (called under the lock) holds.
  template <class F> bool wait(std::chrono::milliseconds timeout, F done) {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, timeout, done);
  }
  std::mutex& mutex() { return mutex_; }

  /// Waits until a participant other than this one publishes `dds_topic`.
  bool wait_for_publisher(const std::string& dds_topic, std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      for (const auto& e : node_->endpoints()) {
        if (e.topic == dds_topic && e.is_publisher && e.participant != name_) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

 private:
  std::string name_;
  std::unique_ptr<rt::Node> node_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::thread spinner_;
};

}  // namespace conbe::testing
