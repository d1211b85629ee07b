// Build-time tool: writes what option_docs.h generates from the option table.
//   quatview_option_docs man VERSION OUT | bash OUT | zsh OUT | fish OUT
//   quatview_option_docs check FILE.md...   (exit 1 when a file's generated blocks are out of date)
//   quatview_option_docs update FILE.md...  (rewrite them in place)
// The blocks: the synopsis (README.md, docs/CLI.md) and, where a file has it, the list of drawn
// extensions (docs/CLI.md, from gltf/extensions.h).
#include <cstdio>
#include <exception>
#include <string>

#include "cli/option_docs.h"
#include "core/files.h"
#include "gltf/extensions.h"

int main(int argc, char** argv) {
  using namespace quatview;
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "man" && argc == 4) {
      writeFileAtomically(argv[3], manPage(argv[2]));
    } else if ((mode == "bash" || mode == "zsh" || mode == "fish") && argc == 3) {
      writeFileAtomically(argv[2], mode == "bash"  ? bashCompletion()
                                   : mode == "zsh" ? zshCompletion()
                                                   : fishCompletion());
    } else if ((mode == "check" || mode == "update") && argc >= 3) {
      int stale = 0;
      for (int i = 2; i < argc; ++i) {
        const std::string text = readRegularFile(argv[i], 1u << 24);
        std::string fresh = withSynopsis(text);
        if (fresh.find("<!-- drawn-extensions -->") != std::string::npos) fresh = withDrawnExtensions(fresh);
        if (fresh == text) continue;
        if (mode == "update") {
          writeFileAtomically(argv[i], fresh);
          std::printf("%s: generated blocks updated\n", argv[i]);
        } else {
          std::fprintf(stderr, "%s: a generated block differs from its table (quatview_option_docs update %s)\n",
                       argv[i], argv[i]);
          stale = 1;
        }
      }
      return stale;
    } else {
      std::fprintf(stderr,
                   "usage: quatview_option_docs man VERSION OUT | bash|zsh|fish OUT | check|update FILE.md...\n");
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quatview_option_docs: %s\n", e.what());
    return 3;
  }
  return 0;
}
