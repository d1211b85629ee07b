#pragma once
// `quatview render --batch JOBS.jsonl|-`: one render job per line (a JSON object of render options by
// their long names, docs/CLI.md), all in one process through one RenderSession. A bad job is reported
// with its line number and the batch goes on.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli/options.h"

namespace quatview {

inline constexpr std::size_t kMaxJobLineBytes = 65536;  // one job's line, newline excluded
inline constexpr std::size_t kMaxBatchJobs = 100000;    // jobs (non-blank, non-comment lines) in one batch
inline constexpr std::size_t kMaxBatchFiles = 1000000;  // files the jobs read and write, every frame counted

// Runs every job; returns 0 when all were written, 2 when any job was bad, 3 when a write failed (a full
// disk). Throws InputError when the jobs file cannot be read, SystemError when there is no GL.
int runBatch(const BatchCommand& batch);

// One option of a batch job as its JSON line gives it: "model", "output", or a render option's long name
// without the dashes ("size", "axis-angle").
struct JobOption {
  enum class Kind { Value, List, True, False };
  std::string name;
  Kind kind = Kind::Value;
  std::vector<std::string> values;  // one for Value, any number for List, none for True and False
};

// One line of a batch file -> the job's options in the line's order. Throws InputError (where: the JSON
// pointer) when the line is not a JSON object of strings, numbers, booleans and lists of those, or names
// a key twice.
std::vector<JobOption> parseJobLine(const std::string& line);

// A batch job as the command line it stands for, parsed and checked by parseCommandLine as that command
// line would be: `render MODEL DEFAULTS... JOB...`, where a default is dropped when the job names the
// same option, and every default rotation flag is dropped when the job has one (the job's rotation flags
// compose among themselves; they replace the defaults' instead of composing with them). A switch is true
// (given) or false (not given, and the default's dropped); a list repeats a repeatable option (the table's
// Repeat::Many). Throws InputError (where: the flag, or the job's JSON pointer for a value of the wrong type).
CommandLine parseBatchJob(const BatchDefaults& defaults, const std::vector<JobOption>& job);

}  // namespace quatview
