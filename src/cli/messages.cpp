#include "cli/messages.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <iostream>

#include "core/error.h"

namespace quatview {
namespace {

// Atomic: the model loads on a second thread while the first makes the context, and both may report.
std::atomic<Verbosity> current{Verbosity::Normal};

}  // namespace

void setVerbosity(Verbosity verbosity) { current = verbosity; }

Verbosity verbosity() { return current; }

std::string shownInput(const std::string& path) { return path == "-" ? "- (standard input)" : path; }

void printWarning(const std::string& path, const std::string& text) {
  if (current == Verbosity::Quiet) return;
  std::cerr << messageLine("quatview: warning: ", (path.empty() ? "" : shownInput(path) + ": ") + text) + "\n";
}

bool showProgress() { return current != Verbosity::Quiet && isatty(STDERR_FILENO); }

void printVerbose(const std::string& text) {
  if (current == Verbosity::Verbose) std::cerr << messageLine("quatview: ", text) + "\n";  // one write per line
}

void StepTimer::done(const std::string& text) const {
  if (current != Verbosity::Verbose) return;
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  char time[32];
  std::snprintf(time, sizeof time, " (%.1f ms)", ms);
  printVerbose(text + time);
}

std::string inputErrorLine(const InputError& error) {
  // "-" named alone would read as a typo: say which stream it is.
  const std::string text =
      error.path() == "-" ? InputError(shownInput(error.path()), error.where(), error.reason()).what() : error.what();
  return messageLine("quatview: error: ", text);
}

}  // namespace quatview
