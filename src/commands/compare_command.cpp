// quatview compare: two PNGs, their difference by the tolerance and fraction, a diff image.
#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands/commands.h"
#include "core/error.h"
#include "image/compare.h"
#include "image/image_sink.h"
#include "image/png.h"

namespace quatview {
namespace {

Image readImage(const std::string& path, std::uint64_t maxBytes) {
  try {
    return readPng(path, maxBytes);
  } catch (const ImageError& e) {
    throw InputError(path, "", e.what());
  }
}

}  // namespace

int runCompare(const CompareCommandOptions& options) {
  const Image actual = readImage(options.actual, options.maxImageBytes);
  const Image reference = readImage(options.reference, options.maxImageBytes);
  if (actual.width != reference.width || actual.height != reference.height)
    throw InputError(options.actual, "",
                     "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) +
                         " differs from the reference's " + std::to_string(reference.width) + "x" +
                         std::to_string(reference.height) + " (" + options.reference + ")");
  const CompareResult result = compareImages(actual, reference, options.compare);
  if (!options.diff.empty()) writeImage(options.diff, makeDiffImage(actual, reference, options.compare));
  if (options.json) {
    nlohmann::ordered_json j;
    j["differingPixels"] = result.differingPixels;
    j["totalPixels"] = result.totalPixels;
    j["differingFraction"] = result.differingFraction;
    j["tolerance"] = options.compare.channelTolerance;
    j["maxFraction"] = options.compare.maxDifferingFraction;
    j["maxChannelDifference"] = result.maxChannelDifference;
    j["rmse"] = result.rmse;
    j["psnr"] = std::isinf(result.psnr) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(result.psnr);
    j["result"] = result.matches ? "match" : "differ";
    if (!options.diff.empty()) j["diffImage"] = options.diff;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << formatCompareResult(result, options.compare);
    if (!options.diff.empty()) std::cout << "diff image: " << options.diff << "\n";
  }
  return result.matches ? kExitOk : kExitDiffer;
}

}  // namespace quatview
