#include "harness/run/output.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace ff {
namespace {

// A temporary of ours: the atomic writer's ".<name>.tmp.XXXXXX[.suffix]", a job's ".job-<k>.json",
// publish_together's ".staged-<pid>.<name>".
bool is_stale_temporary(const std::string& name) {
  if (name.empty() || name[0] != '.') return false;
  return name.find(".tmp.") != std::string::npos || name.rfind(".job-", 0) == 0 || name.rfind(".staged-", 0) == 0;
}

int remove_stale(const fs::path& dir, bool recurse) {
  int n = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code ec2;
    if (recurse && it->is_directory(ec2) && !it->is_symlink(ec2))
      n += remove_stale(it->path(), true);
    else if (is_stale_temporary(name) && fs::remove(it->path(), ec2))
      ++n;
  }
  return n;
}

std::runtime_error out_error(const std::string& dir, const std::string& why) {
  return std::runtime_error("output folder " + dir + ": " + why);
}

}  // namespace

std::uint64_t estimated_output_bytes(long results) {
  return static_cast<std::uint64_t>(std::max(0L, results)) * (256u << 10) + (16u << 20);
}

std::string space_problem(const std::string& dir, std::uint64_t freeBytes, long results) {
  const std::uint64_t need = estimated_output_bytes(results);
  if (freeBytes >= need) return "";
  return std::to_string(freeBytes >> 20) + " MiB free, but " + std::to_string(results) + " results need about " +
         std::to_string(need >> 20) +
         " MiB (256 KiB per result plus 16 MiB); free some space or choose another "
         "--out than " +
         dir;
}

OutputDir::OutputDir(const std::string& dir, long results) : dir_(dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw out_error(dir, "not a folder");
  fs::create_directories(dir, ec);
  if (ec) throw out_error(dir, "cannot create it: " + ec.message());
  const std::string lock = (fs::path(dir) / ".ffconform.lock").string();
  lockFd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lockFd_ < 0) throw out_error(dir, std::string("not writable (") + std::strerror(errno) + ")");
  if (::flock(lockFd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lockFd_);
    lockFd_ = -1;
    throw out_error(dir, "another ffconform run is writing there (it holds .ffconform.lock)");
  }
  removed_ = remove_stale(dir, false) + remove_stale(fs::path(dir) / "images", true);
  // The probe: a file really created, written and removed, so a read-only mount, a full disk or a
  // quota shows now, not after the last case.
  const std::string probe = (fs::path(dir) / (".probe-" + std::to_string(getpid()) + ".tmp.x")).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw out_error(dir, std::string("not writable (") + std::strerror(errno) + ")");
  const char bytes[4096] = {};
  const bool wrote = ::write(fd, bytes, sizeof bytes) == static_cast<ssize_t>(sizeof bytes) && ::fsync(fd) == 0;
  const int writeErr = errno;
  ::close(fd);
  ::unlink(probe.c_str());
  if (!wrote) throw out_error(dir, std::string("cannot write a file there (") + std::strerror(writeErr) + ")");
  struct statvfs vfs {};
  if (::statvfs(dir.c_str(), &vfs) == 0) {
    const std::uint64_t freeBytes = static_cast<std::uint64_t>(vfs.f_bavail) * vfs.f_frsize;
    if (std::string why = space_problem(dir, freeBytes, results); !why.empty()) throw out_error(dir, why);
  }
}

OutputDir::~OutputDir() {
  if (lockFd_ >= 0) ::close(lockFd_);  // closing releases the flock
}

void publish_together(const std::string& dir, const std::vector<OutputFile>& files) {
  const std::string tag = ".staged-" + std::to_string(getpid()) + ".";
  std::vector<std::string> staged;
  auto discard = [&] {
    for (const std::string& s : staged) ::unlink(s.c_str());
  };
  for (const OutputFile& f : files) {
    const std::string s = (fs::path(dir) / (tag + f.name)).string();
    staged.push_back(s);
    try {
      f.write(s);
    } catch (const std::exception& e) {
      discard();
      throw std::runtime_error("cannot write " + f.name + " (" + e.what() + "); nothing published, the files in " +
                               dir + " are unchanged");
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string target = (fs::path(dir) / files[i].name).string();
    if (::rename(staged[i].c_str(), target.c_str()) != 0) {
      const int e = errno;
      discard();
      throw std::runtime_error("cannot publish " + target + ": " + std::strerror(e));
    }
  }
}

}  // namespace ff
