#pragma once
// What quatview says on stderr besides the one-line error of a failure (main.cpp prints that always),
// decided in one place: warnings and progress unless --quiet; with --verbose also what was loaded, the
// OpenGL backend, what was written and how long each step took.
#include <chrono>
#include <string>

#include "core/error.h"

namespace quatview {

enum class Verbosity { Quiet, Normal, Verbose };

// Set once, from the command line, before any work.
void setVerbosity(Verbosity verbosity);
Verbosity verbosity();

// A file name as messages show it: "-" is "- (standard input)" (or standard output, for an output).
std::string shownInput(const std::string& path);

// The line main() prints for a bad flag or file: "quatview: error: PATH: where: reason" (standard input
// named as such).
std::string inputErrorLine(const InputError& error);

// "quatview: warning: PATH: text" (PATH left out when empty), unless --quiet.
void printWarning(const std::string& path, const std::string& text);

// Whether progress lines ("\rquatview: frame 3/10") are drawn: stderr is a terminal and not --quiet.
bool showProgress();

// "quatview: text", with --verbose only.
void printVerbose(const std::string& text);

// Times one step for --verbose: `done("loaded X")` prints "quatview: loaded X (12.3 ms)".
class StepTimer {
 public:
  StepTimer() : start_(std::chrono::steady_clock::now()) {}
  void done(const std::string& text) const;

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace quatview
