#include "files/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <vector>

namespace gimbal {
namespace {

[[noreturn]] void fail(const std::string& path, const char* what, int error) {
  throw FileError("cannot write " + path + ": " + what + ": " + std::strerror(error));
}

// The name a write to `path` lands on: the end of its chain of symbolic links (a link's
// target may not exist yet), so that the rename replaces the target, not the link.
std::string followLinks(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path target = path;
  for (int hops = 0; hops < 40; ++hops) {  // Linux's own limit (ELOOP)
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(target, ec))) return target.string();
    const fs::path next = fs::read_symlink(target, ec);
    if (ec) fail(path, "cannot read the link", ec.value());
    target = next.is_absolute() ? next : target.parent_path() / next;
  }
  fail(path, "cannot follow the link", ELOOP);
}

// The permissions of the regular file at `target`, if one is there. Anything else there (a
// device, a FIFO, a directory) is refused: renaming over it would replace, say, /dev/null.
std::optional<mode_t> existingFileMode(const std::string& path, const std::string& target) {
  struct stat info {};
  if (::lstat(target.c_str(), &info) != 0) return std::nullopt;
  if (!S_ISREG(info.st_mode)) throw FileError("cannot write " + path + ": not a regular file");
  return info.st_mode & 07777;
}

}  // namespace

void checkWritableTarget(const std::string& path) { existingFileMode(path, followLinks(path)); }

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  const std::string target = followLinks(path);
  const std::optional<mode_t> mode = existingFileMode(path, target);
  // mkstemp in the target's directory, so that the rename never crosses file systems.
  std::string pattern = target + ".tmp-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) fail(path, "cannot create a temporary file", errno);
  const std::string tmp = name.data();

  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      std::remove(tmp.c_str());
      fail(path, "write failed", error);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // mkstemp makes the file 0600: keep the replaced file's permissions, or give a new file
  // those a normal new file would get.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, mode ? *mode : 0666 & ~mask);
  if (::close(fd) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    fail(path, "close failed", error);
  }
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    fail(path, "rename failed", error);
  }
}

std::string readFile(const std::string& path, std::size_t maxBytes) {
  const auto refuse = [&path](const std::string& why) {
    return FileError("cannot read " + path + ": " + why);
  };
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw refuse(std::strerror(errno));
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    throw refuse("not a regular file");
  }
  const std::string limit = "over the limit of " + std::to_string(maxBytes) + " bytes";
  if (static_cast<std::uintmax_t>(info.st_size) > maxBytes) {
    ::close(fd);
    throw refuse(std::to_string(info.st_size) + " bytes, " + limit);
  }
  // Read at most one byte past the limit: the size may be 0 (/proc) or grow meanwhile.
  std::string contents(maxBytes + 1, '\0');
  std::size_t got = 0;
  while (got < contents.size()) {
    const ssize_t n = ::read(fd, contents.data() + got, contents.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw refuse(std::strerror(error));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (got > maxBytes) throw refuse(limit);
  contents.resize(got);
  return contents;
}

}  // namespace gimbal
