#include "conbe/hw_dynamixel/serial_port.hpp"

#include <fcntl.h>
#include <linux/serial.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace conbe::hw {

const char* to_string(IoResult r) {
  switch (r) {
    case IoResult::Ok: return "ok";
    case IoResult::Timeout: return "timeout";
    case IoResult::Error: return "error";
  }
  return "?";
}

namespace {
speed_t standard_speed(unsigned bps) {
  switch (bps) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 576000: return B576000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 2000000: return B2000000;
    case 3000000: return B3000000;
    default: return 0;
  }
}

[[noreturn]] void fail(const std::string& device, const std::string& what, int err) {
  throw std::runtime_error("serial port " + device + ": " + what + ": " + std::strerror(err));
}

/// ppoll with a microsecond-resolution timeout up to `deadline` (poll()'s milliseconds are too coarse
/// for a 200 us reply).
int wait_for(int fd, short events, Clock::time_point deadline, short& revents) {
  auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now());
  if (left.count() < 0) left = std::chrono::nanoseconds(0);
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(left.count() / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(left.count() % 1'000'000'000);
  pollfd p{fd, events, 0};
  const int r = ::ppoll(&p, 1, &ts, nullptr);
  revents = p.revents;
  return r;
}
}  // namespace

SerialPort::SerialPort(const std::string& device, double baud_bps) : device_(device), baud_bps_(baud_bps) {
  if (!(baud_bps > 0) || baud_bps > 10e6) throw std::runtime_error("serial port " + device + ": bad baud rate");
  fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) fail(device, "cannot open", errno);

  termios tio{};
  if (tcgetattr(fd_, &tio) != 0) {
    const int err = errno;
    ::close(fd_);
    fail(device, "not a terminal", err);
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  const auto bps = static_cast<unsigned>(std::lround(baud_bps));
  const speed_t std_speed = standard_speed(bps);
  if (std_speed != 0) {
    cfsetispeed(&tio, std_speed);
    cfsetospeed(&tio, std_speed);
  }
  if (tcsetattr(fd_, TCSANOW, &tio) != 0) {
    const int err = errno;
    ::close(fd_);
    fail(device, "cannot set raw mode", err);
  }
  if (std_speed == 0) {
    custom_baud_ = true;
    if (const int err = set_custom_baud(fd_, bps); err != 0) {
      ::close(fd_);
      fail(device, "cannot set " + std::to_string(bps) + " bps (termios2)", err);
    }
  }
  // Best effort: a pty or a UART without the flag says ENOTTY/EINVAL, and that is fine.
  serial_struct ss{};
  if (ioctl(fd_, TIOCGSERIAL, &ss) == 0) {
    ss.flags |= ASYNC_LOW_LATENCY;
    low_latency_ = ioctl(fd_, TIOCSSERIAL, &ss) == 0;
  }
  tcflush(fd_, TCIOFLUSH);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

IoResult SerialPort::write_all(std::span<const uint8_t> bytes, Clock::time_point deadline) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return IoResult::Error;
    short revents = 0;
    const int r = wait_for(fd_, POLLOUT, deadline, revents);
    if (r == 0 && Clock::now() >= deadline) return IoResult::Timeout;
    if (r < 0 && errno != EINTR) return IoResult::Error;
  }
  return IoResult::Ok;
}

IoResult SerialPort::read_some(std::span<uint8_t> buffer, size_t& received, Clock::time_point deadline) {
  received = 0;
  bool hung_up = false;
  for (;;) {
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n > 0) {
      received = static_cast<size_t>(n);
      return IoResult::Ok;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return IoResult::Error;
    if (Clock::now() >= deadline) return IoResult::Timeout;
    if (n == 0 && hung_up) return IoResult::Error;  // the other end of a pty went away
    short revents = 0;
    const int r = wait_for(fd_, POLLIN, deadline, revents);
    if (r < 0 && errno != EINTR) return IoResult::Error;
    if (r > 0 && (revents & (POLLERR | POLLNVAL))) return IoResult::Error;
    hung_up = r > 0 && (revents & POLLHUP) && !(revents & POLLIN);
    if (r == 0 && Clock::now() >= deadline) return IoResult::Timeout;
  }
}

void SerialPort::discard_input() { tcflush(fd_, TCIFLUSH); }

}  // namespace conbe::hw
