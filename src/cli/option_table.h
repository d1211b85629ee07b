#pragma once
// The option table (options.cpp): every command with its usage line, summary and options, each option
// with its handler. The parser looks flags up in it and applies them through it, and everything that describes the
// command line is generated from it: --help, `help COMMAND`, the man page, the shell completions and the synopses in
// README.md and docs/CLI.md (option_docs.h).
#include <string>
#include <vector>

namespace quatview {

// Where a command's flags land (options.cpp): the Command being parsed and the parts of it that flags
// several commands share (the view, the loader's options, ...).
struct OptionTarget;
// What a flag does with its value (the value is "" for a switch); throws InputError naming the flag.
using OptionHandler = void (*)(OptionTarget& target, const std::string& flag, const std::string& value);

// One row: everything about a flag, so adding a row is all it takes to add one (the parser applies the
// handler to each flag given, in order; the docs are generated from the rest).
struct OptionSpec {
  const char* name;   // "--size"
  const char* value;  // "WxH", or nullptr for a switch
  const char* help;
  OptionHandler apply;
  const char* alias = nullptr;  // another spelling the parser takes for `name` ("--output" for "-o")
};

struct CommandSpec {
  const char* name;
  const char* usage;
  const char* summary;
  std::vector<OptionSpec> options;
};

const std::vector<CommandSpec>& commandSpecs();

// The closing paragraphs of --help: how rotation flags compose, and the exit codes.
extern const char* const kRotationFlagsText;
extern const char* const kExitCodesText;

}  // namespace quatview
