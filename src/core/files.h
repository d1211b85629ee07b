#pragma once
// Files opened so that hostile paths cannot hurt: inputs are regular files only, never blocking (a FIFO or a
// device named as input is refused before it is opened), bounded before they are read; outputs are written
// to a temporary file beside the target and renamed over it only when complete, so a failure, a kill or a
// full disk never leaves the target lost or half-written.
#include <sys/types.h>
#include <cstdint>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace quatview {

// Opens `path` for reading if it is a regular file: stat before open (so a FIFO, device, socket or
// directory is never opened), O_NONBLOCK|O_CLOEXEC, and fstat after (the file may have been swapped in
// between). Returns the descriptor; the caller closes it. Throws InputError(path, "", reason).
int openRegularFile(const std::string& path);

// openRegularFile as a stdio stream ("rb"); the caller fcloses it.
std::FILE* openRegularFileStream(const std::string& path);

// Reads a regular file whole. A file larger than `maxBytes` is refused before anything is allocated
// (InputError naming the limit and `limitName`, e.g. "--max-file-bytes").
std::string readRegularFile(const std::string& path, std::uint64_t maxBytes, const std::string& limitName = "");
// The same, as bytes (a model's buffers and images, read once into the vector that keeps them).
std::vector<unsigned char> readRegularFileBytes(const std::string& path, std::uint64_t maxBytes,
                                                const std::string& limitName = "");

// Which file a path or descriptor names: its device and inode, the same through hard links, symlinks and ./.
struct FileId {
  dev_t device = 0;
  ino_t inode = 0;
  // The file's identity, or nullopt when there is none (no such file, or stat fails). stat only: a FIFO
  // named here is never opened.
  static std::optional<FileId> ofPath(const std::string& path);
  static std::optional<FileId> ofDescriptor(int fd);
  bool operator==(const FileId& o) const { return device == o.device && inode == o.inode; }
  bool operator!=(const FileId& o) const { return !(*this == o); }
  bool operator<(const FileId& o) const { return device != o.device ? device < o.device : inode < o.inode; }
};

// A file's identity and the version of its contents (size, modification time to the nanosecond): what
// tells a changed file from the one seen before (the caches, view --watch). A file replaced by rename is
// another identity, so it is a change too.
struct FileVersion {
  FileId id;
  off_t size = 0;
  long long modifiedNs = 0;
  static std::optional<FileVersion> ofPath(const std::string& path);  // stat only
  bool operator==(const FileVersion& o) const { return id == o.id && size == o.size && modifiedNs == o.modifiedNs; }
  bool operator!=(const FileVersion& o) const { return !(*this == o); }
};

// A path as the checks of a command's files compare them: the FileId of an existing file, and the
// absolute path with the existing part resolved (symlinks followed), which names a file still to be made.
struct PathIdentity {
  std::optional<FileId> id;
  std::string resolved;
  static PathIdentity of(const std::string& path);
  // The same file: one FileId when both exist, else one resolved path.
  bool sameFileAs(const PathIdentity& o) const { return id && o.id ? *id == *o.id : resolved == o.resolved; }
};

// True when `a` and `b` name the same file (PathIdentity::sameFileAs).
bool sameFile(const std::string& a, const std::string& b);

// Throws InputError(path, "", reason) unless `path` can be an output: it exists and is a regular file, or
// it does not exist and its folder does. The check AtomicFile makes, for checking every output of a
// command before any work.
void requireOutputPath(const std::string& path);

// An output written whole or not at all. The constructor refuses a target that exists and is not a
// regular file (InputError: it is never unlinked or written through) and creates `.NAME.XXXXXX` (O_EXCL) in the
// target's folder; commit() renames it over the target. Destroyed without commit() (an exception, a
// failed write), only the temporary is removed. SIGINT, SIGTERM and SIGHUP remove open temporaries too.
class AtomicFile {
 public:
  explicit AtomicFile(std::string target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& target() const { return target_; }
  const std::string& tempPath() const { return temp_; }
  // The temporary as a stdio stream, opened for writing.
  std::FILE* stream() { return stream_; }
  // Flushes and closes the temporary and renames it over the target. Throws SystemError when a write
  // failed (a full disk is noticed here at the latest).
  void commit();

 private:
  void discard();
  std::string target_, temp_;
  std::FILE* stream_ = nullptr;
  int slot_ = -1;  // in the signal handler's list of temporaries
  bool committed_ = false;
};

// Removes every AtomicFile temporary open now, and starts no new one after (a thread that tries waits
// for ever), for a process about to end without unwinding: the signal handler, the thumbnailer's
// watchdog before _exit. Async-signal-safe.
void removeOpenTemporaries();

// Writes `bytes` to `target` through an AtomicFile.
void writeFileAtomically(const std::string& target, const std::string& bytes);

// "-" as a file name: standard input for a model, standard output for `-o`.
inline constexpr const char* kStandardStream = "-";

// Reads standard input to its end, within `maxBytes`: past it, InputError("-", "", ...) naming the limit and
// `limitName`, read no further than one 64 KiB block past it. A terminal is refused (it would wait for typing).
std::string readStandardInput(std::uint64_t maxBytes, const std::string& limitName = "");

// Writes `bytes` to standard output whole (short writes and EINTR retried), for an output made complete
// in memory first. Throws SystemError "standard output: cannot write: <reason>" (exit 3).
void writeStandardOutput(const std::string& bytes);

}  // namespace quatview
