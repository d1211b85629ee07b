#include "core/json_input.h"

#include <optional>
#include <utility>
#include <vector>

#include "core/error.h"

namespace quatview {
namespace {

using DomBuilder = nlohmann::detail::json_sax_dom_parser<Json>;

// One element of the streamed array while it is parsed: its own DOM and value count.
struct Element {
  Json value;
  DomBuilder builder;
  std::size_t values = 0;
  Element() : builder(value) {}
  Element(const Element&) = delete;
  Element& operator=(const Element&) = delete;
};

class StreamingReader : public nlohmann::json_sax<Json> {
 public:
  StreamingReader(const std::string& path, const JsonStream* stream) : path_(path), stream_(stream), outer_(root_) {}

  Json take() { return std::move(root_); }

  bool null() override {
    return value([](DomBuilder& b) { return b.null(); });
  }
  bool boolean(bool v) override {
    return value([v](DomBuilder& b) { return b.boolean(v); });
  }
  bool number_integer(number_integer_t v) override {
    return value([v](DomBuilder& b) { return b.number_integer(v); });
  }
  bool number_unsigned(number_unsigned_t v) override {
    return value([v](DomBuilder& b) { return b.number_unsigned(v); });
  }
  bool number_float(number_float_t v, const string_t& text) override {
    return value([v, &text](DomBuilder& b) { return b.number_float(v, text); });
  }
  bool string(string_t& v) override {
    return value([&v](DomBuilder& b) { return b.string(v); });
  }
  bool binary(binary_t& v) override {
    return value([&v](DomBuilder& b) { return b.binary(v); });
  }
  bool start_object(std::size_t n) override {
    return start(false, [n](DomBuilder& b) { return b.start_object(n); });
  }
  bool start_array(std::size_t n) override {
    return start(true, [n](DomBuilder& b) { return b.start_array(n); });
  }
  bool key(string_t& k) override {
    frames_.back().key = k;
    return builder().key(k);
  }
  bool end_object() override {
    return end([](DomBuilder& b) { return b.end_object(); });
  }
  bool end_array() override {
    return end([](DomBuilder& b) { return b.end_array(); });
  }

  bool parse_error(std::size_t /*position*/, const std::string& /*token*/,
                   const nlohmann::detail::exception& e) override {
    if (e.id == 406)  // a number too large for a double, e.g. 1e999: nlohmann names no place, we do
      throw InputError(path_, place(), "must be a finite number (" + jsonMessage(e) + ")");
    throw InputError(path_, "", "invalid JSON: " + jsonMessage(e));
  }

 private:
  struct Frame {
    bool array;
    std::size_t count;  // array: elements completed so far = index of the one being parsed
    std::string key;    // object: the last key read
  };

  // The place of the value being parsed now, e.g. "keyframes[1].time".
  std::string place() const {
    std::string text;
    for (const Frame& frame : frames_) {
      if (frame.array) {
        text += "[" + std::to_string(frame.count) + "]";
      } else if (!frame.key.empty()) {
        text += (text.empty() ? "" : ".") + frame.key;
      }
    }
    return text;
  }

  // True when the next value is an element of the streamed array.
  bool atStreamedArray() const { return streaming_ && !element_ && frames_.size() == 2; }

  DomBuilder& builder() { return element_ ? element_->builder : outer_; }

  void count() {
    std::size_t& values = element_ ? element_->values : outerValues_;
    if (++values > kMaxJsonValuesPerPart)
      throw InputError(path_, place(),
                       "has more than " + std::to_string(kMaxJsonValuesPerPart) + " JSON values (the limit)");
  }

  // A new element of the streamed array begins: it gets its own DOM.
  void beginElement() {
    const std::size_t index = frames_.back().count;
    if (index >= stream_->maxElements)
      throw InputError(
          path_, stream_->key,
          "has more than " + std::to_string(stream_->maxElements) + " " + stream_->elementsName + " (the limit)");
    element_.emplace();
  }

  void finishElement() {
    const std::size_t index = frames_.back().count;
    Json done = std::move(element_->value);
    element_.reset();
    stream_->onElement(done, index);
  }

  void completed() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().count;
  }

  template <typename Forward>
  bool value(Forward forward) {
    const bool startsElement = atStreamedArray();
    if (startsElement) beginElement();
    count();
    forward(builder());
    if (startsElement) finishElement();
    completed();
    return true;
  }

  template <typename Forward>
  bool start(bool array, Forward forward) {
    if (frames_.size() >= kMaxJsonDepth)
      throw InputError(path_, place(), "JSON nested more than " + std::to_string(kMaxJsonDepth) + " levels deep");
    // The streamed array itself: the outer DOM gets it empty, its elements go one by one to the callback.
    const bool streamStarts =
        array && stream_ && frames_.size() == 1 && !frames_[0].array && frames_[0].key == stream_->key && !element_;
    if (streamStarts) {
      if (streamed_) throw InputError(path_, stream_->key, "is given twice");
      streamed_ = streaming_ = true;
    } else if (atStreamedArray()) {
      beginElement();
      elementDepth_ = frames_.size() + 1;
    }
    count();
    forward(builder());
    frames_.push_back({array, 0, ""});
    return true;
  }

  template <typename Forward>
  bool end(Forward forward) {
    forward(builder());
    frames_.pop_back();
    if (element_ && frames_.size() + 1 == elementDepth_) {
      finishElement();
    } else if (streaming_ && frames_.size() == 1) {
      streaming_ = false;  // the streamed array ended
    }
    completed();
    return true;
  }

  const std::string& path_;
  const JsonStream* stream_;
  Json root_;
  DomBuilder outer_;
  std::size_t outerValues_ = 0;
  std::vector<Frame> frames_;
  bool streaming_ = false;  // inside the streamed array, at its top level or deeper
  bool streamed_ = false;   // the streamed array was seen
  std::optional<Element> element_;
  std::size_t elementDepth_ = 0;  // frames_.size() inside the current structured element
};

}  // namespace

std::string jsonMessage(const nlohmann::json::exception& e) {
  const std::string text = e.what();
  const std::size_t end = text.find("] ");
  return end == std::string::npos ? text : text.substr(end + 2);
}

Json parseJson(const std::string& text, const std::string& path, const JsonStream* stream) {
  StreamingReader reader(path, stream);
  Json::sax_parse(text, &reader, Json::input_format_t::json, /*strict=*/true);
  return reader.take();
}

}  // namespace quatview
