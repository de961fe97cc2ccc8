#include "harness/base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace ff {
namespace {

std::runtime_error sys_error(const std::string& what, const std::string& path) {
  return std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}

// "<dir>/.<name>.tmp.XXXXXX<suffix>": hidden, in the target's folder, unique via mkstemps.
std::vector<char> temp_template(const std::string& path, const std::string& suffix) {
  std::filesystem::path p(path);
  std::filesystem::path dir = p.parent_path().empty() ? std::filesystem::path(".") : p.parent_path();
  std::string t = (dir / ("." + p.filename().string() + ".tmp.XXXXXX")).string() + suffix;
  return std::vector<char>(t.begin(), t.end() + 1);  // with the terminating NUL
}

void write_all(int fd, const std::string& bytes, const std::string& tmp) {
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw sys_error("cannot write", tmp);
    done += static_cast<size_t>(n);
  }
}

void fsync_path(const std::string& p) {
  int fd = ::open(p.c_str(), O_RDONLY);
  if (fd < 0) throw sys_error("cannot reopen", p);
  int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw sys_error("cannot fsync", p);
}

// The rename is durable only once the folder entry is on disk; best effort (some file systems
// refuse fsync on a directory, which is not an error for our purpose).
void fsync_parent(const std::string& path) {
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    (void)::fsync(fd);
    ::close(fd);
  }
}

void commit(const std::string& tmp, const std::string& path) {
  if (::rename(tmp.c_str(), path.c_str()) != 0) throw sys_error("cannot rename onto", path);
  fsync_parent(path);
}

}  // namespace

void replace_file_atomic(const std::string& path, const std::string& suffix,
                         const std::function<void(const std::string&)>& writer) {
  std::vector<char> t = temp_template(path, suffix);
  int fd = ::mkstemps(t.data(), static_cast<int>(suffix.size()));
  if (fd < 0) throw sys_error("cannot create a temporary file for", path);
  ::close(fd);
  std::string tmp(t.data());
  try {
    writer(tmp);
    ::chmod(tmp.c_str(), 0644);
    fsync_path(tmp);
    commit(tmp, path);
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
}

void write_file_atomic(const std::string& path, const std::string& bytes) {
  std::vector<char> t = temp_template(path, "");
  int fd = ::mkstemp(t.data());
  if (fd < 0) throw sys_error("cannot create a temporary file for", path);
  std::string tmp(t.data());
  try {
    write_all(fd, bytes, tmp);
    if (::fsync(fd) != 0) throw sys_error("cannot fsync", tmp);
    if (::close(fd) != 0) {
      fd = -1;
      throw sys_error("cannot close", tmp);
    }
    fd = -1;
    // mkstemp creates 0600; results are for everyone to read, like any file we would create.
    ::chmod(tmp.c_str(), 0644);
    commit(tmp, path);
  } catch (...) {
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
}

}  // namespace ff
