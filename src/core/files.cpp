#include "core/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <mutex>

#include "core/error.h"

namespace quatview {
namespace {

std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// --- Temporaries removed on SIGINT/SIGTERM/SIGHUP ------------------------------------------------
// A fixed table, so the handler only reads plain memory and calls unlink (async-signal-safe).
struct TempSlot {
  std::atomic<bool> used{false};
  char path[PATH_MAX] = {};
};
std::array<TempSlot, 32> gTempSlots;
std::mutex gTempMutex;

// Another thread may be between registering a temporary and creating it when the signal arrives: the
// handler marks the process as dying (no new temporary is started after that), waits briefly for the
// creations under way, then removes every registered temporary.
std::atomic<bool> gDying{false};
std::atomic<int> gCreating{0};

}  // namespace

void removeOpenTemporaries() {
  gDying.store(true);
  for (int i = 0; i < 200 && gCreating.load() > 0; ++i) {  // at most 0.2 s (never on the creating thread)
    const timespec pause{0, 1000000};
    ::nanosleep(&pause, nullptr);
  }
  for (TempSlot& slot : gTempSlots)
    if (slot.used.load()) ::unlink(slot.path);
}

namespace {

extern "C" void removeTemporariesAndReraise(int signal) {
  removeOpenTemporaries();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void installSignalHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int s : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction previous {};
      sigaction(s, nullptr, &previous);
      if (previous.sa_handler != SIG_DFL) continue;  // someone (a test harness) handles it already
      struct sigaction action {};
      action.sa_handler = removeTemporariesAndReraise;
      sigemptyset(&action.sa_mask);
      sigaction(s, &action, nullptr);
    }
  });
}

int registerTemporary(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  installSignalHandlers();
  std::lock_guard<std::mutex> lock(gTempMutex);
  for (std::size_t i = 0; i < gTempSlots.size(); ++i) {
    if (gTempSlots[i].used.load()) continue;
    std::memcpy(gTempSlots[i].path, path.c_str(), path.size() + 1);
    gTempSlots[i].used.store(true);
    return static_cast<int>(i);
  }
  return -1;  // more than 32 at once: still removed on failure, only not on a signal
}

void unregisterTemporary(int slot) {
  if (slot < 0) return;
  std::lock_guard<std::mutex> lock(gTempMutex);
  gTempSlots[static_cast<std::size_t>(slot)].used.store(false);
}

// Six characters from [0-9A-Za-z], different for every call in this process and unlikely to repeat across
// processes (pid, clock, counter).
std::string uniqueSuffix() {
  static std::atomic<std::uint64_t> counter{0};
  timespec now{};
  ::clock_gettime(CLOCK_REALTIME, &now);
  std::uint64_t x = (static_cast<std::uint64_t>(::getpid()) << 40) ^ static_cast<std::uint64_t>(now.tv_nsec) ^
                    (static_cast<std::uint64_t>(now.tv_sec) << 20) ^ (counter.fetch_add(1) * 0x9E3779B97F4A7C15ull);
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdull;
  x ^= x >> 33;
  static const char alphabet[] = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz";
  std::string text(6, '0');
  for (char& c : text) {
    c = alphabet[x % 62];
    x /= 62;
  }
  return text;
}

mode_t currentUmask() {
  static const mode_t mask = [] {
    const mode_t m = ::umask(022);
    ::umask(m);
    return m;
  }();
  return mask;
}

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The absolute form of `path` with symlinks resolved as far as the path exists.
std::string resolvedPath(const std::string& path) {
  char buffer[PATH_MAX];
  if (::realpath(path.c_str(), buffer)) return buffer;
  const std::string folder = folderOf(path);
  if (::realpath(folder.c_str(), buffer)) return std::string(buffer) + "/" + baseName(path);
  return path;
}

}  // namespace

int openRegularFile(const std::string& path) {
  struct stat before {};
  if (::stat(path.c_str(), &before) != 0)
    throw InputError(path, "", std::string("cannot open: ") + std::strerror(errno));
  if (!S_ISREG(before.st_mode)) throw InputError(path, "", "cannot open: " + kindOf(before.st_mode));
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw InputError(path, "", std::string("cannot open: ") + std::strerror(errno));
  struct stat after {};
  if (::fstat(fd, &after) != 0 || !S_ISREG(after.st_mode)) {
    ::close(fd);
    throw InputError(path, "", "cannot open: " + kindOf(after.st_mode));
  }
  // Reads of a regular file never block; clear the flag so stdio behaves as usual.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

std::FILE* openRegularFileStream(const std::string& path) {
  const int fd = openRegularFile(path);
  std::FILE* stream = ::fdopen(fd, "rb");
  if (!stream) {
    ::close(fd);
    throw SystemError(path + ": cannot open: " + std::strerror(errno));
  }
  return stream;
}

namespace {

// readRegularFile's body for either container of bytes.
template <typename Container>
Container readWhole(const std::string& path, std::uint64_t maxBytes, const std::string& limitName) {
  const int fd = openRegularFile(path);
  struct stat status {};
  ::fstat(fd, &status);
  const auto size = static_cast<std::uint64_t>(status.st_size);
  if (size > maxBytes) {
    ::close(fd);
    throw InputError(path, "",
                     "has " + std::to_string(size) + " bytes, more than the limit of " + std::to_string(maxBytes) +
                         (limitName.empty() ? "" : " (" + limitName + ")"));
  }
  Container bytes(static_cast<std::size_t>(size), 0);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "it became shorter while being read";
      ::close(fd);
      throw InputError(path, "", "cannot read: " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return bytes;
}

}  // namespace

std::string readRegularFile(const std::string& path, std::uint64_t maxBytes, const std::string& limitName) {
  return readWhole<std::string>(path, maxBytes, limitName);
}

std::vector<unsigned char> readRegularFileBytes(const std::string& path, std::uint64_t maxBytes,
                                                const std::string& limitName) {
  return readWhole<std::vector<unsigned char>>(path, maxBytes, limitName);
}

std::optional<FileId> FileId::ofPath(const std::string& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) return std::nullopt;
  return FileId{status.st_dev, status.st_ino};
}

std::optional<FileId> FileId::ofDescriptor(int fd) {
  struct stat status {};
  if (::fstat(fd, &status) != 0) return std::nullopt;
  return FileId{status.st_dev, status.st_ino};
}

std::optional<FileVersion> FileVersion::ofPath(const std::string& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) return std::nullopt;
  return FileVersion{{status.st_dev, status.st_ino},
                     status.st_size,
                     static_cast<long long>(status.st_mtim.tv_sec) * 1000000000LL + status.st_mtim.tv_nsec};
}

PathIdentity PathIdentity::of(const std::string& path) { return {FileId::ofPath(path), resolvedPath(path)}; }

bool sameFile(const std::string& a, const std::string& b) {
  return PathIdentity::of(a).sameFileAs(PathIdentity::of(b));
}

void requireOutputPath(const std::string& path) {
  if (path.empty()) throw InputError("", "", "an output path is empty");
  struct stat status {};
  if (::stat(path.c_str(), &status) == 0) {
    if (!S_ISREG(status.st_mode))
      throw InputError(
          path, "", "cannot write: it exists and is " + kindOf(status.st_mode) + " (only regular files are replaced)");
    return;
  }
  const std::string folder = folderOf(path);
  if (::stat(folder.c_str(), &status) != 0 || !S_ISDIR(status.st_mode))
    throw InputError(path, "", "cannot write: its folder " + folder + " does not exist");
}

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  if (target_.empty()) throw InputError("", "", "an output path is empty");
  struct stat status {};
  const bool exists = ::stat(target_.c_str(), &status) == 0;
  if (exists && !S_ISREG(status.st_mode))
    throw InputError(target_, "",
                     "cannot write: it exists and is " + kindOf(status.st_mode) + " (only regular files are replaced)");
  // The temporary is in the signal handler's table before it exists (a signal between creating and
  // registering it would leave it behind), so its name is made here rather than by mkstemp.
  int fd = -1;
  int error = 0;
  gCreating.fetch_add(1);
  while (gDying.load()) ::pause();  // a signal is removing the temporaries: start no new one
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temp_ = folderOf(target_) + "/." + baseName(target_) + "." + uniqueSuffix();
    slot_ = registerTemporary(temp_);
    fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0600);
    error = errno;
    if (fd >= 0) break;
    unregisterTemporary(slot_);
    slot_ = -1;
    temp_.clear();
    if (error != EEXIST) break;
  }
  gCreating.fetch_sub(1);
  if (fd < 0) {
    const std::string why = std::string("cannot write: ") + std::strerror(error);
    if (error == ENOENT || error == ENOTDIR) throw InputError(target_, "", why + " (its folder does not exist)");
    throw SystemError(target_ + ": " + why);
  }
  // The temporary is made 0600; an output gets the target's mode, or what a new file would get.
  ::fchmod(fd, exists ? (status.st_mode & 07777) : (0666 & ~currentUmask()));
  stream_ = ::fdopen(fd, "wb");
  if (!stream_) {
    ::close(fd);
    discard();
    throw SystemError(target_ + ": cannot write: " + std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::discard() {
  if (stream_) std::fclose(stream_);
  stream_ = nullptr;
  if (!temp_.empty()) ::unlink(temp_.c_str());
  unregisterTemporary(slot_);
  slot_ = -1;
}

void AtomicFile::commit() {
  if (committed_) return;
  const bool written = std::fflush(stream_) == 0 && !std::ferror(stream_);
  const int error = errno;
  const bool closed = std::fclose(stream_) == 0;
  stream_ = nullptr;
  if (!written || !closed) {
    discard();
    throw SystemError(target_ + ": write failed: " + std::strerror(written ? errno : error));
  }
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    const int renameError = errno;
    discard();
    throw SystemError(target_ + ": cannot replace: " + std::strerror(renameError));
  }
  committed_ = true;
  unregisterTemporary(slot_);
  slot_ = -1;
}

void writeFileAtomically(const std::string& target, const std::string& bytes) {
  AtomicFile file(target);
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file.stream()) != bytes.size())
    throw SystemError(target + ": write failed: " + std::strerror(errno));
  file.commit();
}

std::string readStandardInput(std::uint64_t maxBytes, const std::string& limitName) {
  if (::isatty(STDIN_FILENO))
    throw InputError(kStandardStream, "", "standard input is a terminal; pipe the file into it (cat model.glb | ...)");
  std::string bytes;
  char chunk[65536];
  for (;;) {
    const ssize_t n = ::read(STDIN_FILENO, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(kStandardStream, "", std::string("cannot read: ") + std::strerror(errno));
    if (n == 0) return bytes;
    if (bytes.size() + static_cast<std::size_t>(n) > maxBytes)
      throw InputError(kStandardStream, "",
                       "has more than " + std::to_string(maxBytes) + " bytes, the limit" +
                           (limitName.empty() ? "" : " (" + limitName + ")"));
    bytes.append(chunk, static_cast<std::size_t>(n));
  }
}

void writeStandardOutput(const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(STDOUT_FILENO, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw SystemError(std::string("standard output: cannot write: ") + std::strerror(n < 0 ? errno : EIO));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace quatview
