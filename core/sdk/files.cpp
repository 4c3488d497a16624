#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <hebbsim/files.hpp>

namespace hebbsim {

namespace {

std::string errno_text() { return std::strerror(errno); }

// Writes all of [data, data + n) to fd; false with errno set when the system refuses.
bool write_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      if (w == 0) errno = ENOSPC;
      return false;
    }
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

}  // namespace

FileError::FileError(const std::string& path, const std::string& reason)
    : std::runtime_error(path + ": " + reason), path_(path) {}
FileError::~FileError() = default;

std::string read_file(const std::string& path, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw FileError(path, "cannot open: " + errno_text());
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw FileError(path, S_ISDIR(st.st_mode) ? "is a directory, not a file"
                                              : "is not a regular file (a device or a pipe?)");
  }
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    ::close(fd);
    throw FileError(path, "is " + std::to_string(st.st_size) + " bytes, more than the " +
                              std::to_string(max_bytes) + " this file may have");
  }
  // Read up to one byte past the limit: a file that grows (or lies, as /proc does) is
  // refused all the same.
  std::string out;
  char buf[65536];
  while (true) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = errno_text();
      ::close(fd);
      throw FileError(path, "cannot read: " + why);
    }
    if (n == 0) break;
    out.append(buf, static_cast<std::size_t>(n));
    if (out.size() > max_bytes) {
      ::close(fd);
      throw FileError(
          path, "is longer than the " + std::to_string(max_bytes) + " bytes this file may have");
    }
  }
  ::close(fd);
  return out;
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw FileError(path, "cannot write (" + tmp + "): " + errno_text());
  const bool ok = write_all(fd, bytes.data(), bytes.size()) && ::fsync(fd) == 0;
  const std::string why = errno_text();
  if (::close(fd) != 0 || !ok) {
    ::unlink(tmp.c_str());
    throw FileError(path, "cannot write: " + (ok ? errno_text() : why));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string rename_why = errno_text();
    ::unlink(tmp.c_str());
    throw FileError(path, "cannot write (rename): " + rename_why);
  }
  // The rename itself reaches the disk with the directory.
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

bool is_safe_name(const std::string& name) {
  if (name.empty() || name.size() > 64 || name[0] == '.') return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return true;
}

AppendFile::AppendFile(const std::string& path)
    : path_(path), fd_(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)) {
  if (fd_ < 0) throw FileError(path, "cannot write: " + errno_text());
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

AppendFile::AppendFile(AppendFile&& other) noexcept { *this = std::move(other); }

AppendFile& AppendFile::operator=(AppendFile&& other) noexcept {
  if (this == &other) return *this;
  if (fd_ >= 0) ::close(fd_);
  path_ = std::move(other.path_);
  pending_ = std::move(other.pending_);
  fd_ = other.fd_;
  size_ = other.size_;
  other.fd_ = -1;
  return *this;
}

void AppendFile::flush() {
  if (pending_.empty()) return;
  if (fd_ < 0) throw FileError(path_, "is not open");
  if (!write_all(fd_, pending_.data(), pending_.size())) {
    const std::string why = errno_text();
    // Cut back to the last whole row: a reader never sees half a row.
    if (::ftruncate(fd_, size_) == 0) ::lseek(fd_, size_, SEEK_SET);
    pending_.clear();
    throw FileError(path_, "cannot write: " + why);
  }
  size_ += static_cast<long long>(pending_.size());
  pending_.clear();
}

}  // namespace hebbsim
