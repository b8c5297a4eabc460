// conbe-bench-pingpong: round trip between two processes through the component runtime, beside a
// raw Fast DDS ping-pong (same type, the runtime's own QoS: dds_entities.hpp) in the same run; and the RSS of an idle component
// beside the raw pong's, idle too.
//   conbe-bench-pingpong [SAMPLES]        (default 10000)
// The pong side is this same executable started as a child ("pong-runtime" / "pong-raw").
#include "conbe/process/child.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/runtime/command_line.hpp"
#include "conbe/testing/proc_stats.hpp"
#include "dds_entities.hpp"  // the runtime's QoS of a profile, for the raw anchor

#include <CLI/CLI.hpp>

#include <MotivationPubSubTypes.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using conbe_msgs::msg::Motivation;

namespace {

/// Waits for the answer to one ping.
class Mailbox {
 public:
  void deliver(uint64_t seq) {
    {
      std::lock_guard lock(mutex_);
      last_ = seq;
    }
    cv_.notify_one();
  }
  bool wait_for(uint64_t seq) {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, std::chrono::seconds(5), [&] { return last_ == seq; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  uint64_t last_ = UINT64_MAX;
};

struct Percentiles {
  double median_us, p99_us;
};

Percentiles summarise(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  return {us[us.size() / 2], us[static_cast<size_t>(static_cast<double>(us.size()) * 0.99)]};
}

// ---- through the runtime ----------------------------------------------------------------------

int runtime_pong(int argc, char** argv) {
  conbe::rt::Parameters params;
  return conbe::rt::run_component("pong", params, argc, argv, [](conbe::rt::Node& node) {
    auto pub = node.publisher<Motivation>("bench/pong", conbe::rt::Qos::Pipeline);
    node.subscribe<Motivation>("bench/ping", conbe::rt::Qos::Pipeline, [pub](const Motivation& m) { pub.publish(m); });
  });
}

std::vector<double> runtime_ping(int samples) {
  conbe::rt::NodeOptions options;
  options.install_signal_handlers = false;
  char name[] = "ping";
  char* argv[] = {name, nullptr};
  conbe::rt::Node node("ping", conbe::rt::Parameters{}, 1, argv, options);
  auto pub = node.publisher<Motivation>("bench/ping", conbe::rt::Qos::Pipeline);
  Mailbox box;
  node.subscribe<Motivation>("bench/pong", conbe::rt::Qos::Pipeline, [&box](const Motivation& m) { box.deliver(m.frame().seq()); });
  std::thread spinner([&node] { node.spin(); });
  std::vector<double> rtt_us;
  // Warm up until the pong answers, then measure.
  Motivation m;
  for (uint64_t seq = 0; rtt_us.size() < static_cast<size_t>(samples); ++seq) {
    m.frame().seq(seq);
    const auto start = Clock::now();
    pub.publish(m);
    if (!box.wait_for(seq)) continue;
    if (seq >= 200) rtt_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  node.shutdown();
  spinner.join();
  return rtt_us;
}

// ---- raw Fast DDS ------------------------------------------------------------------------------

struct RawEndpoints {
  fdds::DomainParticipant* participant = nullptr;
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reader = nullptr;
};

RawEndpoints raw_endpoints(const char* out_topic, const char* in_topic, fdds::DataReaderListener* listener) {
  const int domain = std::getenv("ROS_DOMAIN_ID") ? std::atoi(std::getenv("ROS_DOMAIN_ID")) : 0;
  RawEndpoints e;
  e.participant = fdds::DomainParticipantFactory::get_instance()->create_participant(domain, fdds::PARTICIPANT_QOS_DEFAULT);
  fdds::TypeSupport type;
  static_cast<std::shared_ptr<fdds::TopicDataType>&>(type) = std::make_shared<conbe_msgs::msg::MotivationPubSubType>();
  type.register_type(e.participant);
  auto* out = e.participant->create_topic(out_topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  auto* in = e.participant->create_topic(in_topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  // The runtime's own Pipeline QoS (heartbeats, NACK suppression included): the anchor differs from
  // the runtime's ping-pong in the runtime only.
  const fdds::DataWriterQos wq = conbe::rt::detail::writer_qos(conbe::rt::Qos::Pipeline);
  const fdds::DataReaderQos rq = conbe::rt::detail::reader_qos(conbe::rt::Qos::Pipeline);
  e.writer = e.participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)->create_datawriter(out, wq);
  e.reader = e.participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)->create_datareader(in, rq, listener);
  return e;
}

void delete_all(RawEndpoints& e) {
  e.participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(e.participant);
}

class RawListener : public fdds::DataReaderListener {
 public:
  explicit RawListener(std::function<void(Motivation&)> on_sample) : on_sample_(std::move(on_sample)) {}
  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data) on_sample_(sample_);
  }

 private:
  Motivation sample_;
  std::function<void(Motivation&)> on_sample_;
};

int raw_pong() {
  // SIGTERM ends it through sigwait: blocked before Fast DDS starts its threads, so they inherit it.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  fdds::DataWriter* writer = nullptr;
  RawListener listener([&writer](Motivation& m) { writer->write(&m); });
  RawEndpoints e = raw_endpoints("rt/bench/raw_pong", "rt/bench/raw_ping", &listener);
  writer = e.writer;
  int sig = 0;
  sigwait(&set, &sig);
  delete_all(e);
  return 0;
}

std::vector<double> raw_ping(int samples) {
  Mailbox box;
  RawListener listener([&box](Motivation& m) { box.deliver(m.frame().seq()); });
  RawEndpoints e = raw_endpoints("rt/bench/raw_ping", "rt/bench/raw_pong", &listener);
  std::vector<double> rtt_us;
  Motivation m;
  for (uint64_t seq = 0; rtt_us.size() < static_cast<size_t>(samples); ++seq) {
    m.frame().seq(seq);
    const auto start = Clock::now();
    e.writer->write(&m);
    if (!box.wait_for(seq)) continue;
    if (seq >= 200) rtt_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  delete_all(e);
  return rtt_us;
}

struct IdleMemory {
  double rss_mb, pss_mb, anonymous_mb;
};

IdleMemory idle_memory(pid_t pid) {
  const auto mb = [pid](const char* field) { return static_cast<double>(conbe::testing::memory_kb(pid, field)) / 1024.0; };
  return {mb("Rss"), mb("Pss"), mb("Anonymous")};
}

/// This executable again as the answering end `mode`; stopped (SIGTERM) when it goes.
conbe::process::Child spawn_self(const std::string& self, const char* mode) {
  conbe::process::SpawnOptions options;
  options.argv = {self, mode};
  options.parent_death_signal = SIGTERM;
  return conbe::process::Child(std::move(options));
}

}  // namespace

int main(int argc, char** argv) {
  int samples = 10000;
  conbe::rt::CommandLine cli("conbe-bench-pingpong", "Round trip of a reliable sample on this host: raw Fast DDS, then the conbe runtime");
  cli.app().add_option("samples", samples, "round trips per measurement (default 10000)")->check(CLI::Range(1, 100000000));
  auto* pong_runtime = cli.app().add_subcommand("pong-runtime", "the answering end through the runtime (started by the bench)");
  auto* pong_raw = cli.app().add_subcommand("pong-raw", "the answering end on raw Fast DDS (started by the bench)");
  if (const auto exit_code = cli.parse(argc, argv)) return *exit_code;
  if (pong_runtime->parsed()) return runtime_pong(1, argv);
  if (pong_raw->parsed()) return raw_pong();
  if (!std::getenv("ROS_DOMAIN_ID")) setenv("ROS_DOMAIN_ID", std::to_string(100 + getpid() % 100).c_str(), 1);
  const std::string self = std::filesystem::canonical("/proc/self/exe").string();

  auto raw = spawn_self(self, "pong-raw");
  const Percentiles r = summarise(raw_ping(samples));
  std::this_thread::sleep_for(std::chrono::seconds(2));
  // The idle component's anchor: the raw pong, idle now (one participant, the same reader and writer).
  const IdleMemory raw_idle = idle_memory(raw.pid());
  raw.stop(std::chrono::seconds(10));

  auto runtime_child = spawn_self(self, "pong-runtime");
  const pid_t runtime = runtime_child.pid();
  const Percentiles c = summarise(runtime_ping(samples));
  std::this_thread::sleep_for(std::chrono::seconds(2));
  // The pong component, idle now.
  const IdleMemory idle = idle_memory(runtime);
  runtime_child.stop(std::chrono::seconds(10));

  std::printf("ping-pong round trip, %d samples, reliable, same host\n", samples);
  std::printf("  raw Fast DDS     median %7.1f us   p99 %7.1f us\n", r.median_us, r.p99_us);
  std::printf("  conbe runtime    median %7.1f us   p99 %7.1f us   (overhead median %+.1f %%, p99 %+.1f %%)\n",
              c.median_us, c.p99_us, 100.0 * (c.median_us / r.median_us - 1.0), 100.0 * (c.p99_us / r.p99_us - 1.0));
  std::printf("idle component: RSS %.1f MB, PSS %.1f MB, anonymous %.1f MB (the rest of RSS is shared library pages)\n",
              idle.rss_mb, idle.pss_mb, idle.anonymous_mb);
  std::printf("  raw Fast DDS     RSS %.1f MB, PSS %.1f MB, anonymous %.1f MB (the raw pong, idle: one participant, its reader and writer)\n",
              raw_idle.rss_mb, raw_idle.pss_mb, raw_idle.anonymous_mb);
  return 0;
}
