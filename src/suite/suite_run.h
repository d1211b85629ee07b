#pragma once
// One process's run of suite cases: each case drawn by one RenderSession exactly as `render --batch`
// draws its job, then checked (its baseline read and compared, the orientation read back, the report's
// images and the updated baseline written) on a second thread while the next case draws.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "commands/render_session.h"
#include "core/work_queue.h"
#include "suite/suite.h"

namespace quatview {

// What every case of a run shares.
struct SuiteRunSettings {
  std::string baselines;  // the folder of NAME.png
  SuiteUpdate update = SuiteUpdate::None;
  std::string report;  // "" for no report: no images are written
  std::uint64_t maxImageBytes = kDefaultMaxImageBytes;
};

// A case's outcome: its entry of the results document (docs/CLI.md) and, when its baseline was written,
// the line that says so.
struct CaseOutcome {
  std::size_t index = 0;  // in Suite::cases
  std::string entry;      // the case's entry of the results document, as compact JSON text
  std::string updated;    // "" when no baseline was written
  bool failing = false;   // counts for the exit status: failed, an error, or new, and not mended by --update
};

class SuiteRunner {
 public:
  // Its destructor finishes the checks queued (outcomes not taken are dropped).
  SuiteRunner(const Suite& suite, SuiteRunSettings settings);

  // Draws case `index` and queues its check (waits while two are queued). A bad case (its model, camera,
  // animation) is that case's error; throws SystemError when there is no OpenGL at all.
  void run(std::size_t index);
  // The outcomes finished since the last call, in run order; with `all`, waits for every queued one.
  std::vector<CaseOutcome> take(bool all = false);

 private:
  struct Drawn {
    std::size_t index;
    std::optional<Image> image;                   // a single image's case
    std::optional<RenderSession::Frames> frames;  // a sequence's
    std::optional<RenderSession::Measured> measured;
    std::string error;  // the render's failure, one line
    double seconds;
  };
  CaseOutcome check(Drawn& drawn) const;
  CaseOutcome checkOrError(Drawn& drawn) const;

  const Suite& suite_;
  const SuiteRunSettings settings_;
  RenderSession session_{RenderSession::Jobs::Many};
  WorkQueue<Drawn, CaseOutcome> checks_;  // last: its thread checks with the members above
};

}  // namespace quatview
