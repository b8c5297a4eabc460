// conbe-bench-hw-bus: how long one bus cycle takes for the 9 servos of Conbe-I on conbe-dxl-sim with
// wire timing, beside the wire-time limit of the same packets and the pty floor (the same cycle with
// the simulator answering at once: what the pty, the scheduler and this host cost).
//
//   conbe-bench-hw-bus [cycles] [--rt] [--protocol 1|2|both]
//     cycles            per case (default 2000)
//     --rt              SCHED_FIFO for both ends (best effort), and the simulator busy-waits the
//                       last 150 us before each reply instead of sleeping
//     --protocol        which cases (default both)
//
// Protocol 1.0 (bringup/config/hw_dynamixel.yaml, 1 Mbps): the reference cycle (SYNC_WRITE of goal
// positions, then 9 READs of the present position, 2 bytes each) and the cycle conbe-hw-dynamixel
// runs (SYNC_WRITE of goal, speed and torque limit, 6 bytes per servo, then 9 READs of
// position..temperature, 8 bytes each), at return delay 0 and 500 us.
// Protocol 2.0 (hw_dynamixel_x.yaml, 1, 2 and 4 Mbps): the cycle conbe-hw-dynamixel runs on it:
// one SYNC_WRITE of profile velocity + goal position (8 bytes per servo), one SYNC_READ of present
// current .. present temperature (21 bytes per servo), return delay 0.
// The numbers are printed, never asserted.
#include "conbe/hw_dynamixel/bus.hpp"
#include "conbe/hw_dynamixel/bus_config.hpp"
#include "conbe/hw_dynamixel/serial_port.hpp"
#include "conbe/hw_dynamixel/servo_model.hpp"
#include "conbe/hw_dynamixel/wire_timing.hpp"
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"
#include "conbe/runtime/command_line.hpp"

#include <CLI/CLI.hpp>

#include <sched.h>
#include <sys/prctl.h>

#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace hw = conbe::hw;

namespace {

struct Case {
  std::string name;
  hw::Protocol protocol;
  double baud_bps;
  uint16_t write_length;  // bytes per servo in the SYNC_WRITE
  uint16_t read_length;   // bytes per servo read
  double return_delay_s;
};

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

/// conbe-dxl-sim on a pty, and the bus of this process on it.
class SimBusOnPty {
 public:
  SimBusOnPty(const Case& c, bool wire_timing, bool rt, const std::string& bus_config) {
    const std::string cfg = dir_.write("sim.yaml", "bus_config: " + bus_config + "\nbaud_bps: " +
                                                       std::to_string(c.baud_bps) + "\nwire_timing: " +
                                                       (wire_timing ? "true" : "false") + "\nphysics: {supply_v: 12.0}\n");
    std::vector<std::string> argv = {conbe::testing::bin("conbe-dxl-sim"), "--config", cfg, "--link", dir_.file("bus")};
    if (rt) argv.insert(argv.end(), {"--rt-priority", "30", "--spin-us", "150"});  // precise reply times
    sim_ = std::make_unique<conbe::testing::Process>(argv);
    if (!sim_->wait_for_output("serving", std::chrono::seconds(10)))
      throw std::runtime_error("simulator did not start:\n" + sim_->output());
    port_ = std::make_unique<hw::SerialPort>(dir_.file("bus"), c.baud_bps);
    bus_ = std::make_unique<hw::Bus>(*port_, hw::BusOptions{false, 0.003, 0}, clock_, c.protocol);
  }
  hw::Bus& bus() { return *bus_; }

 private:
  conbe::testing::TempDir dir_;
  std::unique_ptr<conbe::testing::Process> sim_;
  std::unique_ptr<hw::SerialPort> port_;
  hw::SteadyBusClock clock_;
  std::unique_ptr<hw::Bus> bus_;
};

struct Timing {
  double p50 = 0, p90 = 0, p99 = 0, mean = 0;
  uint64_t timeouts = 0;
};

/// Sets every servo's return delay, then times `cycles` cycles (after 50 of warm-up).
Timing run_case(const Case& c, const std::vector<hw::ServoConfig>& servos, int cycles, bool wire_timing, bool rt,
                const std::string& bus_config) {
  SimBusOnPty sim(c, wire_timing, rt, bus_config);
  hw::Bus& bus = sim.bus();
  const hw::ControlTableLayout& l = hw::layout_for(c.protocol);
  const uint8_t units = hw::ServoModel::return_delay_units(c.return_delay_s);
  hw::Reply reply;
  for (const hw::ServoConfig& s : servos) {
    bus.set_timeout_margin_s(0.05);
    if (bus.write_byte(s.id, l.return_delay.address, units, reply) != hw::TxResult::Ok)
      throw std::runtime_error("cannot set the return delay of servo " + std::to_string(s.id));
    bus.set_return_delay_s(s.id, hw::ServoModel::return_delay_s(units));
  }
  bus.set_timeout_margin_s(0.003);
  std::vector<hw::SyncWriteEntry> entries;
  std::vector<uint8_t> ids;
  for (const hw::ServoConfig& s : servos) {
    hw::SyncWriteEntry e{s.id, std::vector<uint8_t>(c.write_length, 0)};
    const uint32_t centre = s.model->centre_ticks();
    if (c.protocol == hw::Protocol::V1) {
      e.data[0] = static_cast<uint8_t>(centre & 0xFF);
      e.data[1] = static_cast<uint8_t>(centre >> 8);
      if (c.write_length >= 4) e.data[2] = 100;                         // moving speed
      if (c.write_length >= 6) e.data[4] = 0xFF, e.data[5] = 0x03;      // torque limit 1023
    } else {
      e.data[0] = 100;                                                   // profile velocity
      e.data[4] = static_cast<uint8_t>(centre & 0xFF);                   // goal position
      e.data[5] = static_cast<uint8_t>(centre >> 8);
    }
    entries.push_back(e);
    ids.push_back(s.id);
  }
  const uint16_t write_address = c.protocol == hw::Protocol::V1 ? l.goal_position.address : l.goal_block.address;
  const uint16_t read_address = c.protocol == hw::Protocol::V1 ? l.present_position.address : l.state_block.address;
  const uint64_t timeouts_before = bus.totals().timeouts;
  std::vector<double> t_s;
  std::vector<hw::SyncReadReply> replies;
  for (int i = 0; i < cycles + 50; ++i) {
    const auto start = hw::Clock::now();
    if (bus.sync_write(write_address, c.write_length, entries) != hw::TxResult::Ok) throw std::runtime_error("sync write");
    if (c.protocol == hw::Protocol::V1) {
      for (const hw::ServoConfig& s : servos) (void)bus.read(s.id, read_address, c.read_length, reply);
    } else if (bus.sync_read(read_address, c.read_length, ids, replies) != hw::TxResult::Ok) {
      throw std::runtime_error("sync read");
    }
    const double dt = std::chrono::duration<double>(hw::Clock::now() - start).count();
    if (i >= 50) t_s.push_back(dt);  // the first 50: warm-up
  }
  Timing t;
  for (double x : t_s) t.mean += x;
  t.mean /= static_cast<double>(t_s.size());
  t.p50 = quantile(t_s, 0.5);
  t.p90 = quantile(t_s, 0.9);
  t.p99 = quantile(t_s, 0.99);
  t.timeouts = bus.totals().timeouts - timeouts_before;
  return t;
}

/// The same packets on the wire: the SYNC_WRITE, then (1.0) each READ and its reply with the return
/// delay, or (2.0) the SYNC_READ and every reply, each after its return delay.
double wire_limit_s(const Case& c, size_t servos) {
  const hw::PacketCodec codec(c.protocol);
  const size_t sync_write = codec.instruction_overhead_bytes() + (c.protocol == hw::Protocol::V1 ? 2 : 4) +
                            (c.write_length + 1u) * servos;
  const size_t reply = c.read_length + codec.status_overhead_bytes();
  if (c.protocol == hw::Protocol::V1)
    return hw::wire_time_s(sync_write, c.baud_bps) +
           static_cast<double>(servos) * hw::reply_timeout_s(8, reply, c.baud_bps, c.return_delay_s, 0.0);
  const size_t sync_read = codec.instruction_overhead_bytes() + 4 + servos;
  return hw::wire_time_s(sync_write + sync_read + servos * reply, c.baud_bps) + static_cast<double>(servos) * c.return_delay_s;
}

}  // namespace

int main(int argc, char** argv) {
  int cycles = 2000;
  bool rt = false;
  std::string protocol = "both";
  conbe::rt::CommandLine cli("conbe-bench-hw-bus",
                             "Bus cycle times over conbe-dxl-sim's pty (Protocol 1.0 and 2.0), against the wire-time limits");
  cli.app().add_option("cycles", cycles, "cycles per case (default 2000)")->check(CLI::PositiveNumber);
  cli.app().add_flag("--rt", rt, "SCHED_FIFO for the bench and the simulator (best effort)");
  cli.app().add_option("--protocol", protocol, "1, 2 or both (default)")->check(CLI::IsMember({"1", "2", "both"}));
  if (const auto exit_code = cli.parse(argc, argv)) return *exit_code;
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  if (rt) {
    sched_param sp{};
    sp.sched_priority = 20;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) std::cerr << "SCHED_FIFO refused: running without it\n";
  }
  const std::string v1_config = std::string(CONBE_SOURCE_DIR) + "/bringup/config/hw_dynamixel.yaml";
  const std::string v2_config = std::string(CONBE_SOURCE_DIR) + "/bringup/config/hw_dynamixel_x.yaml";
  std::vector<Case> cases;
  if (protocol != "2") {
    cases.push_back({"1.0 reference: goal 2 B + 9 READ 2 B, delay 0", hw::Protocol::V1, 1e6, 2, 2, 0.0});
    cases.push_back({"1.0 reference: goal 2 B + 9 READ 2 B, delay 500 us", hw::Protocol::V1, 1e6, 2, 2, 500e-6});
    cases.push_back({"1.0 conbe: goal 6 B + 9 READ 8 B, delay 0", hw::Protocol::V1, 1e6, 6, 8, 0.0});
    cases.push_back({"1.0 conbe: goal 6 B + 9 READ 8 B, delay 500 us", hw::Protocol::V1, 1e6, 6, 8, 500e-6});
  }
  if (protocol != "1") {
    for (double baud : {1e6, 2e6, 4e6})
      cases.push_back({"2.0 conbe: SYNC_WRITE 8 B + SYNC_READ 21 B, " + std::to_string(static_cast<int>(baud / 1e6)) +
                           " Mbps, delay 0",
                       hw::Protocol::V2, baud, 8, 21, 0.0});
  }
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) < 0) load[0] = -1;
  std::printf("bus cycle, 9 servos on conbe-dxl-sim, %d cycles per case, %s, load average %.2f on %u cores\n", cycles,
              rt ? "SCHED_FIFO" : "normal scheduling", load[0], std::thread::hardware_concurrency());
  std::printf("floor: the same cycle with the simulator answering at once (no wire timing): the pty and this host\n");
  std::printf("%-56s %8s %8s %8s %8s %8s %8s %10s %8s\n", "case", "wire ms", "floor ms", "p50 ms", "p90 ms", "p99 ms",
              "mean ms", "p50/(w+f)", "timeouts");
  try {
    for (const Case& c : cases) {
      const std::string& config = c.protocol == hw::Protocol::V1 ? v1_config : v2_config;
      const std::vector<hw::ServoConfig> servos = hw::load_servos(config);
      const double wire_s = wire_limit_s(c, servos.size());
      const Timing floor = run_case(c, servos, cycles / 4, false, rt, config);
      const Timing t = run_case(c, servos, cycles, true, rt, config);
      std::printf("%-56s %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %10.2f %8llu\n", c.name.c_str(), wire_s * 1e3,
                  floor.p50 * 1e3, t.p50 * 1e3, t.p90 * 1e3, t.p99 * 1e3, t.mean * 1e3, t.p50 / (wire_s + floor.p50),
                  static_cast<unsigned long long>(t.timeouts));
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::cerr << "conbe-bench-hw-bus: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
