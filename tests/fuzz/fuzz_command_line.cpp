// libFuzzer harness for the command line (src/cli: parseCommandLine, with the option table's values and
// every command's cross-flag and file checks; see README.md here). The input is argv, one word a line.
// Expected: a parsed command or InputError, for every command; nothing is run, rendered or written.
// Anything else escaping (std::invalid_argument from a value that reached the maths unchecked, a
// std::out_of_range, ...) is an internal error, exit 3, and aborts the harness.
#include <cstdint>
#include <cstdio>
#include <string>
#include <variant>
#include <vector>

#include "cli/options.h"
#include "core/error.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quatview;
  using namespace quatview_fuzz;
  if (size > 4096) return 0;  // argv of a person or a script; longer only repeats
  std::vector<std::string> args(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      if (args.size() == 64) return 0;
      args.emplace_back();
    } else {
      args.back() += static_cast<char>(data[i]);
    }
  }
  if (size == 0) args.clear();  // no arguments at all: the viewer of the bundled model
  try {
    const CommandLine line = parseCommandLine(args, "bundled.gltf");
    if (const auto* help = std::get_if<HelpCommand>(&line.command)) helpText(help->topic);
  } catch (const InputError& e) {
    if (verbose()) std::fprintf(stderr, "InputError: %s\n", e.what());
  } catch (const std::exception& e) {
    unexpected("fuzz_command_line", &e);
  } catch (...) {
    unexpected("fuzz_command_line", nullptr);
  }
  return 0;
}
