#include "gltf/model_source.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

#include "core/error.h"
#include "core/files.h"

namespace quatview {
namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67u;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534Au;
constexpr std::uint32_t kChunkBin = 0x004E4942u;

std::uint32_t readU32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

// Reads exactly `size` bytes at `offset`; false at the end of the file.
bool readAt(int fd, std::uint64_t offset, void* out, std::size_t size) {
  auto* bytes = static_cast<unsigned char*>(out);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pread(fd, bytes + done, size - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

struct Fd {
  int fd;
  ~Fd() { ::close(fd); }
};

// The model's bytes, wherever they are: a file read in place (pread), or standard input read into memory.
class ModelBytes {
 public:
  explicit ModelBytes(int fd, std::uint64_t size) : fd_(fd), size_(size) {}
  explicit ModelBytes(std::string bytes) : memory_(std::move(bytes)), size_(memory_.size()) {}
  std::uint64_t size() const { return size_; }
  // Exactly `size` bytes at `offset`; false past the end.
  bool read(std::uint64_t offset, void* out, std::size_t size) const {
    if (fd_ >= 0) return readAt(fd_, offset, out, size);
    if (offset > size_ || size > size_ - offset) return false;
    if (size > 0) std::memcpy(out, memory_.data() + offset, size);
    return true;
  }

 private:
  int fd_ = -1;
  std::string memory_;
  std::uint64_t size_;
};

std::string limitText(const char* name, std::uint64_t value) {
  return std::to_string(value) + " (--limit " + name + "=N)";
}

// A GLB container problem: where ("glb header", "glb chunk 1"), why, and the validator's code.
struct GlbProblem {
  const char* code;
  std::string where, reason;
};

void readGlb(const std::string& path, const ModelBytes& file, const LoadLimits& limits, ModelFile& out) {
  const std::uint64_t fileSize = file.size();
  out.binary = true;
  unsigned char header[12];
  if (fileSize < 12 || !file.read(0, header, 12))
    throw GlbProblem{"GLB_UNEXPECTED_END_OF_HEADER", "glb header",
                     "the file has " + std::to_string(fileSize) + " bytes; a GLB needs at least 12"};
  const std::uint32_t version = readU32(header + 4), length = readU32(header + 8);
  if (version != 2)
    throw GlbProblem{"GLB_INVALID_VERSION", "glb header", "version " + std::to_string(version) + " is not 2"};
  if (length > fileSize)
    throw InputError(
        path, "glb header",
        "declares " + std::to_string(length) + " bytes but the file has " + std::to_string(fileSize) + " (truncated)");
  if (length < fileSize)
    out.issues.push_back({Severity::Warning, "GLB_EXTRA_DATA", "",
                          std::to_string(fileSize - length) + " bytes after the end of the GLB stream are ignored"});
  if (length % 4 != 0)
    out.issues.push_back({Severity::Error, "GLB_LENGTH_UNALIGNED", "",
                          "declared length " + std::to_string(length) + " is not a multiple of 4"});
  std::uint64_t offset = 12;
  bool sawJson = false, sawBin = false;
  for (int chunk = 0; offset < length; ++chunk) {
    const std::string where = "glb chunk " + std::to_string(chunk);
    unsigned char chunkHeader[8];
    if (length - offset < 8 || !file.read(offset, chunkHeader, 8))
      throw GlbProblem{"GLB_UNEXPECTED_END_OF_CHUNK_HEADER", where, "header runs past the end of the file"};
    const std::uint32_t chunkLength = readU32(chunkHeader), type = readU32(chunkHeader + 4);
    if (chunkLength > length - offset - 8)
      throw GlbProblem{"GLB_CHUNK_TOO_BIG", where,
                       std::to_string(chunkLength) + " bytes run past the end of the file (" +
                           std::to_string(length - offset - 8) + " bytes left)"};
    if (chunkLength % 4 != 0)
      out.issues.push_back({Severity::Error, "GLB_CHUNK_LENGTH_UNALIGNED", "",
                            where + ": length " + std::to_string(chunkLength) + " is not a multiple of 4"});
    const std::uint64_t data = offset + 8;
    if (chunk == 0) {
      if (type != kChunkJson) throw GlbProblem{"GLB_UNEXPECTED_FIRST_CHUNK", where, "the first chunk must be JSON"};
      if (chunkLength == 0) throw GlbProblem{"GLB_EMPTY_CHUNK", where, "the JSON chunk is empty"};
      if (chunkLength > limits.jsonBytes)
        throw GlbProblem{"QUATVIEW_LIMIT", where,
                         "the JSON chunk has " + std::to_string(chunkLength) + " bytes, more than the limit of " +
                             limitText("json-bytes", limits.jsonBytes)};
      out.json.resize(chunkLength);
      if (!file.read(data, out.json.data(), chunkLength)) throw GlbProblem{"IO_ERROR", where, "cannot be read whole"};
      sawJson = true;
    } else if (type == kChunkJson) {
      throw GlbProblem{"GLB_DUPLICATE_CHUNK", where, "a second JSON chunk"};
    } else if (type == kChunkBin) {
      if (sawBin) throw GlbProblem{"GLB_DUPLICATE_CHUNK", where, "a second BIN chunk"};
      if (chunk != 1) throw GlbProblem{"GLB_UNEXPECTED_BIN_CHUNK", where, "the BIN chunk must be the second chunk"};
      sawBin = true;
      Bytes bin(chunkLength);
      if (chunkLength > 0 && !file.read(data, bin.data(), chunkLength))
        throw GlbProblem{"IO_ERROR", where, "cannot be read whole"};
      out.bin = std::move(bin);
    } else {
      out.issues.push_back({Severity::Warning, "GLB_UNKNOWN_CHUNK_TYPE", "",
                            where + ": unknown chunk type " + std::to_string(type) + " ignored"});
    }
    offset = data + chunkLength;
  }
  if (!sawJson) throw GlbProblem{"GLB_UNEXPECTED_END_OF_CHUNK_HEADER", "glb header", "the GLB has no JSON chunk"};
}

bool isAbsoluteOrScheme(const std::string& uri, std::string& why) {
  if (!uri.empty() && (uri[0] == '/' || uri[0] == '\\')) {
    why = "is an absolute path; only paths relative to the model's folder are read";
    return true;
  }
  // A scheme: ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":" (RFC 3986); a Windows drive letter too.
  std::size_t i = 0;
  if (!uri.empty() && std::isalpha(static_cast<unsigned char>(uri[0]))) {
    while (i < uri.size() &&
           (std::isalnum(static_cast<unsigned char>(uri[i])) || uri[i] == '+' || uri[i] == '-' || uri[i] == '.'))
      ++i;
    if (i < uri.size() && uri[i] == ':') {
      why = "has the scheme \"" + shortened(uri.substr(0, i), 20) + ":\"; only relative file paths are read";
      return true;
    }
  }
  return false;
}

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// RFC 3986 percent-decoding; false for a '%' not followed by two hex digits or for a decoded NUL.
bool percentDecode(const std::string& in, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out += in[i];
      continue;
    }
    if (i + 2 >= in.size()) return false;
    const int high = hexValue(in[i + 1]), low = hexValue(in[i + 2]);
    if (high < 0 || low < 0) return false;
    const char c = static_cast<char>(high * 16 + low);
    if (c == '\0') return false;
    out += c;
    i += 2;
  }
  return true;
}

std::string realPath(const std::string& path) {
  char buffer[PATH_MAX];
  return ::realpath(path.c_str(), buffer) ? std::string(buffer) : std::string();
}

bool isInside(const std::string& file, const std::string& folder) {
  if (folder.empty()) return false;
  if (folder == "/" || file == folder) return true;  // the folder itself: refused later as a directory
  return file.size() > folder.size() && file.compare(0, folder.size(), folder) == 0 && file[folder.size()] == '/';
}

// How following a relative URI from `base` (a resolved folder) ended.
enum class Walk { Found, Missing, Outside };

// Resolves `relative` against `base` one component at a time, following symlinks by hand, and never
// looks at a path (not even with lstat) unless it is an allowed folder, inside one, or on the way down
// to one: so a file outside them is refused without being examined. `file` is the resolved path.
Walk walkContained(const std::string& base, const std::string& relative, const std::vector<std::string>& allowed,
                   std::string& file) {
  const auto mayExamine = [&](const std::string& path) {
    for (const std::string& folder : allowed)
      if (isInside(path, folder) || isInside(folder, path)) return true;  // inside, or an ancestor of it
    return false;
  };
  std::vector<std::string> pending;  // components still to walk, the next one last
  const auto push = [&](const std::string& path) {
    std::vector<std::string> parts;
    for (std::size_t at = 0; at <= path.size();) {
      const std::size_t end = std::min(path.find('/', at), path.size());
      if (end > at) parts.push_back(path.substr(at, end - at));
      at = end + 1;
    }
    pending.insert(pending.end(), parts.rbegin(), parts.rend());
  };
  std::string current = base;
  push(relative);
  for (int links = 0; !pending.empty();) {
    const std::string part = pending.back();
    pending.pop_back();
    if (part == ".") continue;
    if (part == "..") {
      const auto slash = current.find_last_of('/');
      current = slash == 0 || slash == std::string::npos ? "/" : current.substr(0, slash);
      continue;
    }
    const std::string next = (current == "/" ? "" : current) + "/" + part;
    if (!mayExamine(next)) return Walk::Outside;
    struct stat status {};
    if (::lstat(next.c_str(), &status) != 0) return Walk::Missing;
    if (!S_ISLNK(status.st_mode)) {
      current = next;
      continue;
    }
    char target[PATH_MAX];
    const ssize_t length = ::readlink(next.c_str(), target, sizeof target - 1);
    if (length <= 0 || ++links > 40) return Walk::Missing;  // a loop of links, or unreadable
    const std::string link(target, static_cast<std::size_t>(length));
    if (link[0] == '/') current = "/";
    push(link);
  }
  for (const std::string& folder : allowed)
    if (isInside(current, folder)) {
      file = current;
      return Walk::Found;
    }
  return Walk::Outside;
}

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

std::string shortened(const std::string& text, std::size_t limit) {
  std::string clean;
  for (char c : text) clean += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? ' ' : c;
  if (clean.size() <= limit) return clean;
  const std::size_t keep = limit > 5 ? limit - 3 : limit;
  return clean.substr(0, keep / 2 + keep % 2) + "..." + clean.substr(clean.size() - keep / 2);
}

namespace {

ModelFile readModelBytes(const std::string& path, const ModelBytes& file, const LoadLimits& limits) {
  const std::uint64_t size = file.size();
  ModelFile out;
  unsigned char magic[4] = {};
  if (size >= 4 && file.read(0, magic, 4) && readU32(magic) == kGlbMagic) {
    try {
      readGlb(path, file, limits, out);
    } catch (const GlbProblem& problem) {
      out.json.clear();
      out.issues.push_back({Severity::Error, problem.code, "", problem.where + ": " + problem.reason, true});
    }
    return out;
  }
  if (size > limits.jsonBytes)
    throw InputError(path, "",
                     "has " + std::to_string(size) + " bytes of JSON, more than the limit of " +
                         limitText("json-bytes", limits.jsonBytes));
  out.json.resize(static_cast<std::size_t>(size));
  if (size > 0 && !file.read(0, out.json.data(), out.json.size())) throw InputError(path, "", "cannot be read whole");
  std::size_t first = 0;
  while (first < out.json.size() && std::isspace(static_cast<unsigned char>(out.json[first]))) ++first;
  if (first == out.json.size() || out.json[first] != '{')
    throw InputError(path, "", "not a glTF file (neither JSON nor a binary glTF header)");
  return out;
}

}  // namespace

ModelFile readModelFile(const std::string& path, const LoadLimits& limits) {
  if (path == kStandardStream)  // read whole, within the same budget as a file, before anything is parsed
    return readModelBytes(path, ModelBytes(readStandardInput(limits.fileBytes, "--limit file-bytes")), limits);
  Fd file{openRegularFile(path)};
  struct stat status {};
  ::fstat(file.fd, &status);
  const auto size = static_cast<std::uint64_t>(status.st_size);
  if (size > limits.fileBytes)
    throw InputError(
        path, "",
        "has " + std::to_string(size) + " bytes, more than the limit of " + limitText("file-bytes", limits.fileBytes));
  return readModelBytes(path, ModelBytes(file.fd, size), limits);
}

ResolvedUri resolveUri(const std::string& modelPath, const std::string& uri,
                       const std::vector<std::string>& resourceDirs) {
  ResolvedUri result;
  std::string decoded;
  if (!percentDecode(uri, decoded)) {
    result.reason = "is not a valid URI (a '%' not followed by two hex digits, or an encoded NUL)";
    return result;
  }
  if (decoded.empty()) {
    result.reason = "is empty";
    return result;
  }
  if (isAbsoluteOrScheme(decoded, result.reason)) return result;
  if (modelPath == kStandardStream) {
    result.reason =
        "names a file, and a model read from standard input has no folder to find it in (embed it as a "
        "data: URI, or give the model's file name)";
    return result;
  }
  std::vector<std::string> allowed = {realPath(folderOf(modelPath))};
  for (const std::string& dir : resourceDirs) allowed.push_back(realPath(dir));
  bool existsOutside = false;  // some base led outside the allowed folders
  for (const std::string& base : allowed) {
    if (base.empty()) continue;
    const Walk walk = walkContained(base, decoded, allowed, result.file);
    if (walk == Walk::Found) return result;
    existsOutside = existsOutside || walk == Walk::Outside;
  }
  result.file.clear();
  result.reason = existsOutside ? "leads outside the model's folder (and every --resource-dir); not read"
                                : "names no file in the model's folder" +
                                      std::string(resourceDirs.empty() ? "" : " or a --resource-dir");
  return result;
}

std::optional<Bytes> decodeDataUri(const std::string& uri, std::string& mimeType, std::string& reason) {
  const auto comma = uri.find(',');
  if (uri.compare(0, 5, "data:") != 0 || comma == std::string::npos) {
    reason = "is not a data URI (data:[<media type>][;base64],<data>)";
    return std::nullopt;
  }
  std::string header = uri.substr(5, comma - 5);
  bool base64 = false;
  if (header.size() >= 7 && header.compare(header.size() - 7, 7, ";base64") == 0) {
    base64 = true;
    header.resize(header.size() - 7);
  }
  mimeType = header.substr(0, header.find(';'));
  Bytes out;
  if (!base64) {
    std::string decoded;
    if (!percentDecode(uri.substr(comma + 1), decoded)) {
      reason = "has a malformed percent-encoding";
      return std::nullopt;
    }
    out.assign(decoded.begin(), decoded.end());
    return out;
  }
  const std::size_t begin = comma + 1;
  out.reserve((uri.size() - begin) / 4 * 3 + 3);
  std::uint32_t accumulator = 0;
  int bits = 0, padding = 0;
  for (std::size_t i = begin; i < uri.size(); ++i) {
    const char c = uri[i];
    int value;
    if (c >= 'A' && c <= 'Z')
      value = c - 'A';
    else if (c >= 'a' && c <= 'z')
      value = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      value = c - '0' + 52;
    else if (c == '+' || c == '-')
      value = 62;
    else if (c == '/' || c == '_')
      value = 63;
    else if (c == '=') {
      ++padding;
      continue;
    } else {
      reason = "has a character that is not base64 at position " + std::to_string(i);
      return std::nullopt;
    }
    if (padding > 0) {
      reason = "has base64 data after its '=' padding";
      return std::nullopt;
    }
    accumulator = (accumulator << 6) | static_cast<std::uint32_t>(value);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((accumulator >> bits) & 0xFF));
    }
  }
  return out;
}

}  // namespace quatview
