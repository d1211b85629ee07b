#pragma once
// Shared by the libFuzzer harnesses that read a file by path (keyframes, recordings, PNG, PFM): each
// input is written to a file in a private per-process directory, on tmpfs when there is one
// (/dev/shm), so an execution costs no disk I/O. FuzzInput removes it again; after a crash the
// directory keeps the input.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>
#include <vector>

namespace quatview_fuzz {

inline const std::string& directory() {
  static const std::string made = [] {
    const char* tmp = std::getenv("TMPDIR");
    struct stat status {};
    std::string base =
        tmp && *tmp ? tmp : (::stat("/dev/shm", &status) == 0 && S_ISDIR(status.st_mode) ? "/dev/shm" : "/tmp");
    return base + "/quatview-fuzz-" + std::to_string(::getpid());
  }();
  return made;
}

// The input as the file `name` in the private directory, for the life of this object.
class FuzzInput {
 public:
  FuzzInput(const char* name, const std::uint8_t* data, std::size_t size) : path_(directory() + "/" + name) {
    if (::mkdir(directory().c_str(), 0700) != 0 && errno != EEXIST) fail(directory());
    std::FILE* out = std::fopen(path_.c_str(), "wb");
    if (!out || (size > 0 && std::fwrite(data, 1, size, out) != size) || std::fclose(out) != 0) fail(path_);
  }
  ~FuzzInput() {
    std::remove(path_.c_str());
    ::rmdir(directory().c_str());  // fails (harmlessly) while another file is still there
  }
  FuzzInput(const FuzzInput&) = delete;
  FuzzInput& operator=(const FuzzInput&) = delete;
  const std::string& path() const { return path_; }
  // Another file in the same directory (e.g. for a round trip), removed with this one.
  std::string sibling(const char* name) {
    siblings_.push_back(directory() + "/" + name);
    return siblings_.back();
  }

 private:
  static void fail(const std::string& what) {
    std::perror(what.c_str());
    std::abort();
  }
  std::string path_;
  struct Siblings : std::vector<std::string> {
    ~Siblings() {
      for (const std::string& s : *this) std::remove(s.c_str());
    }
  };
  Siblings siblings_;
};

inline bool verbose() {
  static const bool on = std::getenv("QUATVIEW_FUZZ_VERBOSE") != nullptr;
  return on;
}

// Anything but the expected error type is a bug: print it and abort (libFuzzer saves the input).
[[noreturn]] inline void unexpected(const char* harness, const std::exception* e) {
  if (e)
    std::fprintf(stderr, "%s: %s escaped (not the expected error): %s\n", harness, typeid(*e).name(), e->what());
  else
    std::fprintf(stderr, "%s: a non-std exception escaped\n", harness);
  std::abort();
}

// A property of a successful read that does not hold.
[[noreturn]] inline void broken(const char* harness, const std::string& what) {
  std::fprintf(stderr, "%s: %s\n", harness, what.c_str());
  std::abort();
}

}  // namespace quatview_fuzz
