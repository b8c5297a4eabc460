// A component as a real process: bad configuration exits 2 with file, line and key; SIGTERM and
// SIGINT end it cleanly (exit 0); --help lists its parameters; a log into a closed pipe is not fatal
// (SIGPIPE); a callback that never returns does not keep it from stopping (forced exit, stop hooks).
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"
#include "conbe/runtime/node.hpp"

#include <DiagnosticArray.h>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <regex>
#include <thread>
#include <vector>

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::Process;

TEST(NodeProcess, MonitorRejectsABadDdsConfigWithFileLineAndKey) {
  conbe::testing::TempDir dir;
  const std::string file = dir.write("dds.yaml", "domain_id: 300\n");
  Process p({bin("conbe-monitor"), "--dds", file, "list"});
  EXPECT_EQ(p.wait(20s), 2);
  EXPECT_NE(p.output().find("dds.yaml:1: key 'domain_id': expected a number in [0, 232], got '300'"), std::string::npos)
      << p.output();
}

TEST(NodeProcess, StopsCleanlyOnSigtermAndSigint) {
  for (int sig : {SIGTERM, SIGINT}) {
    Process p({bin("conbe-monitor"), "hz", "nothing_here"});
    std::this_thread::sleep_for(1s);
    ASSERT_TRUE(p.running()) << p.output();
    p.signal(sig);
    EXPECT_EQ(p.wait(10s), 0) << p.output();
  }
}

TEST(NodeProcess, ALogIntoAClosedPipeIsNotFatal) {
  // The component's stdout and stderr are a pipe whose reader is gone (a SIGKILLed launcher): the
  // line it logs at SIGTERM gets EPIPE, and it still stops in order, exit 0 (SIGPIPE would be 141).
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const std::string exe = bin("conbe-test-talker");
  const std::string domain = "ROS_DOMAIN_ID=" + std::to_string(conbe::testing::unique_domain_id());
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    putenv(const_cast<char*>(domain.c_str()));
    execl(exe.c_str(), exe.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  close(fds[0]);  // the reader goes away
  std::this_thread::sleep_for(2s);  // its participant is up (not asserted: only that it survives)
  kill(pid, SIGTERM);
  int status = 0;
  for (int i = 0; i < 2000 && waitpid(pid, &status, WNOHANG) == 0; ++i) std::this_thread::sleep_for(10ms);
  if (waitpid(pid, &status, WNOHANG) == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "did not stop";
  }
  EXPECT_FALSE(WIFSIGNALED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
}

TEST(NodeProcess, ACallbackThatNeverReturnsDoesNotKeepItFromStopping) {
  // The first timer callback blocks for 10 minutes; SIGTERM arrives meanwhile. With a stop timeout of
  // 1 s the runtime forces the exit (code 3) after running the stop hooks.
  Process p({bin("conbe-test-talker"), "hang_s:=600"}, {{"CONBE_STOP_TIMEOUT_S", "1"}});
  ASSERT_TRUE(p.wait_for_output("hanging in a callback", 20s)) << p.output();
  p.signal(SIGTERM);
  EXPECT_EQ(p.wait(60s), 3) << p.output();
  EXPECT_NE(p.output().find("talker stop hook ran"), std::string::npos) << p.output();
  EXPECT_NE(p.output().find("forcing the exit"), std::string::npos) << p.output();
}

// A component that ends sends its last status: the value set just before it ends reaches a
// subscriber of /diagnostics in a status marked final (issue 13: a replay's last counts were lost
// when it ended before its next 1 s heartbeat).
TEST(NodeProcess, AComponentThatEndsSendsItsFinalDiagnostics) {
  ::setenv("ROS_DOMAIN_ID", std::to_string(conbe::testing::unique_domain_id()).c_str(), 1);
  conbe::rt::NodeOptions options;
  options.install_signal_handlers = false;
  options.heartbeat = false;
  char name[] = "observer";
  char* argv[] = {name, nullptr};
  conbe::rt::Node observer("observer", conbe::rt::Parameters{}, 1, argv, options);
  std::mutex mutex;
  std::vector<std::map<std::string, std::string>> talker_statuses;
  observer.subscribe<diagnostic_msgs::msg::DiagnosticArray>(
      "/diagnostics", conbe::rt::Qos::Diagnostics, [&](const diagnostic_msgs::msg::DiagnosticArray& a) {
        for (const auto& status : a.status()) {
          if (status.name() != "talker") continue;
          std::map<std::string, std::string> values;
          for (const auto& kv : status.values()) values[kv.key()] = kv.value();
          std::lock_guard lock(mutex);
          talker_statuses.push_back(values);
        }
      });
  std::thread spinner([&] { observer.spin(); });
  Process talker({bin("conbe-test-talker"), "last_words:=goodbye"});
  const auto code = talker.wait(60s);
  // Delivered before the talker's participant went (acknowledged); give the observer's own
  // thread a moment to take it.
  bool heard = false;
  for (int i = 0; i < 100 && !heard; ++i) {
    {
      std::lock_guard lock(mutex);
      for (const auto& v : talker_statuses)
        heard = heard || (v.count("last_words") && v.at("last_words") == "goodbye" && v.count("final") && v.at("final") == "true");
    }
    if (!heard) std::this_thread::sleep_for(20ms);
  }
  observer.shutdown();
  spinner.join();
  EXPECT_EQ(code, 0) << talker.output();
  EXPECT_TRUE(heard) << "no final status with last_words=goodbye (" << talker_statuses.size() << " statuses of the talker)\n"
                     << talker.output();
}

// Issue 13: a reader whose thread is busy for longer than its history's depth (Pipeline: 32) loses
// the oldest samples without Fast DDS counting them as lost; the runtime counts them from the
// writer's sequence numbers ("skipped" in the samples line). The count equals the steps the listener
// never heard: the talker numbers its steps 0, 1, 2..., one sample each.
// The per-stage latency of the chain: every writer whose samples carry a frame reports the frame's
// age when it published, once per frame (a resend is no new latency), in its diagnostics and in its
// last log line; samples that name no published frame (source_publish_time_ns 0, the talker's
// EmotionStates) are not measured.
TEST(NodeProcess, AWriterOfFramedSamplesReportsTheFramesAgeAtPublish) {
  Process talker({bin("conbe-test-talker"), "rate_hz:=50", "frame_age_ms:=40"});
  Process monitor({bin("conbe-monitor"), "echo", "/diagnostics", "--json"});
  ASSERT_TRUE(monitor.wait_for_output("frame_age rt/conbe/motivation", 60s)) << monitor.output() << talker.output();
  talker.signal(SIGINT);
  ASSERT_EQ(talker.wait(20s), 0) << talker.output();
  monitor.signal(SIGINT);
  monitor.wait(20s);
  const std::string out = talker.output();
  static const std::regex published(R"(published rt/conbe/motivation=(\d+))");
  static const std::regex ages(R"(frame ages at publish: rt/conbe/motivation p50=(\d+)us p99=(\d+)us max=(\d+)us n=(\d+))");
  std::smatch p, a;
  ASSERT_TRUE(std::regex_search(out, p, published)) << out;
  ASSERT_TRUE(std::regex_search(out, a, ages)) << out;
  EXPECT_EQ(2 * std::stoull(a[4].str()), std::stoull(p[1].str())) << "each frame measured once, its resend not";
  EXPECT_GT(std::stoull(p[1].str()), 0u);
  // Its frames were published 40 ms before the talker published what derives from them.
  EXPECT_GE(std::stoull(a[1].str()), 40'000u) << out;
  EXPECT_GE(std::stoull(a[2].str()), std::stoull(a[1].str()));
  EXPECT_EQ(out.find("frame ages at publish: rt/conbe/emotion"), std::string::npos) << "its frames were never published";
  EXPECT_EQ(monitor.output().find("frame_age rt/conbe/emotion"), std::string::npos) << monitor.output();
}

namespace {

/// What a listener heard of a 500 Hz talker while its callback hung for `hang` (then 40 more
/// steps): every step it printed, the steps it never heard, and its last log line's counts of the
/// topic (received, lost, skipped).
struct HangOutcome {
  std::vector<uint64_t> steps;
  uint64_t never_heard = 0;
  uint64_t received = 0, lost = 0, skipped = 0;
};

HangOutcome listen_through_a_hang(std::chrono::milliseconds hang, std::vector<std::string> listener_args = {}) {
  HangOutcome o;
  conbe::testing::TempDir dir;
  const std::string hang_file = dir.file("hang");
  Process talker({bin("conbe-test-talker"), "rate_hz:=500"});
  std::vector<std::string> args{bin("conbe-test-listener"), "hang_file:=" + hang_file};
  args.insert(args.end(), listener_args.begin(), listener_args.end());
  Process listener(args);
  EXPECT_TRUE(listener.wait_for_output("heard step", 60s)) << listener.output();
  std::ofstream(hang_file).put('x');
  EXPECT_TRUE(listener.wait_for_output("hanging in a callback", 20s)) << listener.output();
  std::this_thread::sleep_for(hang);
  std::filesystem::remove(hang_file);
  auto steps_heard = [&listener] {
    std::vector<uint64_t> steps;
    static const std::regex heard(R"(heard step (\d+))");
    const std::string out = listener.output();
    for (auto it = std::sregex_iterator(out.begin(), out.end(), heard); it != std::sregex_iterator(); ++it)
      steps.push_back(std::stoull((*it)[1].str()));
    return steps;
  };
  const uint64_t at_hang = steps_heard().back();
  EXPECT_TRUE(conbe::testing::wait_until([&] { return steps_heard().back() > at_hang + 40; }, 60s)) << listener.output();
  listener.signal(SIGINT);
  EXPECT_EQ(listener.wait(20s), 0) << listener.output();
  o.steps = steps_heard();
  for (size_t i = 1; i < o.steps.size(); ++i) {
    EXPECT_GT(o.steps[i], o.steps[i - 1]) << "steps out of order";
    if (o.steps[i] > o.steps[i - 1]) o.never_heard += o.steps[i] - o.steps[i - 1] - 1;
  }
  static const std::regex summary(R"(received \S*emotion=(\d+) lost=(\d+) skipped=(\d+))");
  std::smatch m;
  const std::string out = listener.output();
  EXPECT_TRUE(std::regex_search(out, m, summary)) << out;
  if (!m.empty()) {
    o.received = std::stoull(m[1].str());
    o.lost = std::stoull(m[2].str());
    o.skipped = std::stoull(m[3].str());
  }
  return o;
}

}  // namespace

TEST(NodeProcess, SamplesAReaderNeverTookAreCountedAsSkipped) {
  // 500 Hz: over a 3 s hang about 1500 samples, far beyond what the reader's history (32) and
  // Fast DDS's buffers on the way hold (at 100 Hz, 300 samples sometimes all arrived: 2 runs in 3).
  const HangOutcome o = listen_through_a_hang(3s);
  EXPECT_GT(o.never_heard, 0u) << "the hang lost nothing: the test proves nothing";
  EXPECT_EQ(o.skipped, o.never_heard);
  EXPECT_EQ(o.received, o.steps.size());
}

TEST(NodeProcess, DeepReceiveBuffersKeepWhatCameWhileTheSpinThreadWasBusy) {
  // The spin thread blocked for 0.5 s (a timer), the DDS threads receiving: ~250 samples go into
  // the reader's history. With its default depth (32) most are overwritten, counted as skipped;
  // with conbe-record's buffering (NodeOptions::deep_receive_buffers) none is.
  const HangOutcome plain = listen_through_a_hang(500ms, {"hang_in_timer:=true"});
  EXPECT_GT(plain.skipped, 0u) << "the hang lost nothing: the test proves nothing";
  EXPECT_EQ(plain.skipped, plain.never_heard);
  const HangOutcome deep = listen_through_a_hang(500ms, {"hang_in_timer:=true", "--deep-receive-buffers"});
  EXPECT_EQ(deep.never_heard, 0u);
  EXPECT_EQ(deep.lost + deep.skipped, 0u);
  EXPECT_EQ(deep.received, deep.steps.size());
}

// A recorder announces what it records (NodeOptions::records), and conbe-monitor list shows it: the
// reason a replay holds its first frame until that recorder's readers matched.
TEST(NodeProcess, TheMonitorShowsWhatARecorderRecords) {
  conbe::testing::TempDir dir;
  Process recorder({bin("conbe-record"), "-o", dir.file("run.mcap"), "--topics", "features/*", "/diagnostics"});
  ASSERT_TRUE(recorder.wait_for_output("recording to", 30s)) << recorder.output();
  Process list({bin("conbe-monitor"), "list", "--wait", "3"});
  ASSERT_EQ(list.wait(60s), 0) << list.output();
  EXPECT_NE(list.output().find("pid " + std::to_string(recorder.pid()) + "  unchecked: this monitor runs without security (no certificate); records /conbe/features/*, /diagnostics\n"),
            std::string::npos)
      << list.output();
  EXPECT_EQ(recorder.stop(), 0) << recorder.output();
}

// A peer silent longer than its lease (4 s; stopped here) is dropped, and a node says whom it lost
// and why; once the peer speaks again discovery finds it again and its samples flow as before.
TEST(NodeProcess, APeerSilentLongerThanItsLeaseIsReportedLostAndHeardAgain) {
  Process talker({bin("conbe-test-talker")});
  Process echo({bin("conbe-monitor"), "echo", "/conbe/emotion", "--json"});
  const auto samples = [&echo] {
    const std::string out = echo.output();
    long n = 0;
    for (size_t at = out.find("\n{"); at != std::string::npos; at = out.find("\n{", at + 1)) ++n;
    return n;
  };
  ASSERT_TRUE(conbe::testing::wait_until([&] { return samples() > 0; }, 30s)) << echo.output() << talker.output();
  talker.signal(SIGSTOP);
  const bool lost = echo.wait_for_output("lost talker (pid " + std::to_string(talker.pid()) + " on ", 30s);
  talker.signal(SIGCONT);
  ASSERT_TRUE(lost) << echo.output();
  EXPECT_NE(echo.output().find(": nothing heard from it for its lease of 4 s"), std::string::npos) << echo.output();
  const long before = samples();
  EXPECT_TRUE(conbe::testing::wait_until([&] { return samples() > before + 5; }, 30s)) << echo.output();
  EXPECT_EQ(talker.stop(), 0) << talker.output();
  EXPECT_EQ(echo.stop(), 0) << echo.output();
}
