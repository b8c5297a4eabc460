// conbe-bench-robot: the whole robot on the embedded default (bringup/sim.yaml), measured.
//   conbe-bench-robot [DATASET] [--secure] [--decode reduced] [--read-ahead N]   (default: build/datasets/condition1)
//   --secure: the same, secured (conbe-launch secure:=true: DDS Security, issue 17; docs/security.md)
//   --decode reduced: replay decodes the cameras' JPEG frames at the working size (replay.decode)
//   --read-ahead N: frames each camera decodes ahead on its own thread (replay.read_ahead; 0: on
//   replay's spin thread when due)
// 1. Real time, 30 fps, both cameras: frame -> goal-on-the-bus latency p50/p99 (each frame counted
//    once, at the first SYNC_WRITE carrying a goal derived from it; the bus wire time is excluded
//    and reported apart), CPU of all processes together, their total RSS and PSS, and the time from
//    launch to the first frame-derived goal on the bus.
// 2. Lockstep: frames per second of the whole chain, and the speed-up over real time.
//    Beside it, the per-stage breakdown: the frame's age when each stage published what it derived
//    from it (each component's "frame ages at publish" line, from the FrameRef stamps).
// 3. The anchor, in the same run: the raw Fast DDS round trip between two processes.
// Numbers are printed, never asserted.
#include "conbe/testing/proc_stats.hpp"
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"
#include "conbe/runtime/command_line.hpp"

#include <CLI/CLI.hpp>

#include <dirent.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::Process;

namespace {

int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/// The wall time (ns since the epoch) of the first log line of `output` that holds `marker`: the
/// runtime's lines start "YYYY-mm-ddTHH:MM:SS.mmmZ" (UTC), after "name | " for a component's. 0: none.
int64_t logged_at_ns(const std::string& output, const std::string& marker) {
  const auto at = output.find(marker);
  if (at == std::string::npos) return 0;
  const auto line_start = output.rfind('\n', at);
  const std::string line = output.substr(line_start == std::string::npos ? 0 : line_start + 1, at);
  std::smatch m;
  static const std::regex stamp(R"((\d{4})-(\d{2})-(\d{2})T(\d{2}):(\d{2}):(\d{2})\.(\d{3})Z)");
  if (!std::regex_search(line, m, stamp)) return 0;
  std::tm t{};
  t.tm_year = std::stoi(m[1]) - 1900;
  t.tm_mon = std::stoi(m[2]) - 1;
  t.tm_mday = std::stoi(m[3]);
  t.tm_hour = std::stoi(m[4]);
  t.tm_min = std::stoi(m[5]);
  t.tm_sec = std::stoi(m[6]);
  return static_cast<int64_t>(timegm(&t)) * 1'000'000'000 + std::stoll(m[7]) * 1'000'000;
}

/// What one of the launcher's components cost over the measured window.
struct ProcessCost {
  std::string name;
  double cpu_s;
  long rss_kb;
  long pss_kb;
};

/// The executable's name, as the kernel keeps it (/proc/PID/comm, at most 15 characters).
std::string process_name(pid_t pid) {
  std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  std::getline(comm, name);
  return name.empty() ? std::to_string(pid) : name;
}

/// Every process whose parent is `parent` (the launcher's components).
std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> out;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state;
    pid_t ppid;
    rest >> state >> ppid;
    if (ppid == parent) out.push_back(std::stoi(name));
  }
  return out;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
}

struct Latency {
  std::vector<double> per_frame_ms;
  int64_t first_write_ns = 0;
};

/// The latency log of conbe-hw-dynamixel: one row per (goal write, target) with the frame's
/// publication time; a frame counts once, at its first write.
Latency read_latency(const std::string& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::map<int64_t, int64_t> first_write;  // source_publish_time_ns -> first write_time_ns
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string seq, published, written;
    std::getline(row, seq, ',');
    std::getline(row, published, ',');
    std::getline(row, written, ',');
    if (published.empty() || written.empty()) continue;
    const int64_t p = std::stoll(published), w = std::stoll(written);
    auto [it, inserted] = first_write.emplace(p, w);
    if (!inserted) it->second = std::min(it->second, w);
  }
  Latency out;
  for (const auto& [p, w] : first_write) {
    out.per_frame_ms.push_back(static_cast<double>(w - p) * 1e-6);
    out.first_write_ns = out.first_write_ns == 0 ? w : std::min(out.first_write_ns, w);
  }
  return out;
}

struct StageAge {
  std::string component, topic;
  double p50_us = 0, p99_us = 0;
  long samples = 0;
};

/// A hand-camera frame's path: replay -> dopamine -> motivation -> cognition -> emotion -> behavior ->
/// motion (motion/applied, once per frame), then the bus.
const std::vector<std::string> kChain = {"features/hand", "dopamine", "motivation", "factors", "emotion", "behavior",
                                         "motion/applied"};

bool on_chain(const StageAge& s) { return std::find(kChain.begin(), kChain.end(), s.topic) != kChain.end(); }

/// Every "[component] INFO  frame ages at publish: TOPIC p50=Aus p99=Bus max=Cus n=N; ..." line of
/// the launch's output, in the chain's order (stages beside it after it).
std::vector<StageAge> stage_ages(const std::string& output) {
  static const std::regex line(R"(\[(\S+)\] \S+\s+frame ages at publish: ([^\n]*))");
  static const std::regex entry(R"(rt/conbe/(\S+) p50=(\d+)us p99=(\d+)us max=\d+us n=(\d+))");
  std::vector<StageAge> out;
  for (auto l = std::sregex_iterator(output.begin(), output.end(), line); l != std::sregex_iterator(); ++l) {
    const std::string entries = (*l)[2].str();
    for (auto e = std::sregex_iterator(entries.begin(), entries.end(), entry); e != std::sregex_iterator(); ++e)
      out.push_back({(*l)[1].str(), (*e)[1].str(), std::stod((*e)[2].str()), std::stod((*e)[3].str()),
                     std::stol((*e)[4].str())});
  }
  auto rank = [](const StageAge& s) {
    return static_cast<size_t>(std::find(kChain.begin(), kChain.end(), s.topic) - kChain.begin());
  };
  std::stable_sort(out.begin(), out.end(), [&rank](const StageAge& a, const StageAge& b) { return rank(a) < rank(b); });
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dataset = std::string(CONBE_BUILD_DIR) + "/datasets/condition1";
  conbe::rt::CommandLine cli("conbe-bench-robot",
                             "The whole robot (bringup/sim.yaml): frame->bus latency, CPU, memory, launch to first goal, lockstep rate");
  cli.app().add_option("dataset", dataset, "dataset folder (default: the bundled condition1)")->check(CLI::ExistingDirectory);
  bool secure = false;
  cli.app().add_flag("--secure", secure, "both runs secured (conbe-launch secure:=true)");
  std::string decode = "full";
  cli.app()
      .add_option("--decode", decode, "replay.decode: full (the thesis's path) or reduced (JPEG at the working size)")
      ->check(CLI::IsMember({"full", "reduced"}));
  int read_ahead = -1;
  cli.app()
      .add_option("--read-ahead", read_ahead, "replay.read_ahead: frames decoded ahead per camera (default: the config's)")
      ->check(CLI::Range(0, 8));
  if (const auto exit_code = cli.parse(argc, argv)) return *exit_code;
  std::vector<std::string> launch_args;
  if (read_ahead >= 0) launch_args.push_back("replay.read_ahead:=" + std::to_string(read_ahead));
  if (secure) launch_args.push_back("secure:=true");
  if (decode != "full") launch_args.push_back("replay.decode:=" + decode);
  const std::string launch_file = std::string(CONBE_SOURCE_DIR) + "/bringup/sim.yaml";
  conbe::testing::TempDir dir;
  setenv("ROS_DOMAIN_ID", std::to_string(conbe::testing::unique_domain_id()).c_str(), 1);

  // 1. Real time.
  const int64_t launch_ns = wall_ns();
  auto launch = [&](std::vector<std::string> argv) {
    argv.insert(argv.begin(), {bin("conbe-launch"), launch_file});
    argv.insert(argv.end(), launch_args.begin(), launch_args.end());
    return Process(argv);
  };
  Process live = launch({"--run-dir", dir.file("live"), "dataset:=" + dataset, "bridge.bind_port:=0",
                         "hw_dynamixel.latency_log:=" + dir.file("latency.csv")});
  // Measure over the middle of the run: from 5 s after launch for 10 s.
  std::this_thread::sleep_for(5s);
  const auto components = children_of(live.pid());
  std::map<pid_t, double> cpu0_s;
  for (pid_t p : components) cpu0_s[p] = conbe::testing::cpu_seconds(p);
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(10s);
  double cpu_s = 0;
  long rss_kb = 0, pss_kb = 0;
  const double measured_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<ProcessCost> costs;
  for (pid_t p : components) {
    ProcessCost c{process_name(p), conbe::testing::cpu_seconds(p) - cpu0_s[p],
                  std::max(0L, conbe::testing::memory_kb(p, "Rss")), std::max(0L, conbe::testing::memory_kb(p, "Pss"))};
    cpu_s += c.cpu_s;
    rss_kb += c.rss_kb;
    pss_kb += c.pss_kb;
    costs.push_back(std::move(c));
  }
  std::sort(costs.begin(), costs.end(), [](const ProcessCost& a, const ProcessCost& b) { return a.cpu_s > b.cpu_s; });
  const double cpu_percent = 100.0 * cpu_s / measured_s;
  const auto live_code = live.wait(120s);
  const Latency lat = read_latency(dir.file("latency.csv"));
  const std::vector<StageAge> stages = stage_ages(live.output());

  // 2. Lockstep, as fast as the chain goes.
  const auto lock_start = std::chrono::steady_clock::now();
  Process lockstep = launch({"--run-dir", dir.file("lockstep"), "dataset:=" + dataset, "bridge.bind_port:=0",
                             "replay.mode:=lockstep"});
  const auto lock_code = lockstep.wait(300s);
  const std::string out = lockstep.output();
  const auto done = out.find("done: ");
  const long frames = done == std::string::npos ? 0 : std::atol(out.c_str() + done + 6);
  const double lock_total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - lock_start).count();
  // The chain's own time: from replay's first frame ("playing") to its "done:", logged once motion
  // applied the last frame (the window drained). The first to the last frame-derived goal on the
  // bus, measured before, left out the frames before the first goal and those after the last one
  // that changed a goal: it gave 26x where the run took 13x.
  const double chain_s =
      static_cast<double>(logged_at_ns(out, "[replay] INFO  done: ") - logged_at_ns(out, "[replay] INFO  playing '")) * 1e-9;

  // 3. The anchor.
  Process anchor({bin("conbe-bench-pingpong"), "3000"});
  anchor.wait(300s);

  // SYNC_WRITE of the goal block (position, speed, torque limit: 6 bytes) to 9 servos at 1 Mbps,
  // 10 bit times per byte: the wire time the latency above leaves out.
  const double sync_write_bytes = 8 + 9 * 7;
  const double wire_ms = sync_write_bytes * 10.0 / 1e6 * 1e3;

  std::string args;
  for (const auto& a : launch_args) args += " " + a;
  std::printf("whole robot, bringup/sim.yaml%s, dataset %s\n", args.c_str(), dataset.c_str());
  std::printf("real time (30 fps, head + hand cameras), launch exit %d:\n", live_code.value_or(-1));
  std::printf("  frame -> goal on the bus   p50 %.2f ms   p99 %.2f ms   (%zu frames; bus wire time excluded:"
              " SYNC_WRITE of 9 goals = %.2f ms at 1 Mbps)\n",
              quantile(lat.per_frame_ms, 0.5), quantile(lat.per_frame_ms, 0.99), lat.per_frame_ms.size(), wire_ms);
  std::printf("  per stage: a hand frame's age when each stage published what it derived from it (p50 / p99, and the"
              " p50 added by the stage)\n");
  double previous_p50_us = 0;
  for (const StageAge& s : stages) {
    if (!on_chain(s)) continue;
    std::printf("    %-13s %-20s p50 %7.0f us  p99 %7.0f us  (+%5.0f us)  %ld frames\n", s.component.c_str(),
                s.topic.c_str(), s.p50_us, s.p99_us, s.p50_us - previous_p50_us, s.samples);
    previous_p50_us = s.p50_us;
  }
  if (!lat.per_frame_ms.empty())
    std::printf("    %-13s %-20s p50 %7.0f us  p99 %7.0f us  (+%5.0f us)  %zu frames\n", "hw_dynamixel", "bus (SYNC_WRITE)",
                quantile(lat.per_frame_ms, 0.5) * 1e3, quantile(lat.per_frame_ms, 0.99) * 1e3,
                quantile(lat.per_frame_ms, 0.5) * 1e3 - previous_p50_us, lat.per_frame_ms.size());
  std::printf("  beside the chain (joint_targets: also the min-rate resends, which carry the newest input's frame)\n");
  for (const StageAge& s : stages)
    if (!on_chain(s))
      std::printf("    %-13s %-20s p50 %7.0f us  p99 %7.0f us  %ld frames\n", s.component.c_str(), s.topic.c_str(),
                  s.p50_us, s.p99_us, s.samples);
  std::printf("  CPU of all %zu processes together: %.1f %% of one core\n", components.size(), cpu_percent);
  for (const ProcessCost& c : costs)
    std::printf("    %-22s CPU %5.1f %%   RSS %6.1f MB   PSS %6.1f MB\n", c.name.c_str(), 100.0 * c.cpu_s / measured_s,
                static_cast<double>(c.rss_kb) / 1024.0, static_cast<double>(c.pss_kb) / 1024.0);
  std::printf("  memory of all processes: RSS %.1f MB (PSS %.1f MB, shared library pages counted once)\n",
              static_cast<double>(rss_kb) / 1024.0, static_cast<double>(pss_kb) / 1024.0);
  std::printf("  launch -> first frame-derived goal on the bus: %.2f s\n",
              lat.first_write_ns ? static_cast<double>(lat.first_write_ns - launch_ns) * 1e-9 : -1.0);
  // Where the start-up goes, from the launch's own log lines (millisecond stamps).
  const std::string live_out = live.output();
  const std::vector<std::pair<const char*, int64_t>> phases = {
      {"conbe-launch up, every component held and its declared topics read", logged_at_ns(live_out, "] INFO  started ")},
      {"the other components set up (replay starts after them)", logged_at_ns(live_out, "] INFO  started replay ")},
      {"replay's own start", logged_at_ns(live_out, "INFO  waiting for the pipeline")},
      {"replay's wait for the pipeline and every pair", logged_at_ns(live_out, "INFO  playing '")},
      {"the first frames' way to the first goal on the bus", lat.first_write_ns}};
  int64_t previous_ns = launch_ns;
  for (const auto& [phase, at_ns] : phases) {
    if (at_ns == 0) continue;
    std::printf("    %5.2f s  +%4.2f s  %s\n", static_cast<double>(at_ns - launch_ns) * 1e-9,
                static_cast<double>(at_ns - previous_ns) * 1e-9, phase);
    previous_ns = at_ns;
  }
  std::printf("lockstep (window 8, terminal topic motion/applied, as sim.yaml sets them), launch exit %d:\n", lock_code.value_or(-1));
  // The dataset runs at 30 fps per camera: frames / 2 / 30 seconds of robot time.
  const double dataset_s = static_cast<double>(frames) / 2.0 / 30.0;
  std::printf("  %ld frames (both cameras, %.1f s of dataset) through the chain in %.2f s: %.0f frames/s, %.1fx real time"
              " (%.2f s with start-up and shutdown)\n",
              frames, dataset_s, chain_s, static_cast<double>(frames) / chain_s, dataset_s / chain_s, lock_total_s);
  // hw_dynamixel's per-writer rate limit (issue 17) must not refuse what the chain sends even in lockstep.
  for (const auto* run : {&live, &lockstep}) {
    const std::string o = run->output();
    const auto at = o.rfind("targets_refused_rate=");
    std::printf("  %s: hw_dynamixel targets refused by the rate limit: %s\n", run == &live ? "real time" : "lockstep",
                at == std::string::npos ? "?" : o.substr(at + 21, o.find(' ', at) - at - 21).c_str());
  }
  std::printf("anchor (same run):\n%s", anchor.output().c_str());
  return 0;
}
