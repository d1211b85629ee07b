// libFuzzer harness for quatview::loadGltf (see README.md in this directory).
//
// Every input is written to a file in a private per-process directory and loaded from there: tinygltf
// needs a path (it resolves relative URIs against the file's directory) and .glb is recognised by its
// magic bytes, so one file name serves both kinds. The directory is empty apart from the model, so a
// relative URI finds nothing unless it climbs out with "..".
//
// InputError is the expected outcome for a bad file. Anything else is a bug: another exception type
// (reported below, then abort), a crash, a sanitizer report, a timeout or an allocation over the
// fuzzer's limits.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "core/error.h"
#include "gltf/gltf_loader.h"

namespace {

struct Paths {
  std::string directory, model;
};

const Paths& paths() {
  static const Paths p = [] {
    const char* tmp = std::getenv("TMPDIR");
    Paths made;
    made.directory = std::string(tmp && *tmp ? tmp : "/tmp") + "/quatview-fuzz-" + std::to_string(getpid());
    made.model = made.directory + "/model.gltf";
    return made;
  }();
  return p;
}

void writeFile(const std::string& file, const std::uint8_t* data, std::size_t size) {
  std::FILE* out = std::fopen(file.c_str(), "wb");
  if (!out || (size > 0 && std::fwrite(data, 1, size, out) != size) || std::fclose(out) != 0) {
    std::perror(file.c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool verbose = std::getenv("QUATVIEW_FUZZ_VERBOSE") != nullptr;
  // Made and removed for every input, so a normal exit leaves nothing behind (after a crash the
  // directory keeps the input).
  const Paths& p = paths();
  if (mkdir(p.directory.c_str(), 0700) != 0 && errno != EEXIST) {
    std::perror(p.directory.c_str());
    std::abort();
  }
  const std::string& file = p.model;
  writeFile(file, data, size);
  try {
    quatview::LoadedScene loaded = quatview::loadGltf(file);
    (void)loaded;
  } catch (const quatview::InputError& e) {
    // Expected for a bad file. QUATVIEW_FUZZ_VERBOSE=1 prints the message (for looking at single inputs).
    if (verbose) std::fprintf(stderr, "InputError: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_gltf_loader: %s escaped loadGltf (not InputError): %s\n", typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz_gltf_loader: a non-std exception escaped loadGltf\n");
    std::abort();
  }
  std::remove(file.c_str());
  rmdir(p.directory.c_str());
  return 0;
}
