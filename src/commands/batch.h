#pragma once
// `quatview render --batch JOBS.jsonl|-`: one render job per line (a JSON object of render options by
// their long names, docs/CLI.md), all in one process through one RenderSession. A bad job is reported
// with its line number and the batch goes on.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cli/options.h"

namespace quatview {

inline constexpr std::size_t kMaxJobLineBytes = 65536;  // one job's line, newline excluded
inline constexpr std::size_t kMaxBatchJobs = 100000;    // jobs (non-blank, non-comment lines) in one batch
inline constexpr std::size_t kMaxBatchFiles = 1000000;  // files the jobs read and write, every frame counted

// Runs every job; returns 0 when all were written, 2 when any job was bad, 3 when a write failed (a full
// disk). Throws InputError when the jobs file cannot be read, SystemError when there is no GL.
int runBatch(const std::string& jobs, const BatchDefaults& defaults);

// One line of a batch file -> the job's options in the line's order. Throws InputError (where: the JSON
// pointer) when the line is not a JSON object of strings, numbers, booleans and lists of those, or names
// a key twice.
std::vector<JobOption> parseJobLine(const std::string& line);

}  // namespace quatview
