#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <hebbsim/config.hpp>
#include <hebbsim/files.hpp>

namespace fs = std::filesystem;

namespace hebbsim {

namespace {

std::string errno_text() { return std::strerror(errno); }

std::string bytes_text(std::uint64_t n) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
  double v = static_cast<double>(n);
  int u = 0;
  while (v >= 1024 && u < 4) v /= 1024, ++u;
  char text[64];
  std::snprintf(text, sizeof text, u ? "%.1f %s" : "%.0f %s", v, units[u]);
  return text;
}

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

// The data of `path` on the disk (a directory: every file in it, then the directory).
bool sync_path(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    for (const auto& e : fs::recursive_directory_iterator(path, ec))
      if (e.is_regular_file(ec) && !sync_path(e.path().string())) return false;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

void sync_parent(const std::string& path) {
  const std::string dir = fs::path(path).parent_path().string();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace

FileError::FileError(const std::string& path, const std::string& reason)
    : std::runtime_error(path + ": " + reason), path_(path) {}
FileError::~FileError() = default;

void ParseBudget::take(std::uint64_t bytes, const std::string& what) {
  if (bytes > left_)
    throw ConfigError({path_, 0, 0}, what + " would take " + bytes_text(bytes) +
                                         ", more than the file's size can justify (" +
                                         bytes_text(left_) + " left of its reading budget)");
  left_ -= bytes;
}

InputFile::InputFile(const std::string& path, std::uint64_t max_bytes)
    : path_(path), max_bytes_(max_bytes) {
  auto refuse = [&](const std::string& why) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw ConfigError({path, 0, 0}, why);
  };
  if (path.find('\0') != std::string::npos) refuse("a file name cannot contain a NUL byte");
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it. open()
  // follows links, so what is checked is the file itself.
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) refuse("cannot open: " + errno_text());
  struct stat st {};
  if (::fstat(fd_, &st) != 0) refuse("cannot read: " + errno_text());
  if (S_ISDIR(st.st_mode)) refuse("is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    refuse(std::string("is not a regular file (") +
           (S_ISFIFO(st.st_mode)   ? "a FIFO"
            : S_ISCHR(st.st_mode)  ? "a character device"
            : S_ISBLK(st.st_mode)  ? "a block device"
            : S_ISSOCK(st.st_mode) ? "a socket"
                                   : "not a file") +
           ")");
  size_ = static_cast<std::uint64_t>(st.st_size);
  if (size_ > max_bytes)
    refuse("is " + bytes_text(size_) + ", more than the " + bytes_text(max_bytes) +
           " this file may have");
  // Reads block again from here (a regular file never waits).
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

InputFile::InputFile(InputFile&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(other.fd_),
      size_(other.size_),
      max_bytes_(other.max_bytes_) {
  other.fd_ = -1;
}

std::string InputFile::read_all() {
  // Up to one byte past the limit: a file that grows (or lies, as /proc does) is refused.
  std::string out;
  out.reserve(size_);
  char buf[65536];
  ::lseek(fd_, 0, SEEK_SET);
  while (true) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw ConfigError({path_, 0, 0}, "cannot read: " + errno_text());
    if (n == 0) break;
    out.append(buf, static_cast<std::size_t>(n));
    if (out.size() > max_bytes_)
      throw ConfigError({path_, 0, 0},
                        "is longer than the " + bytes_text(max_bytes_) + " this file may have");
  }
  return out;
}

ParseBudget InputFile::budget(double per_byte, std::uint64_t slack) const {
  return ParseBudget(path_,
                     static_cast<std::uint64_t>(per_byte * static_cast<double>(size_)) + slack);
}

std::string read_file(const std::string& path, std::size_t max_bytes) {
  return InputFile(path, max_bytes).read_all();
}

std::string staging_path(const std::string& path, bool directory) {
  const fs::path p = fs::path(path).lexically_normal();
  const fs::path name = p.filename().empty() ? p.parent_path().filename() : p.filename();
  const fs::path parent = p.filename().empty() ? p.parent_path().parent_path() : p.parent_path();
  const std::string staged = directory || name.extension().empty()
                                 ? name.string() + ".partial"
                                 : name.stem().string() + ".partial" + name.extension().string();
  return (parent / staged).string();
}

StagedOutput::StagedOutput(std::string path, bool directory)
    : path_(std::move(path)), staging_(staging_path(path_, directory)), directory_(directory) {}

void StagedOutput::commit() {
  if (!sync_path(staging_))
    throw FileError(path_, "cannot write (" + staging_ + "): " + errno_text());
  if (::rename(staging_.c_str(), path_.c_str()) != 0) {
    // A directory holding an earlier one: exchanged at once, then the earlier one removed.
    if (!directory_ || (errno != ENOTEMPTY && errno != EEXIST))
      throw FileError(path_, "cannot write (rename from " + staging_ + "): " + errno_text());
    const std::string replaced = staging_ + ".replaced";
    std::error_code ec;
    fs::remove_all(replaced, ec);
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, path_.c_str(), RENAME_EXCHANGE) == 0) {
      ::rename(staging_.c_str(), replaced.c_str());
    } else if (::rename(path_.c_str(), replaced.c_str()) != 0 ||
               ::rename(staging_.c_str(), path_.c_str()) != 0) {
      // A file system without exchange, and the two renames failed.
      throw FileError(path_, "cannot write (rename from " + staging_ + "): " + errno_text());
    }
    fs::remove_all(replaced, ec);
  }
  sync_parent(path_);
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  StagedOutput out(path);
  const int fd = ::open(out.staging().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw FileError(path, "cannot write (" + out.staging() + "): " + errno_text());
  const bool ok = write_all(fd, bytes.data(), bytes.size());
  const std::string why = errno_text();
  if (::close(fd) != 0 || !ok) {
    ::unlink(out.staging().c_str());
    throw FileError(path, "cannot write: " + (ok ? errno_text() : why));
  }
  try {
    out.commit();
  } catch (const FileError&) {
    ::unlink(out.staging().c_str());
    throw;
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
