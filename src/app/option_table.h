#pragma once
// The option table (options.cpp): every command with its usage line, summary and options. The parser
// looks flags up in it, and everything that describes the command line is generated from it: --help,
// `help COMMAND`, the man page, the shell completions and the synopses in README.md and docs/CLI.md
// (option_docs.h).
#include <string>
#include <vector>

namespace quatview {

struct OptionSpec {
  const char* name;   // "--size"
  const char* value;  // "WxH", or nullptr for a switch
  const char* help;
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
