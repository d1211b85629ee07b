#pragma once
// The JSON files the app reads (keyframe files, recordings), parsed in linear time and bounded memory.
//
// nlohmann's callback parser (what a parser with a place tracker needs) is quadratic: at the end of
// every object or array it scans the whole enclosing container for a discarded value, so an array of
// 2x10^5 keys took 12 s. This reader is a SAX handler instead: it tracks the place itself
// ("keyframes[1].time", for errors nlohmann reports without a place, such as a number that overflows),
// builds the DOM with nlohmann's plain (linear) DOM builder, and hands the elements of one top-level
// array (the keys, the events) to a callback one at a time, so that array is never held as JSON.
#include <cstddef>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace quatview {

using Json = nlohmann::ordered_json;

// Deepest nesting accepted (a keyframe file needs 4 levels, a recording 4).
inline constexpr std::size_t kMaxJsonDepth = 64;
// Most values (scalars, arrays and objects) in the DOM outside the streamed array, and in each of its
// elements: what any valid file needs is a few dozen.
inline constexpr std::size_t kMaxJsonValuesPerPart = std::size_t{1} << 16;

// The top-level array read element by element.
struct JsonStream {
  std::string key;              // a field of the top-level object, e.g. "events"
  std::size_t maxElements = 0;  // more is an InputError at `key`, before the element is read
  std::string elementsName;     // for that message, e.g. "events"
  std::function<void(const Json& element, std::size_t index)> onElement;
};

// Parses `text`, the contents of `path` (for error messages). Throws InputError(path, where, reason):
// "invalid JSON: ..." (where ""), "must be a finite number (...)" for a number that overflows a double
// (where: its place), nesting deeper than kMaxJsonDepth, more than kMaxJsonValuesPerPart values in one
// part, more than stream.maxElements elements, the streamed field given twice. Returns the document;
// when `stream` is given and the top-level value is an object whose `stream->key` is an array, that
// array is left empty in the document (its elements went to stream->onElement, in order).
Json parseJson(const std::string& text, const std::string& path, const JsonStream* stream = nullptr);

// nlohmann's message without its "[json.exception.xxx.nnn] " prefix.
std::string jsonMessage(const nlohmann::json::exception& e);

}  // namespace quatview
