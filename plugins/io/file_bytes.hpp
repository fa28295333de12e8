// Files read with as few system calls and copies as the kernel allows: the
// readers parse scans of megabytes, and std::ifstream's buffered,
// iterator-driven reads cost several times the copy itself.
// read() rather than mmap: a file truncated while mapped would kill the
// process (SIGBUS), one truncated while read is only short.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace ladderflow {

// An open file, read by offset: a reader may look at the first bytes and
// then read the rest straight to where it belongs.
class FileReader {
 public:
  // Throws std::runtime_error "<path>: cannot open the file: ..." (or read it).
  explicit FileReader(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error(path + ": cannot open the file: " + std::strerror(errno));
    struct stat info {};
    if (::fstat(fd_, &info) != 0) {
      const int error = errno;
      ::close(fd_);
      throw std::runtime_error(path + ": cannot read the file: " + std::strerror(error));
    }
    size_ = info.st_size > 0 ? static_cast<std::size_t>(info.st_size) : 0;
  }
  ~FileReader() { ::close(fd_); }
  FileReader(const FileReader&) = delete;
  FileReader& operator=(const FileReader&) = delete;

  // The size when it was opened.
  std::size_t size() const { return size_; }

  // Up to `n` bytes from `offset` into `to`; fewer only when the file has
  // shrunk since. Throws on a read error.
  std::size_t read_at(std::size_t offset, void* to, std::size_t n) const {
    std::size_t done = 0;
    while (done < n) {
      const ssize_t got = ::pread(fd_, static_cast<char*>(to) + done, n - done, static_cast<off_t>(offset + done));
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) throw std::runtime_error(path_ + ": cannot read the file: " + std::strerror(errno));
      if (got == 0) break;
      done += static_cast<std::size_t>(got);
    }
    return done;
  }

 private:
  std::string path_;
  int fd_ = -1;
  std::size_t size_ = 0;
};

// A whole file in memory, followed by a NUL (text parsers may stop at it).
class FileBytes {
 public:
  explicit FileBytes(const std::string& path) : FileBytes(FileReader(path)) {}

  explicit FileBytes(const FileReader& file) {
    // Uninitialised: the kernel fills it; a zeroed buffer would be written twice.
    bytes_.reset(new char[file.size() + 1]);
    size_ = file.read_at(0, bytes_.get(), file.size());  // a file that grows while read is read as it was
    bytes_[size_] = '\0';
  }

  const char* data() const { return bytes_.get(); }
  char* data() { return bytes_.get(); }
  std::size_t size() const { return size_; }

 private:
  std::unique_ptr<char[]> bytes_;
  std::size_t size_ = 0;
};

}  // namespace ladderflow
