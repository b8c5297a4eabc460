#pragma once
// Removes the shared-memory files that Fast DDS processes leave in /dev/shm when they are killed.
// A segment or port is in use while its owner holds a lock on its "_el"/"_sl" lock file; a lock file
// that can be locked belongs to a dead process, and it goes with its segment (and a port's mutex).

#include <string>
#include <vector>

namespace conbe::launch {

struct ShmCleanResult {
  int zombie_segments = 0;
  int zombie_ports = 0;
  std::vector<std::string> removed;  // file names
};

[[nodiscard]] ShmCleanResult clean_zombie_shm(const std::string& shm_dir = "/dev/shm");

}  // namespace conbe::launch
