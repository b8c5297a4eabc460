// conbe-launch as a real process, supervising small shell components that log what happens to them.
#include "conbe/launch/launch_file.hpp"
#include "conbe/launch/shm_cleaner.hpp"
#include "conbe/launch/wiring.hpp"
#include "conbe/runtime/topic_graph.hpp"
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/mount.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>
#include <utility>

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::Process;
using conbe::testing::started_pids;
using conbe::testing::wait_until;
using conbe::testing::TempDir;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

/// A component that logs "start NAME" and, on SIGTERM, "stop NAME", into EVENTS.
constexpr const char* kWellBehaved = R"(#!/bin/sh
trap 'echo "stop $NAME" >> "$EVENTS"; exit 0' TERM
echo "start $NAME $$" >> "$EVENTS"
echo "args: $*"
touch "$CONBE_READY_FILE"
while true; do sleep 0.05; done
)";

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}


class Launch : public ::testing::Test {
 protected:
  std::string script(const std::string& name, const std::string& text) {
    const std::string path = dir_.write(name, text);
    std::filesystem::permissions(path, std::filesystem::perms::owner_all);
    return path;
  }
  std::string component(const std::string& name, const std::string& exe, const std::string& extra = "") {
    // A shell script is no conbe component: it declares no topics (`interface: none`).
    return "  - name: " + name + "\n    executable: " + exe + "\n    interface: none\n    env: {NAME: " + name +
           ", EVENTS: " + events() + "}\n" + extra;
  }
  std::string events() const { return dir_.file("events.log"); }
  /// A listener SIGKILLed while its callback blocks (its peers' watchdogs never see its port die) is
  /// restarted and hears the talker again. `cleaned_meanwhile`: between the kill and the restart,
  /// /dev/shm is cleaned as another launcher's start or end cleans it.
  void expect_a_listener_killed_in_a_callback_hears_again(bool cleaned_meanwhile) {
    const std::string hang = dir_.file("hang");
    Process launch({bin("conbe-launch"),
                    launch_file("  - name: talker\n    executable: conbe-test-talker\n    overrides: [\"rate_hz:=50\"]\n"
                                "  - name: listener\n    executable: conbe-test-listener\n    restart: on-failure\n"
                                "    backoff_s: 0.2\n    overrides: [\"hang_file:=" + hang + "\"]\n",
                                "stop_timeout_s: 4\nready: notify\n")});
    ASSERT_TRUE(launch.wait_for_output("listener | ", 60s) && launch.wait_for_output("heard step", 60s)) << launch.output();
    std::ofstream(hang).put('x');
    ASSERT_TRUE(launch.wait_for_output("hanging in a callback", 20s)) << launch.output();
    const auto pids = started_pids(launch.output());
    ASSERT_TRUE(pids.count("listener")) << launch.output();
    const pid_t pid = pids.at("listener");
    if (cleaned_meanwhile) launch.signal(SIGSTOP);  // no reaping, no restart until the cleaning is done
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    std::filesystem::remove(hang);
    if (cleaned_meanwhile) {
      // Dead (a zombie nobody reaps yet): its locks are released, its mappings gone.
      const bool dead = wait_until([&] {
        std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
        std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
        const auto paren = text.rfind(')');
        return paren == std::string::npos || text.compare(paren, 3, ") Z") == 0;
      });
      [[maybe_unused]] const auto cleaned = conbe::launch::clean_zombie_shm();
      launch.signal(SIGCONT);
      ASSERT_TRUE(dead) << "the listener did not die";
    }
    ASSERT_TRUE(launch.wait_for_output("listener was killed by signal Killed: restart 1 of", 20s)) << launch.output();
    ASSERT_TRUE(wait_until([&] { return count(launch.output(), "started listener (pid") == 2; }, 20s)) << launch.output();
    const std::string new_pid = std::to_string(started_pids(launch.output()).at("listener"));
    EXPECT_TRUE(launch.wait_for_output("pid " + new_pid + " heard step", 30s))
        << "the restarted listener (pid " << new_pid << ") heard nothing\n" << launch.output();
    launch.stop(20s);
  }
  std::string launch_file(const std::string& components, const std::string& header = "stop_timeout_s: 2\nready: notify\n") {
    return dir_.write("launch.yaml", header + "components:\n" + components);
  }
  TempDir dir_;
};

}  // namespace

TEST_F(Launch, StartsInOrderAndStopsInReverseOrder) {
  const std::string exe = script("ok.sh", kWellBehaved);
  Process launch({bin("conbe-launch"),
                  launch_file(component("first", exe) + component("second", exe) + component("third", exe))});
  ASSERT_TRUE(wait_until([&] { return count(read_file(events()), "start") == 3; })) << launch.output();
  launch.signal(SIGTERM);
  EXPECT_EQ(launch.wait(20s), 0) << launch.output();
  // The events in the order they were written: every one present, each once.
  std::vector<std::string> order;
  std::istringstream lines(read_file(events()));
  for (std::string line; std::getline(lines, line);) order.push_back(line);
  using ::testing::StartsWith;  // "start NAME PID"
  EXPECT_THAT(order, ::testing::ElementsAre(StartsWith("start first "), StartsWith("start second "),
                                            StartsWith("start third "), "stop third", "stop second", "stop first"));
  EXPECT_THAT(launch.output(), HasSubstr("second | args:"));  // output is prefixed with the component's name
}

// start: parallel: every component at once, but one with `after:` once those are ready. `first`
// is ready only once the test lets it, after it saw `second` start beside it.
TEST_F(Launch, StartsInParallelButAComponentWithAfterOnceThoseAreReady) {
  const std::string well_behaved = script("ok.sh", kWellBehaved);
  const std::string release = dir_.file("release");
  const std::string held = script("held.sh", std::string(R"(#!/bin/sh
trap 'echo "stop $NAME" >> "$EVENTS"; exit 0' TERM
echo "start $NAME $$" >> "$EVENTS"
while [ ! -e ")") + release + R"(" ]; do sleep 0.05; done
echo "ready $NAME" >> "$EVENTS"
touch "$CONBE_READY_FILE"
while true; do sleep 0.05; done
)");
  Process launch({bin("conbe-launch"),
                  launch_file(component("first", held) + component("second", well_behaved) +
                                  component("third", well_behaved, "    after: [first]\n") +
                                  component("fourth", well_behaved, "    after: all\n"),
                              "stop_timeout_s: 2\nready: notify\nstart: parallel\n")});
  ASSERT_TRUE(wait_until([&] {
    const std::string e = read_file(events());
    return e.find("start first") != std::string::npos && e.find("start second") != std::string::npos;
  })) << launch.output();
  std::this_thread::sleep_for(500ms);  // time for a wrong start of third or fourth to show
  EXPECT_EQ(count(read_file(events()), "start"), 2) << read_file(events());
  std::ofstream(release).put('x');
  ASSERT_TRUE(wait_until([&] { return count(read_file(events()), "start") == 4; })) << launch.output();
  launch.signal(SIGTERM);
  EXPECT_EQ(launch.wait(20s), 0) << launch.output();
  const std::string e = read_file(events());
  EXPECT_LT(e.find("ready first"), e.find("start third")) << e;
  EXPECT_LT(e.find("ready first"), e.find("start fourth")) << e;
  // Stopped in reverse file order, as ever.
  EXPECT_LT(e.find("stop fourth"), e.find("stop third")) << e;
  EXPECT_LT(e.find("stop second"), e.find("stop first")) << e;
}

TEST_F(Launch, RestartsACrashedComponentWithBackoffThenFailsForGood) {
  const std::string crash = script("crash.sh", "#!/bin/sh\necho \"start $NAME\" >> \"$EVENTS\"\nexit 3\n");
  Process launch({bin("conbe-launch"),
                  launch_file(component("flaky", crash, "    ready: started\n    restart: on-failure\n    max_restarts: 2\n    backoff_s: 0.2\n"))});
  EXPECT_EQ(launch.wait(30s), 1) << launch.output();
  EXPECT_EQ(count(read_file(events()), "start flaky"), 3);
  const std::string out = launch.output();
  EXPECT_THAT(out, HasSubstr("flaky exited with code 3: restart 1 of 2 in 0.2 s"));
  EXPECT_THAT(out, HasSubstr("restart 2 of 2 in 0.4 s"));  // the delay doubles
  EXPECT_THAT(out, HasSubstr("component 'flaky' exited with code 3 and has no restarts left: it failed for good"));
}

// Each run of a component learns whether its failure is restarted (CONBE_RESTARTABLE): of two
// participants that never paired, only a restartable one leaves (components/runtime/src/pairing_watch.hpp).
TEST_F(Launch, EachRunOfAComponentIsToldWhetherItsFailureIsRestarted) {
  const std::string crash =
      script("crash.sh", "#!/bin/sh\necho \"start $NAME restartable=$CONBE_RESTARTABLE\" >> \"$EVENTS\"\nexit 3\n");
  {
    Process launch({bin("conbe-launch"), launch_file(component("flaky", crash,
                                                               "    ready: started\n    restart: on-failure\n"
                                                               "    max_restarts: 1\n    backoff_s: 0.05\n"))});
    EXPECT_EQ(launch.wait(30s), 1) << launch.output();
  }
  {
    Process launch({bin("conbe-launch"), launch_file(component("fragile", crash, "    ready: started\n    restart: never\n"))});
    EXPECT_EQ(launch.wait(30s), 1) << launch.output();
  }
  // The first run has a restart left, the second none; a never-restarted component never has one.
  EXPECT_EQ(read_file(events()),
            "start flaky restartable=1\nstart flaky restartable=0\nstart fragile restartable=0\n");
}

TEST_F(Launch, AConfigurationErrorIsNotRestarted) {
  // Exit code 2 (a bad parameter, a missing file): the same command fails the same way again.
  const std::string bad = script("bad.sh", "#!/bin/sh\necho \"start $NAME $$\" >> \"$EVENTS\"\nexit 2\n");
  Process launch({bin("conbe-launch"),
                  launch_file(component("misconfigured", bad, "    ready: started\n    restart: on-failure\n    backoff_s: 0.05\n"))});
  EXPECT_EQ(launch.wait(20s), 1) << launch.output();
  EXPECT_THAT(launch.output(), HasSubstr("component 'misconfigured' exited with code 2 (a configuration error: not restarted)"));
  EXPECT_EQ(count(read_file(events()), "start misconfigured"), 1);
}

TEST_F(Launch, AlwaysRestartsEvenACleanExit) {
  const std::string once = script("once.sh", "#!/bin/sh\necho \"start $NAME\" >> \"$EVENTS\"\nexit 0\n");
  Process launch({bin("conbe-launch"),
                  launch_file(component("again", once, "    ready: started\n    restart: always\n    max_restarts: 2\n    backoff_s: 0.05\n"))});
  EXPECT_EQ(launch.wait(30s), 0) << launch.output();
  EXPECT_EQ(count(read_file(events()), "start again"), 3);
}

TEST_F(Launch, SigkillOfTheLauncherLeavesNoChildRunning) {
  const std::string exe = script("ok.sh", kWellBehaved);
  Process launch({bin("conbe-launch"), launch_file(component("a", exe) + component("b", exe))});
  ASSERT_TRUE(wait_until([&] { return count(read_file(events()), "start") == 2; })) << launch.output();
  std::vector<pid_t> pids;
  std::istringstream lines(read_file(events()));
  for (std::string word, name; lines >> word >> name;) {
    pid_t pid = 0;
    lines >> pid;
    pids.push_back(pid);
  }
  ASSERT_EQ(pids.size(), 2u);
  launch.signal(SIGKILL);
  launch.wait(10s);
  for (pid_t pid : pids) EXPECT_TRUE(wait_until([pid] { return ::kill(pid, 0) != 0; })) << "pid " << pid << " survived";
  EXPECT_EQ(count(read_file(events()), "stop"), 2);  // each child got SIGTERM and shut down itself
}

TEST_F(Launch, AComponentThatCannotStartFailsTheLaunchClearly) {
  Process missing({bin("conbe-launch"), launch_file(component("ghost", "conbe-no-such-component"))});
  EXPECT_EQ(missing.wait(20s), 1);
  EXPECT_THAT(missing.output(), HasSubstr("component 'ghost': executable 'conbe-no-such-component' not found"));

  // A real component with a bad parameter: the launch fails before anything starts (its declared
  // topics cannot be read with those parameters) and says which one and why (exit code 2).
  const std::string params = dir_.write("bad.yaml", "no_such_parameter: 1\n");
  Process bad({bin("conbe-launch"), launch_file("  - name: monitor\n    executable: conbe-monitor\n    params: " +
                                                params + "\n    args: [hz, x]\n")});
  EXPECT_EQ(bad.wait(20s), 2) << bad.output();
  EXPECT_THAT(bad.output(), HasSubstr("key 'no_such_parameter': unknown key"));
  EXPECT_THAT(bad.output(), HasSubstr("component 'monitor': its declared topics: "));
  EXPECT_THAT(bad.output(), Not(HasSubstr("started monitor")));
}

TEST_F(Launch, ASubscribedTopicWithoutAPublisherInTheFileIsAWiringErrorBeforeAnythingStarts) {
  const std::string listener = "  - name: listener\n    executable: conbe-test-listener\n";
  const std::string file = launch_file(listener);
  Process unwired({bin("conbe-launch"), file});
  EXPECT_EQ(unwired.wait(30s), 2) << unwired.output();
  EXPECT_THAT(unwired.output(),
              HasSubstr(file + ": wiring: component 'listener' subscribes to emotion (conbe_msgs::msg::dds_::EmotionState_), "
                               "which no component of this launch file publishes;"));
  EXPECT_THAT(unwired.output(), HasSubstr("or list the topic under external_topics:"));
  EXPECT_THAT(unwired.output(), Not(HasSubstr("started listener")));

  // With its publisher in the file, or the topic declared as coming from outside, it starts.
  Process external({bin("conbe-launch"), launch_file(listener, "stop_timeout_s: 2\nready: notify\nexternal_topics: [emotion]\n")});
  EXPECT_TRUE(external.wait_for_output("started listener", 30s)) << external.output();
  external.stop(20s);
  Process wired({bin("conbe-launch"), launch_file("  - name: talker\n    executable: conbe-test-talker\n" + listener)});
  EXPECT_TRUE(wired.wait_for_output("heard step", 60s)) << wired.output();
  wired.stop(20s);
}

TEST_F(Launch, MalformedLaunchFileNamesFileLineAndKey) {
  const std::string file = dir_.write("broken.yaml", "components:\n  - name: a\n    executable: x\n    restart: sometimes\n");
  Process launch({bin("conbe-launch"), file});
  EXPECT_EQ(launch.wait(20s), 2);
  EXPECT_THAT(launch.output(), HasSubstr("broken.yaml:4: key 'components[0].restart': expected never, on-failure or always"));
}

TEST_F(Launch, OverridesGoToTheComponentsThatTakeThem) {
  const std::string exe = script("ok.sh", kWellBehaved);
  const std::string with = dir_.write("with.yaml", "dataset: default\n");
  const std::string without = dir_.write("without.yaml", "other: 1\n");
  Process launch({bin("conbe-launch"),
                  launch_file(component("replay", exe, "    params: " + with + "\n") +
                              component("other", exe, "    params: " + without + "\n")),
                  "dataset:=/data/c1", "other.other:=2"});
  ASSERT_TRUE(wait_until([&] { return count(launch.output(), "args:") == 2; })) << launch.output();
  EXPECT_THAT(launch.output(), HasSubstr("replay | args: --params " + with + " dataset:=/data/c1"));
  EXPECT_THAT(launch.output(), HasSubstr("other | args: --params " + without + " other:=2"));
  launch.stop();

  Process nobody({bin("conbe-launch"), launch_file(component("a", exe)), "nosuch:=1"});
  EXPECT_EQ(nobody.wait(20s), 2);
  EXPECT_THAT(nobody.output(), HasSubstr("no component of"));
}

TEST_F(Launch, KillsAComponentThatIgnoresSigtermAfterTheTimeout) {
  const std::string stubborn = script("stubborn.sh", "#!/bin/sh\ntrap '' TERM\necho \"start $NAME $$\" >> \"$EVENTS\"\n"
                                                     "while true; do sleep 0.05; done\n");
  Process launch({bin("conbe-launch"), launch_file(component("stubborn", stubborn, "    ready: started\n"), "stop_timeout_s: 0.5\n")});
  ASSERT_TRUE(wait_until([&] { return count(read_file(events()), "start") == 1; }));
  launch.signal(SIGINT);
  EXPECT_EQ(launch.wait(20s), 0) << launch.output();
  EXPECT_THAT(launch.output(), HasSubstr("stubborn did not stop within 0.5 s: SIGKILL"));
}

TEST(ShmCleaner, RemovesZombieSegmentsAndPortsButNotLiveOnes) {
  TempDir shm;
  for (const char* f : {"fastrtps_0123456789abcdef", "fastrtps_0123456789abcdef_el", "fastrtps_port7411",
                        "fastrtps_port7411_el", "sem.fastrtps_port7411_mutex", "fastrtps_fedcba9876543210",
                        "fastrtps_fedcba9876543210_el", "unrelated"})
    shm.write(f, "x");
  // A live process holds its segment's lock.
  const int fd = ::open(shm.file("fastrtps_fedcba9876543210_el").c_str(), O_RDWR);
  ASSERT_EQ(::flock(fd, LOCK_SH), 0);
  const auto result = conbe::launch::clean_zombie_shm(shm.path());
  ::close(fd);
  EXPECT_EQ(result.zombie_segments, 1);
  EXPECT_EQ(result.zombie_ports, 1);
  namespace fs = std::filesystem;
  EXPECT_FALSE(fs::exists(shm.file("fastrtps_0123456789abcdef")));
  EXPECT_FALSE(fs::exists(shm.file("sem.fastrtps_port7411_mutex")));
  EXPECT_TRUE(fs::exists(shm.file("fastrtps_fedcba9876543210")));
  EXPECT_TRUE(fs::exists(shm.file("unrelated")));
}

TEST(ShmCleaner, WhilePeersLiveOnlySegmentsGoNotPorts) {
  // After a crash the others still run and may have the dead listener's port mapped: it stays.
  TempDir shm;
  for (const char* f : {"fastrtps_0123456789abcdef", "fastrtps_0123456789abcdef_el", "fastrtps_port7411",
                        "fastrtps_port7411_el", "sem.fastrtps_port7411_mutex"})
    shm.write(f, "x");
  const auto result = conbe::launch::clean_zombie_shm(shm.path(), false);
  EXPECT_EQ(result.zombie_segments, 1);
  EXPECT_EQ(result.zombie_ports, 0);
  namespace fs = std::filesystem;
  EXPECT_FALSE(fs::exists(shm.file("fastrtps_0123456789abcdef")));
  EXPECT_TRUE(fs::exists(shm.file("fastrtps_port7411")));
  EXPECT_TRUE(fs::exists(shm.file("fastrtps_port7411_el")));
  EXPECT_TRUE(fs::exists(shm.file("sem.fastrtps_port7411_mutex")));
}

TEST(ShmCleaner, ADeadListenersPortThatALiveProcessStillMapsStays) {
  // /dev/shm is the machine's: at its start or end, a launcher may find the port of a listener that
  // died in another launcher's run, and the live writers of that run still have it mapped (they
  // write into it by name). Removed, the restarted listener would recreate it and hear nothing.
  TempDir shm;
  for (const char* f : {"fastrtps_port7411", "fastrtps_port7411_el", "sem.fastrtps_port7411_mutex"}) shm.write(f, "x");
  const int fd = ::open(shm.file("fastrtps_port7411").c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  void* mapped = ::mmap(nullptr, 1, PROT_READ, MAP_SHARED, fd, 0);
  ::close(fd);
  ASSERT_NE(mapped, MAP_FAILED);
  auto result = conbe::launch::clean_zombie_shm(shm.path());
  EXPECT_EQ(result.zombie_ports, 0);
  EXPECT_EQ(result.mapped_ports, 1);
  EXPECT_TRUE(std::filesystem::exists(shm.file("fastrtps_port7411")));
  EXPECT_TRUE(std::filesystem::exists(shm.file("fastrtps_port7411_el")));
  // Nobody maps it any more: it goes.
  ::munmap(mapped, 1);
  result = conbe::launch::clean_zombie_shm(shm.path());
  EXPECT_EQ(result.zombie_ports, 1);
  EXPECT_FALSE(std::filesystem::exists(shm.file("fastrtps_port7411")));
  EXPECT_FALSE(std::filesystem::exists(shm.file("sem.fastrtps_port7411_mutex")));
}

TEST_F(Launch, CleansSharedMemoryThatACrashedFastDdsProcessLeft) {
  // /dev/shm is the machine's, and tests running in parallel create, probe, clean and take port
  // numbers in it all the time; this test gets a /dev/shm of its own (a private tmpfs in a mount
  // namespace that its children inherit), so what it sees there is the victim's and the launcher's.
  if (geteuid() != 0) GTEST_SKIP() << "a private /dev/shm needs root (a mount namespace)";
  ASSERT_EQ(::unshare(CLONE_NEWNS), 0) << std::strerror(errno);
  ASSERT_EQ(::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr), 0) << std::strerror(errno);
  ASSERT_EQ(::mount("tmpfs", "/dev/shm", "tmpfs", MS_NOSUID | MS_NODEV, "mode=1777"), 0) << std::strerror(errno);
  auto shm_files = [] {
    std::set<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator("/dev/shm"))
      if (e.path().filename().string().find("fastrtps_") != std::string::npos) names.insert(e.path().filename().string());
    return names;
  };
  ASSERT_TRUE(shm_files().empty());
  // A real Fast DDS process killed with SIGKILL leaves its segment and its ports behind.
  {
    Process victim({bin("conbe-monitor"), "hz", "nothing"});
    ASSERT_TRUE(wait_until([&] {
      const auto files = shm_files();
      // Its segment's lock (made after the segment) and a port: its transport is set up.
      const auto segment_lock = [](const std::string& f) {
        return f.rfind("fastrtps_port", 0) != 0 && f.size() > 3 && f.compare(f.size() - 3, 3, "_el") == 0;
      };
      const auto port = [](const std::string& f) { return f.rfind("fastrtps_port", 0) == 0; };
      return std::any_of(files.begin(), files.end(), segment_lock) && std::any_of(files.begin(), files.end(), port);
    })) << "the monitor made no segment and port of its own";
    // Its transport set up whole: a kill between a port's mutex and its file (once, in a full run)
    // left a lone sem.fastrtps_portN_mutex that no cleaner can tell from a live start's.
    auto before = shm_files();
    ASSERT_TRUE(wait_until([&] {
      std::this_thread::sleep_for(300ms);
      const auto now = shm_files();
      return std::exchange(before, now) == now;
    }, 20s));
    victim.signal(SIGKILL);
    victim.wait(10s);
  }
  const auto leftovers = shm_files();
  ASSERT_FALSE(leftovers.empty());

  const std::string exe = script("quick.sh", "#!/bin/sh\nexit 0\n");
  Process launch({bin("conbe-launch"), launch_file(component("quick", exe, "    ready: started\n"))});
  EXPECT_EQ(launch.wait(20s), 0) << launch.output();
  EXPECT_NE(launch.output().find("removed stale Fast DDS shared memory"), std::string::npos) << launch.output();
  for (const auto& f : shm_files()) ADD_FAILURE() << f << " is left (of " << leftovers.size() << " the victim left)";
}

// Issue 13: a component SIGKILLed while its DDS thread was busy (not waiting on its shared-memory
// port) left that port looking healthy to its peers' watchdogs; restarted, it reopened the same port
// number, Fast DDS replaced the "zombie" port file by a new one, and the live writers went on
// pushing into the old, unlinked one: matched, but it never heard a sample. The launcher now keeps
// a dead child's ports locked until the end of the run, so the restarted process opens new ports.
TEST_F(Launch, AComponentKilledInTheMiddleOfACallbackHearsItsPeersAgainAfterItsRestart) {
  expect_a_listener_killed_in_a_callback_hears_again(false);
}

// Issue 13: the second restart of motion that never rejoined (1 of 2 full runs). /dev/shm is the
// machine's, and every launcher cleans the ports of dead listeners at its start and end: a launcher
// of a test running in parallel removed the killed listener's port, which the live talker still
// had mapped, before the restart; the restarted listener then took that port number again (nothing
// kept it off a port that did not exist), created a new file, and heard nothing. The cleaner now
// leaves a port that a live process maps. (The launcher is SIGSTOPped from the kill until the
// cleaning is done, so the restart comes after it.)
TEST_F(Launch, AComponentKilledInTheMiddleOfACallbackHearsItsPeersAgainWhenAnotherLauncherCleanedSharedMemory) {
  expect_a_listener_killed_in_a_callback_hears_again(true);
}

namespace {

/// Every launch file conbe ships (bringup/*.yaml); there are at least four.
std::vector<std::filesystem::path> shipped_launch_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(CONBE_SOURCE_DIR) / "bringup"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  EXPECT_GE(files.size(), 4u);
  return files;
}

}  // namespace

// Issue 13, item 4: every component of every shipped launch file says what happens when it fails
// (restart: on-failure, or never with the reason beside it), and both robots (sim.yaml, robot.yaml)
// run the stall detector, never restarted.
TEST(ShippedLaunchFiles, EveryComponentStatesItsRestartPolicyAndBothRobotsRunTheStallDetector) {
  for (const auto& path : shipped_launch_files()) {
    SCOPED_TRACE(path.string());
    const TempDir run;
    const auto launch = conbe::launch::load_launch_file(path.string(), run.path());  // valid
    EXPECT_FALSE(launch.components.empty());
    const std::string text = read_file(path.string());
    // Each "- name:" item has its own "restart:" line before the next item.
    std::istringstream lines(text);
    std::string line, component;
    bool has_restart = true;
    while (std::getline(lines, line)) {
      if (line.rfind("  - name: ", 0) == 0) {
        EXPECT_TRUE(has_restart) << component << " names no restart policy";
        component = line.substr(10);
        has_restart = false;
      }
      if (line.find("    restart: ") == 0) has_restart = true;
    }
    EXPECT_TRUE(has_restart) << component << " names no restart policy";
    const std::string name = path.filename().string();
    if (name == "sim.yaml" || name == "robot.yaml") {
      bool detector = false;
      for (const auto& c : launch.components)
        if (c.name == "stall_detector") {
          detector = true;
          EXPECT_EQ(c.restart, conbe::launch::RestartPolicy::Never);
        }
      EXPECT_TRUE(detector) << name << " has no stall detector";
    }
  }
}

// Issue 19, item 4: every shipped launch file is wired (each subscribed topic has a publisher in the
// file or is declared external), with every switch on (record:=true), from the declared topics of
// the real executables; and sim.yaml's chain, which replay waits for, is computed from them.
TEST(ShippedLaunchFiles, EverySubscribedTopicHasAPublisherInItsFile) {
  const std::string bin_dir = std::filesystem::path(bin("conbe-launch")).parent_path().string();
  for (const auto& path : shipped_launch_files()) {
    SCOPED_TRACE(path.string());
    const TempDir run;
    auto launch = conbe::launch::load_launch_file(path.string(), run.path());
    std::vector<std::string> on;
    for (const auto& [name, argument] : launch.arguments)
      if (argument.is_switch) on.push_back(name + ":=true");
    conbe::launch::apply_arguments(launch, on);
    const auto graph = conbe::launch::read_interfaces(launch, bin_dir);
    EXPECT_NO_THROW(conbe::launch::check_wiring(launch, graph));
    if (path.filename() == "sim.yaml") {
      EXPECT_EQ(conbe::rt::connected_topics(graph),
                (std::vector<std::string>{"rt/conbe/behavior", "rt/conbe/dopamine", "rt/conbe/emotion", "rt/conbe/factors",
                                          "rt/conbe/features/hand", "rt/conbe/features/head", "rt/conbe/joint_targets/arm",
                                          "rt/conbe/joint_targets/head", "rt/conbe/motion/applied", "rt/conbe/motivation"}));
    }
  }
}
