#include "conbe/runtime/zombie_port_guard.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <regex>

namespace conbe::rt {

ZombiePortGuard::ZombiePortGuard(const std::string& shm_dir) {
  // Only the exclusive (unicast) ports: a shared port's lock (_sl) is held shared by every live
  // reader, and an exclusive lock on it would keep live peers off the multicast port.
  static const std::regex exclusive_port_lock("^fastrtps_port([0-9]{1,5})_el$");
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(shm_dir, ec)) {
    const std::string name = entry.path().filename().string();
    std::smatch m;
    if (!std::regex_match(name, m, exclusive_port_lock)) continue;
    const int fd = ::open(entry.path().c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;
    // Fast DDS's RobustExclusiveLock is flock(LOCK_EX) on this file, held by the port's live owner.
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      continue;
    }
    fds_.push_back(fd);
    ports_.push_back(std::stoi(m[1].str()));
  }
  std::sort(ports_.begin(), ports_.end());
}

ZombiePortGuard::~ZombiePortGuard() {
  for (const int fd : fds_) ::close(fd);  // closing the last descriptor releases the flock
}

}  // namespace conbe::rt
