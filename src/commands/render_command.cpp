// quatview render: one image, a sequence, or (batch.cpp) many jobs, through a RenderSession.
#include <unistd.h>

#include "commands/commands.h"
#include "commands/render_session.h"
#include "core/error.h"
#include "core/files.h"

namespace quatview {

int runRender(const RenderOptions& options) {
  if (options.output == kStandardStream && ::isatty(STDOUT_FILENO))
    throw InputError("", "-o",
                     "- writes the PNG to standard output, which is a terminal; redirect it (> out.png) or pipe it");
  RenderSession session(RenderSession::Jobs::One);
  session.renderJob(options);
  for (const RenderSession::Failure& failure : session.collect(true)) std::rethrow_exception(failure.error);
  return kExitOk;
}

}  // namespace quatview
