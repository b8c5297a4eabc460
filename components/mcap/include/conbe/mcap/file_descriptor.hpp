#pragma once
// An owned POSIX file descriptor (closed by its destructor) with the few calls the writer and the
// reader need. Plain write(2) and pread(2): each chunk the writer writes is with the kernel when
// write_all returns, so a SIGKILLed recorder loses only what it had not written yet.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace conbe::mcap {

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FileDescriptor {
 public:
  enum class Mode { Read, CreateTruncate };
  FileDescriptor(const std::string& path, Mode mode);  // throws FileError naming the path and errno
  ~FileDescriptor();
  FileDescriptor(FileDescriptor&& other) noexcept;
  FileDescriptor& operator=(FileDescriptor&& other) noexcept;
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;

  void write_all(const void* data, size_t size_bytes);
  /// Reads exactly `size_bytes` at `offset`; throws FileError when the file is shorter.
  void read_at(uint64_t offset, void* out, size_t size_bytes) const;
  [[nodiscard]] uint64_t size_bytes() const;
  void sync();
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace conbe::mcap
