#include "conbe/mcap/file_descriptor.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace conbe::mcap {

namespace {
[[noreturn]] void fail(const std::string& what, const std::string& path) {
  throw FileError(what + " " + path + ": " + std::strerror(errno));
}
}  // namespace

FileDescriptor::FileDescriptor(const std::string& path, Mode mode) : path_(path) {
  fd_ = mode == Mode::Read ? ::open(path.c_str(), O_RDONLY | O_CLOEXEC)
                           : ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(mode == Mode::Read ? "cannot open" : "cannot create", path);
  if (mode == Mode::Read) {
    struct stat st {};
    if (::fstat(fd_, &st) == 0 && S_ISDIR(st.st_mode)) {
      ::close(fd_);
      fd_ = -1;
      throw FileError(path + " is a folder, not an MCAP file");
    }
  }
}

FileDescriptor::~FileDescriptor() {
  if (fd_ >= 0) ::close(fd_);
}

FileDescriptor::FileDescriptor(FileDescriptor&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)) {}

FileDescriptor& FileDescriptor::operator=(FileDescriptor&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

void FileDescriptor::write_all(const void* data, size_t size_bytes) {
  const auto* p = static_cast<const char*>(data);
  while (size_bytes > 0) {
    const ssize_t n = ::write(fd_, p, size_bytes);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", path_);
    }
    p += n;
    size_bytes -= static_cast<size_t>(n);
  }
}

void FileDescriptor::read_at(uint64_t offset, void* out, size_t size_bytes) const {
  auto* p = static_cast<char*>(out);
  while (size_bytes > 0) {
    const ssize_t n = ::pread(fd_, p, size_bytes, static_cast<off_t>(offset));
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot read", path_);
    }
    if (n == 0) throw FileError(path_ + " ends at byte " + std::to_string(offset));
    p += n;
    offset += static_cast<uint64_t>(n);
    size_bytes -= static_cast<size_t>(n);
  }
}

uint64_t FileDescriptor::size_bytes() const {
  struct stat st {};
  if (::fstat(fd_, &st) != 0) fail("cannot stat", path_);
  return static_cast<uint64_t>(st.st_size);
}

void FileDescriptor::sync() {
  if (::fdatasync(fd_) != 0) fail("cannot sync", path_);
}

}  // namespace conbe::mcap
