#include "commands/batch.h"

#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <iostream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "commands/commands.h"
#include "commands/render_session.h"
#include "commands/sequence.h"
#include "core/error.h"
#include "core/files.h"

namespace quatview {
namespace {

using Json = nlohmann::ordered_json;  // the line's order: rotation flags compose in it

// A JSON value as the text the command line would give: a string as is, a number as JSON writes it.
std::string valueText(const Json& value, const std::string& pointer) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number()) return value.dump();
  throw InputError("", pointer, "must be a string, a number, true, false or a list of strings and numbers");
}

// The jobs, line by line, from a descriptor (a regular file or standard input), never holding more than
// one line: a line over kMaxJobLineBytes is skipped up to its newline and reported.
class LineReader {
 public:
  explicit LineReader(int fd) : fd_(fd) {}

  // The next line (without its newline); false at the end. `tooLong`: the line was skipped.
  // `beforeWaiting` runs when no input is ready yet (a pipe): a batch finishes its writes meanwhile.
  template <typename BeforeWaiting>
  bool next(std::string& line, bool& tooLong, BeforeWaiting beforeWaiting) {
    line.clear();
    tooLong = false;
    for (;;) {
      for (; start_ < end_; ++start_) {
        const char c = buffer_[start_];
        if (c == '\n') {
          ++start_;
          return true;
        }
        if (line.size() < kMaxJobLineBytes)
          line += c;
        else
          tooLong = true;
      }
      if (eof_) return !line.empty() || tooLong;
      pollfd ready{fd_, POLLIN, 0};
      if (::poll(&ready, 1, 0) == 0) beforeWaiting();
      const ssize_t got = ::read(fd_, buffer_, sizeof buffer_);
      if (got < 0 && errno == EINTR) continue;
      if (got < 0 && errno == EAGAIN) {  // a non-blocking descriptor: wait for it
        ::poll(&ready, 1, -1);
        continue;
      }
      if (got < 0) throw SystemError(std::string("cannot read the jobs: ") + std::strerror(errno));
      start_ = 0;
      end_ = static_cast<std::size_t>(got);
      eof_ = got == 0;
    }
  }

 private:
  int fd_;
  char buffer_[65536];
  std::size_t start_ = 0, end_ = 0;
  bool eof_ = false;
};

// A file's name as the batch compares them: the absolute path with symlinks resolved (for a file not made
// yet, its folder's), so ./a.png and a.png are one file.
std::string resolvedPath(const std::string& path) {
  char buffer[PATH_MAX];
  if (::realpath(path.c_str(), buffer)) return buffer;
  const auto slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return (::realpath(folder.c_str(), buffer) ? std::string(buffer) : folder) + "/" + name;
}

// What every job read and wrote so far: a job may not write what an earlier job wrote or read, nor read
// what an earlier job writes (its PNG may still be on its way).
class BatchFiles {
 public:
  explicit BatchFiles(const std::string& jobs) {
    if (jobs != "-") files_[resolvedPath(jobs)] = {"the jobs file", 0, false};
  }

  void claim(const RenderOptions& o, std::size_t line) {
    std::vector<std::pair<std::string, std::string>> inputs, outputs;  // (what, path)
    inputs.emplace_back("MODEL", o.model.empty() ? defaultModelPath() : o.model);
    if (!o.keyframes.empty()) inputs.emplace_back("--keyframes", o.keyframes);
    if (!o.light.environment.empty() && !o.light.none()) inputs.emplace_back("--environment", o.light.environment);
    if (o.sequence()) {
      const int frames = o.motion.fps > 0 ? 1 : sequenceFrameCount(o);  // with --fps: the first frame stands for all
      for (int k = 0; k < frames; ++k) outputs.emplace_back("-o", framePath(o.output, k));
    } else {
      outputs.emplace_back("-o", o.output);
    }
    if (!o.depth.empty()) outputs.emplace_back("--depth", o.depth);
    if (files_.size() + inputs.size() + outputs.size() > kMaxBatchFiles)
      throw InputError("", "", "the batch names more than " + std::to_string(kMaxBatchFiles) + " files");
    std::vector<std::pair<std::string, Use>> claimed;
    for (const auto& [what, path] : inputs) {
      const std::string key = resolvedPath(path);
      const auto found = files_.find(key);
      if (found != files_.end() && found->second.written)
        throw InputError("", what, "\"" + path + "\" is " + describe(found->second) + "; refusing to read it");
      claimed.push_back({key, {what, line, false}});
    }
    for (const auto& [what, path] : outputs) {
      const std::string key = resolvedPath(path);
      const auto found = files_.find(key);
      if (found != files_.end())
        throw InputError("", what, "\"" + path + "\" is " + describe(found->second) + "; refusing to overwrite it");
      claimed.push_back({key, {what, line, true}});
    }
    for (auto& [key, use] : claimed) files_.emplace(key, use);  // an input read again keeps its first use
  }

 private:
  struct Use {
    std::string what;
    std::size_t line;
    bool written;
  };
  static std::string describe(const Use& use) {
    if (use.line == 0) return use.what;
    return "the " + std::string(use.written ? "output" : "input") + " " + use.what + " of line " +
           std::to_string(use.line);
  }
  std::map<std::string, Use> files_;
};

}  // namespace

std::vector<JobOption> parseJobLine(const std::string& line) {
  std::set<std::string> keys;
  std::string duplicate;
  // The parser keeps the first of two equal keys; a job that names one twice is refused instead.
  const Json::parser_callback_t noDuplicates = [&](int depth, Json::parse_event_t event, Json& parsed) {
    if (depth == 1 && event == Json::parse_event_t::key && !keys.insert(parsed.get<std::string>()).second)
      duplicate = parsed.get<std::string>();
    return true;
  };
  Json job;
  try {
    job = Json::parse(line, noDuplicates);
  } catch (const Json::parse_error& e) {
    throw InputError("", "", "not JSON (at byte " + std::to_string(e.byte) + ")");
  }
  if (!job.is_object())
    throw InputError("", "", "a job is a JSON object, e.g. {\"model\": \"m.glb\", \"output\": \"a.png\"}");
  if (!duplicate.empty()) throw InputError("", "/" + duplicate, "is given twice");
  std::vector<JobOption> options;
  for (const auto& [name, value] : job.items()) {
    const std::string pointer = "/" + name;
    JobOption option;
    option.name = name;
    if (value.is_boolean()) {
      option.kind = value.get<bool>() ? JobOption::Kind::True : JobOption::Kind::False;
    } else if (value.is_array()) {
      option.kind = JobOption::Kind::List;
      for (std::size_t i = 0; i < value.size(); ++i)
        option.values.push_back(valueText(value[i], pointer + "/" + std::to_string(i)));
    } else {
      option.values.push_back(valueText(value, pointer));
    }
    options.push_back(std::move(option));
  }
  return options;
}

int runBatch(const std::string& jobs, const BatchDefaults& defaults) {
  const bool fromStdin = jobs == "-";
  const std::string shown = fromStdin ? "<stdin>" : jobs;
  const int fd = fromStdin ? STDIN_FILENO : openRegularFile(jobs);
  struct Closer {
    int fd;
    ~Closer() {
      if (fd != STDIN_FILENO) ::close(fd);
    }
  } closer{fd};

  RenderSession session(RenderSession::Jobs::Many);
  BatchFiles files(jobs);
  LineReader reader(fd);
  const bool progress = showProgress();
  bool badJob = false, failedWrite = false, progressShown = false;
  const auto report = [&](std::size_t line, const std::string& kind, const std::string& text) {
    if (progressShown) std::cerr << "\n";
    progressShown = false;
    std::cerr << messageLine("quatview: " + kind + ": ", shown + ":" + std::to_string(line) + ": " + text) << "\n";
  };
  const auto reportFailures = [&](bool all) {
    for (const RenderSession::Failure& failure : session.collect(all)) {
      try {
        std::rethrow_exception(failure.error);
      } catch (const InputError& e) {
        badJob = true;
        report(failure.tag, "error", e.what());
      } catch (const std::exception& e) {
        failedWrite = true;
        report(failure.tag, "error", e.what());
      }
    }
  };

  std::string text;
  bool tooLong = false;
  std::size_t lineNumber = 0, jobCount = 0;
  while (reader.next(text, tooLong, [&] { reportFailures(true); })) {
    ++lineNumber;
    const auto first = text.find_first_not_of(" \t\r");
    if (!tooLong && (first == std::string::npos || text[first] == '#')) continue;  // blank or a comment
    if (++jobCount > kMaxBatchJobs) {
      badJob = true;
      report(lineNumber, "error", "more than " + std::to_string(kMaxBatchJobs) + " jobs; the rest are not read");
      break;
    }
    try {
      if (tooLong)
        throw InputError("", "", "a job's line is longer than " + std::to_string(kMaxJobLineBytes) + " bytes");
      const Command command = parseBatchJob(defaults, parseJobLine(text));
      if (verbosity() != Verbosity::Quiet)
        for (const std::string& w : command.warnings) report(lineNumber, "warning", w);
      files.claim(command.render, lineNumber);
      session.renderJob(command.render, lineNumber);
    } catch (const InputError& e) {
      badJob = true;
      report(lineNumber, "error", e.what());
    } catch (const SystemError& e) {
      if (!session.started()) throw;  // no GL context: no job can render
      failedWrite = true;
      report(lineNumber, "error", e.what());
    }
    reportFailures(false);
    if (progress) {
      std::cerr << "\rquatview: job " << jobCount << " (line " << lineNumber << ")" << std::flush;
      progressShown = true;
    }
  }
  reportFailures(true);
  if (progressShown) std::cerr << "\n";
  return failedWrite ? kExitSystem : badJob ? kExitBadInput : kExitOk;
}

}  // namespace quatview
