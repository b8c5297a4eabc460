// The serial port over a real pty: raw mode, standard and custom (termios2) rates, deadlines.
#include "conbe/hw_dynamixel/serial_port.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

using namespace conbe::hw;

namespace {
struct Pty {
  int master = -1;
  std::string slave;
  Pty() {
    master = posix_openpt(O_RDWR | O_NOCTTY);
    EXPECT_GE(master, 0);
    EXPECT_EQ(grantpt(master), 0);
    EXPECT_EQ(unlockpt(master), 0);
    slave = ptsname(master);
  }
  ~Pty() { ::close(master); }
};
}  // namespace

TEST(HwSerialPort, OpensPtyAt1MbpsAndMovesBytes) {
  Pty pty;
  SerialPort port(pty.slave, 1e6);
  EXPECT_FALSE(port.custom_baud());
  const uint8_t out[] = {0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB};
  ASSERT_EQ(port.write_all(out, Clock::now() + std::chrono::milliseconds(100)), IoResult::Ok);
  uint8_t got[16];
  ASSERT_EQ(::read(pty.master, got, sizeof got), 6);  // raw: no line processing
  EXPECT_EQ(std::memcmp(got, out, 6), 0);
  const uint8_t reply[] = {0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC, 0x0A, 0x0D};  // CR/LF stay as they are
  ASSERT_EQ(::write(pty.master, reply, sizeof reply), 8);
  uint8_t in[16];
  size_t n = 0, total = 0;
  while (total < 8 && port.read_some(std::span<uint8_t>(in + total, 16 - total), n,
                                     Clock::now() + std::chrono::milliseconds(100)) == IoResult::Ok)
    total += n;
  ASSERT_EQ(total, 8u);
  EXPECT_EQ(std::memcmp(in, reply, 8), 0);
}

TEST(HwSerialPort, CustomBaudThroughTermios2) {
  Pty pty;
  SerialPort port(pty.slave, 250000);  // not a Bxxx constant
  EXPECT_TRUE(port.custom_baud());
  EXPECT_DOUBLE_EQ(port.baud_bps(), 250000);
}

TEST(HwSerialPort, ReadTimesOutAtTheDeadline) {
  Pty pty;
  SerialPort port(pty.slave, 1e6);
  uint8_t in[4];
  size_t n = 7;
  const auto start = Clock::now();
  EXPECT_EQ(port.read_some(in, n, start + std::chrono::microseconds(1500)), IoResult::Timeout);
  const auto waited = Clock::now() - start;
  EXPECT_EQ(n, 0u);
  EXPECT_GE(waited, std::chrono::microseconds(1500));
  EXPECT_LT(waited, std::chrono::seconds(1));  // returns (no hang); how promptly is the benchmark's business
}

TEST(HwSerialPort, MissingDeviceThrowsNamingIt) {
  try {
    SerialPort port("/dev/does-not-exist-conbe", 1e6);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/does-not-exist-conbe"), std::string::npos);
  }
}
