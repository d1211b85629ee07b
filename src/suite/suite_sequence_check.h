#pragma once
// A sequence case checked: its frames (drawn by RenderSession::renderFrames, as `render` draws a
// sequence) compared one by one with the frames of its baseline, DIR/NAME.webp, with the case's metric.
#include <cstddef>
#include <string>

#include "commands/render_session.h"
#include "suite/suite.h"
#include "suite/suite_run.h"

namespace quatview {

// The case fails when the frame counts or sizes differ or any frame fails; its entry (docs/CLI.md,
// "Sequence cases") names the first failing frame and the worst. `frames` is null when drawing failed
// (`error` says why). With --update the baseline is rewritten whole (one file, AtomicFile); with
// --report every frame's expected, actual and diff PNG is written to cases/NAME/frames/.
CaseOutcome checkSequence(const SuiteCase& c, std::size_t index, const RenderSession::Frames* frames,
                          const std::string& error, double drawSeconds, const SuiteRunSettings& settings);

}  // namespace quatview
