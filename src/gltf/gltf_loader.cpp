#include "gltf/gltf_loader.h"

#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/rotation.h"
#include "gltf/compressed_data.h"
#include "gltf/gltf_accessors.h"
#include "gltf/gltf_builder.h"
#include "gltf/gltf_checks.h"
#include "gltf/gltf_document.h"
#include "gltf/model_source.h"
#include "image/image_decode.h"

namespace quatview {
namespace {

// A few bytes of an image header can ask for gigabytes. Checked from the header before decoding
// (image_decode.h): each side, and the decoded bytes of all images together against --limit
// image-bytes (RGBA, as the builder receives them; 16-bit and HDR images count two and four bytes per
// channel).
constexpr int kMaxImageSide = 8192;

// The checks, the JSON library's own destructor and the conversion of "extensions" to tinygltf::Value
// recurse into nested JSON, so deep nesting would overflow the stack. glTF itself nests about six levels.
constexpr int kMaxJsonDepth = 128;

// --- Checks before the JSON is parsed ---------------------------------------------------------------

// Rejects JSON nested deeper than kMaxJsonDepth before anything recurses into it. `where` names the
// first levels of the deep member (e.g. "meshes[0].extras"); the scan only tracks strings and
// brackets, which is enough on valid JSON, and on invalid JSON the parser reports the syntax error.
void checkJsonDepth(const std::string& path, const std::string& text, const char* what) {
  struct Level {
    bool array = false;
    std::size_t index = 0;
    std::string key;
  };
  std::vector<Level> levels;
  std::string lastString;
  bool inString = false, escaped = false;
  for (std::size_t at = 0; at < text.size(); ++at) {
    const char c = text[at];
    if (inString) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
      else if (levels.size() <= 4 && lastString.size() < 64)
        lastString += c;
      continue;
    }
    switch (c) {
      case '"':
        inString = true;
        lastString.clear();
        break;
      case ':':
        if (!levels.empty()) levels.back().key = lastString;
        break;
      case ',':
        if (!levels.empty() && levels.back().array) ++levels.back().index;
        break;
      case ']':
      case '}':
        if (!levels.empty()) levels.pop_back();
        break;
      case '[':
      case '{': {
        if (static_cast<int>(levels.size()) == kMaxJsonDepth) {
          std::string where;
          for (std::size_t i = 0; i < levels.size() && i < 4; ++i) {
            const Level& level = levels[i];
            if (level.array)
              where += "[" + std::to_string(level.index) + "]";
            else if (!level.key.empty())
              where += (where.empty() ? "" : ".") + level.key;
          }
          throw InputError(path, where,
                           "JSON nested more than " + std::to_string(kMaxJsonDepth) + " levels deep (at byte " +
                               std::to_string(at) + " of " + what + ")");
        }
        Level level;
        level.array = c == '[';
        levels.push_back(level);
        break;
      }
      default: break;
    }
  }
}

// The model's images decoded: each image's bytes (what the pre-pass read for its uri, or its bufferView's
// range of its buffer) must have a readable header and a size within kMaxImageSide and --limit
// image-bytes before anything is decoded; those that pass are decoded together on the machine's cores.
struct ImageDecoding {
  std::uint64_t decodedBytes = 0;
  std::string where, reason;                            // the first failure that refuses the file (a budget)
  std::vector<std::pair<int, std::string>> notDecoded;  // images drawn without: (index, why)

  bool fail(const std::string& at, const std::string& why) {
    where = at;
    reason = why;
    return false;
  }
  // Checks every image and decodes those that pass into model.images; false at the first refusal.
  bool run(tinygltf::Model& model, std::vector<std::optional<Bytes>>& files, const LoadLimits& limits);
};

bool ImageDecoding::run(tinygltf::Model& model, std::vector<std::optional<Bytes>>& files, const LoadLimits& limits) {
  std::vector<int> pendingIndices;
  std::vector<EncodedImage> pending;
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    const int index = static_cast<int>(i);
    const tinygltf::Image& image = model.images[i];
    const std::string place = indexed("images", index);
    const unsigned char* bytes = nullptr;
    std::size_t length = 0;
    if (i < files.size() && files[i]) {
      bytes = files[i]->data();
      length = files[i]->size();
    } else if (image.bufferView >= 0) {
      // The pre-pass checked both indices; the range must lie inside the buffer.
      const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(image.bufferView)];
      const Bytes& buffer = model.buffers[static_cast<std::size_t>(view.buffer)].data;
      const std::string viewName = indexed("bufferViews", image.bufferView);
      if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
        return fail(place, viewName + " (bytes " + std::to_string(view.byteOffset) + " + " +
                               std::to_string(view.byteLength) + ") runs past the end of " +
                               indexed("buffers", view.buffer) + " (" + std::to_string(buffer.size()) + " bytes)");
      bytes = buffer.data() + view.byteOffset;
      length = view.byteLength;
    } else {
      continue;  // no bytes were read for it (the pre-pass said why)
    }
    ImageHeader header;
    if (const std::string problem = readImageHeader(bytes, length, header); !problem.empty()) {
      notDecoded.emplace_back(index, problem);
      continue;
    }
    if (header.format == "KTX2") continue;  // KHR_texture_basisu: its textures are drawn from their fallback
    const int w = header.width, h = header.height;
    if (w > kMaxImageSide || h > kMaxImageSide)
      return fail(place, std::to_string(w) + "x" + std::to_string(h) + " pixels is larger than the limit of " +
                             std::to_string(kMaxImageSide) + " pixels a side");
    const std::uint64_t decoded =
        std::uint64_t(w) * std::uint64_t(h) * 4u * static_cast<std::uint64_t>(header.bytesPerChannel);
    const std::uint64_t limit = limits.imageBytes;
    if (decoded > limit || decodedBytes > limit - decoded)
      return fail(place, "decoding it (" + std::to_string(w) + "x" + std::to_string(h) +
                             ") would take the file's images to " + std::to_string(decodedBytes + decoded) +
                             " bytes, more than the limit of " + std::to_string(limit) +
                             " (--limit image-bytes=N raises it)");
    decodedBytes += decoded;
    pendingIndices.push_back(index);
    if (i < files.size() && files[i])
      pending.push_back({std::move(*files[i]), header});
    else
      pending.push_back({Bytes(bytes, bytes + length), header});
  }
  std::vector<DecodedImage> decoded;
  std::vector<std::string> problems;
  decodeImages(pending, decoded, problems);
  for (std::size_t i = 0; i < decoded.size(); ++i) {
    const int index = pendingIndices[i];
    if (!problems[i].empty()) {
      notDecoded.emplace_back(index, pending[i].header.format + ": " + problems[i]);
      continue;
    }
    tinygltf::Image& image = model.images[static_cast<std::size_t>(index)];
    image.image = std::move(decoded[i].pixels);
    image.width = decoded[i].width;
    image.height = decoded[i].height;
    image.component = 4;
    image.bits = decoded[i].bits;
    image.pixel_type =
        decoded[i].bits == 16 ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  }
  return true;
}

// --- The load: the model source, the pre-pass and decoders, the document, the builder -----------------

// Bytes of JSON under every "extras": quatview never reads them, but the parsed document holds them
// (at many times their size), so their total is a limit.
std::uint64_t extrasBytes(const nlohmann::json& value, std::string& firstPointer, const std::string& pointer,
                          std::uint64_t limit, std::uint64_t& total) {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string p = pointer + "/" + it.key();
      if (it.key() == "extras") {
        total += it->dump().size();
        if (total > limit && firstPointer.empty()) firstPointer = p;
      } else {
        extrasBytes(*it, firstPointer, p, limit, total);
      }
    }
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i)
      extrasBytes(value[i], firstPointer, pointer + "/" + std::to_string(i), limit, total);
  }
  return total;
}

// Whether an issue stops a load: what changes the picture, and with --strict every warning too.
bool blocks(const Issue& issue, bool strict) { return issue.refuses || (strict && issue.severity != Severity::Info); }

class Loader {
 public:
  // collectAll: go on to the data checks after a structural error too (validate reports everything).
  Loader(const std::string& path, const LoadOptions& options, bool collectAll)
      : path_(path), options_(options), collectAll_(collectAll) {}

  // Runs every step while nothing refuses the file; problems go to issues(). Throws InputError when
  // the file cannot be read at all.
  std::optional<LoadedScene> run();
  std::vector<Issue>& issues() { return issues_; }

 private:
  std::optional<LoadedScene> runSteps();
  bool refused() const {
    for (const Issue& i : issues_)
      if (blocks(i, options_.strict)) return true;
    return false;
  }
  void refuse(const std::string& code, const std::string& pointer, const std::string& message) {
    issues_.push_back({Severity::Error, code, pointer, message, true});
  }
  // Reads the bytes every buffer and image URI names (data: URIs decoded), or refuses the URI.
  void readResources();
  std::optional<Bytes> readUri(const std::string& uri, const std::string& pointer);
  // Decodes the compressed data (compressed_data.h), so the rest reads a plain document.
  void decodeCompressed();

  const std::string& path_;
  const LoadOptions& options_;
  const bool collectAll_;
  std::vector<Issue> issues_;
  CheckedFacts facts_;  // the pre-pass's verdicts the builder trusts
  ModelFile file_;
  nlohmann::json root_;
  std::vector<std::optional<Bytes>> buffers_, images_;
  std::uint64_t resourceBytes_ = 0;
};

std::optional<Bytes> Loader::readUri(const std::string& uri, const std::string& pointer) {
  const std::string shown = "\"" + shortened(uri) + "\"";
  if (uri.compare(0, 5, "data:") == 0) {
    std::string mime, reason;
    auto bytes = decodeDataUri(uri, mime, reason);
    if (!bytes) refuse("INVALID_URI", pointer, "the data URI " + reason);
    return bytes;
  }
  const ResolvedUri resolved = resolveUri(path_, uri, options_.resourceDirs);
  if (resolved.file.empty()) {
    refuse("QUATVIEW_URI_NOT_READ", pointer, shown + " " + resolved.reason);
    return std::nullopt;
  }
  const std::uint64_t limit = options_.limits.fileBytes;
  try {
    Bytes bytes = readRegularFileBytes(resolved.file, limit - std::min(limit, resourceBytes_), "--limit file-bytes");
    resourceBytes_ += bytes.size();
    return bytes;
  } catch (const InputError& e) {
    // The reason only: the resolved path is inside the allowed folders, but the URI is what the file says.
    refuse("IO_ERROR", pointer, "cannot read " + shown + ": " + e.reason());
    return std::nullopt;
  }
}

void Loader::readResources() {
  for (const char* array : {"buffers", "images"}) {
    const bool buffers = std::string(array) == "buffers";
    auto& out = buffers ? buffers_ : images_;
    const auto items = root_.find(array);
    if (items == root_.end() || !items->is_array()) continue;
    out.resize(items->size());
    for (std::size_t i = 0; i < items->size(); ++i) {
      const nlohmann::json& item = (*items)[i];
      const std::string pointer = "/" + std::string(array) + "/" + std::to_string(i);
      const auto uri = item.find("uri");
      if (uri != item.end() && uri->is_string())
        out[i] = readUri(uri->get<std::string>(), pointer + "/uri");
      else if (buffers && i == 0 && file_.bin)  // a GLB's first buffer is its BIN chunk
        out[i] = std::move(*file_.bin);
    }
  }
}

void Loader::decodeCompressed() {
  const std::uint64_t limit = options_.limits.fileBytes;
  DecodeBudget budget{limit - std::min(limit, resourceBytes_)};
  decodeMeshoptViews(root_, buffers_, budget, issues_);
  decodeDracoPrimitives(root_, buffers_, options_.limits, budget, issues_);
  chooseTextureSources(root_, issues_);
}

std::optional<LoadedScene> Loader::run() {
  try {
    return runSteps();
  } catch (const nlohmann::json::exception& e) {
    // The checks read the document defensively; should one still meet a value of an unexpected type,
    // the file is refused like any other bad input, never as a failure of quatview.
    refuse("QUATVIEW_JSON", "", "unexpected JSON: " + shortened(e.what(), 200));
    return std::nullopt;
  }
}

std::optional<LoadedScene> Loader::runSteps() {
  file_ = readModelFile(path_, options_.limits);
  issues_ = file_.issues;
  if (refused()) return std::nullopt;  // a broken GLB container
  checkJsonDepth(path_, file_.json, file_.binary ? "the JSON chunk" : "the file");
  try {
    root_ = nlohmann::json::parse(file_.json);
  } catch (const nlohmann::json::exception& e) {  // a syntax error, or a number past double's range
    std::string what = e.what();
    if (const auto bracket = what.find("] "); what.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
      what = what.substr(bracket + 2);
    refuse("INVALID_JSON", "", "invalid JSON: " + shortened(what, 200));
    return std::nullopt;
  }
  std::string().swap(file_.json);
  if (!root_.is_object()) {
    refuse("INVALID_JSON", "", "the JSON is not an object");
    return std::nullopt;
  }
  std::string extrasPointer;
  std::uint64_t extrasTotal = 0;
  extrasBytes(root_, extrasPointer, "", options_.limits.extrasBytes, extrasTotal);
  if (!extrasPointer.empty())
    refuse("QUATVIEW_EXTRAS_TOO_LARGE", extrasPointer,
           "the file's \"extras\" reach " + std::to_string(extrasTotal) + " bytes, more than the limit of " +
               std::to_string(options_.limits.extrasBytes) + " (--limit extras-bytes=N)");
  facts_ = checkDocument(root_, file_.binary, file_.bin.has_value(), issues_);
  if (refused() && !collectAll_) return std::nullopt;
  readResources();
  decodeCompressed();
  checkData(root_, buffers_, images_, issues_);
  if (refused()) return std::nullopt;

  // Each buffer's bytes, byteLength long (a GLB chunk's padding, a longer file cut); a buffer no view
  // reads may have none.
  std::vector<Bytes> buffers;
  if (auto items = root_.find("buffers"); items != root_.end()) {
    std::vector<bool> read(items->size(), false);
    if (auto views = root_.find("bufferViews"); views != root_.end())
      for (const auto& view : *views) read[view["buffer"].get<std::size_t>()] = true;
    for (std::size_t i = 0; i < items->size(); ++i) {
      Bytes bytes = i < buffers_.size() && buffers_[i] ? std::move(*buffers_[i]) : Bytes();
      if (bytes.empty() && read[i]) {
        refuse("BUFFER_MISSING_GLB_DATA", "/buffers/" + std::to_string(i), "the buffer has no data (no uri)");
        return std::nullopt;
      }
      if (!bytes.empty()) bytes.resize((*items)[i]["byteLength"].get<std::size_t>());
      buffers.push_back(std::move(bytes));
    }
  }
  tinygltf::Model model = documentModel(root_, std::move(buffers));
  root_ = nlohmann::json();
  ImageDecoding images;
  if (!images.run(model, images_, options_.limits)) {
    refuse("IMAGE_DATA_INVALID", pointerFromDotted(images.where), images.reason);
    return std::nullopt;
  }
  images_.clear();
  // An image that cannot be decoded is drawn without (the validator reads only its header): one warning
  // each, unless the pre-pass has one already (IMAGE_UNRECOGNIZED_FORMAT).
  std::sort(images.notDecoded.begin(), images.notDecoded.end());
  for (const auto& [index, why] : images.notDecoded) {
    const std::string pointer = "/images/" + std::to_string(index);
    if (std::none_of(issues_.begin(), issues_.end(), [&](const Issue& i) { return i.pointer == pointer; }))
      issues_.push_back({Severity::Warning, "QUATVIEW_IMAGE_NOT_DECODED", pointer,
                         "could not be decoded (" + why + "); the textures using it are drawn without it", false});
  }
  LoadedScene loaded;
  for (const Issue& i : issues_)
    loaded.warnings.push_back((i.pointer.empty() ? "" : dottedPointer(i.pointer) + ": ") + i.message);
  try {
    loaded.scene = buildScene(path_, model, options_, facts_, images.decodedBytes, loaded.warnings);
  } catch (const InputError& e) {
    refuse("QUATVIEW_LOAD_ERROR", pointerFromDotted(e.where()), e.reason());
    return std::nullopt;
  }
  return loaded;
}

}  // namespace

LoadedScene loadGltf(const std::string& path, const LoadOptions& options) {
  Loader loader(path, options, false);
  std::optional<LoadedScene> loaded = loader.run();
  for (const Issue& i : loader.issues())
    if (blocks(i, options.strict))
      throw InputError(path, dottedPointer(i.pointer),
                       i.message + (i.refuses ? "" : " (--strict refuses " + i.code + ")"));
  if (!loaded) throw InputError(path, "", "could not be loaded");
  return std::move(*loaded);
}

ValidationReport validateGltf(const std::string& path, const LoadOptions& options) {
  Loader loader(path, options, true);
  loader.run();
  ValidationReport report;
  report.issues = std::move(loader.issues());
  return report;
}

}  // namespace quatview
