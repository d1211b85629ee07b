#pragma once
// A `quatview test` suite file (docs/CLI.md, "Suites"): cases, each a `render --batch` job with a name
// and what it is checked against, read and checked whole before anything renders.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cli/options.h"
#include "image/metrics.h"

namespace quatview {

inline constexpr std::uint64_t kMaxSuiteBytes = 64ull << 20;  // the suite file
inline constexpr std::size_t kMaxSuiteNameBytes = 100;        // a case's name (a file name: NAME.png)

struct SuiteCase {
  std::string name;      // unique (ignoring case), [A-Za-z0-9._-], not starting with '.' or '-'
  std::string pointer;   // where the case is in the file, "/cases/3" (or "LINE" of a JSON Lines file)
  RenderOptions render;  // the batch job, its paths relative to the suite's folder already resolved; a
                         // sequence (render.sequence()) is compared frame by frame
  MetricOptions metric;
  std::optional<double> verifyDegrees;  // "verify": the orientation read back within this many degrees
  std::vector<std::string> warnings;    // the job's, as the parser gave them
};

struct Suite {
  std::string path;    // as given
  std::string folder;  // the folder relative paths in it start from ("" for the working directory)
  std::vector<SuiteCase> cases;
};

// Reads and checks `path`: JSON (an object {"defaults": {...}, "cases": [...]} or a plain array of cases)
// or, for a name ending in .jsonl, JSON Lines (a case per line; blank and # lines skipped). Throws
// InputError(path, pointer, reason) for the first bad thing (`suite.json: /cases/3/name: duplicate name
// "box"`; JSON Lines: `suite.jsonl:4: /name: ...`).
Suite readSuite(const std::string& path, const std::string& defaultModel);

// The baseline of a case: DIR/NAME.png, or for a sequence DIR/NAME.webp (its frames as one lossless
// animated WebP, as `render -o NAME.webp` writes it, so an update replaces the whole sequence at once).
std::string baselinePath(const std::string& folder, const SuiteCase& c);

// The default baseline folder of a suite: SUITE_STEM.baselines beside it.
std::string defaultBaselines(const std::string& suitePath);

// Whether the case belongs to shard `index` (1-based) of `total`: by a hash of its name alone, so a
// case keeps its shard when others are added.
bool inShard(const std::string& name, int index, int total);

}  // namespace quatview
