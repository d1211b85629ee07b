#pragma once
// Everything that describes the command line, generated from the option table (option_table.h), so
// none of it is kept in step by hand: the man page, the bash, zsh and fish completions, and the
// Markdown synopsis that README.md and docs/CLI.md hold between `<!-- synopsis -->` markers.
// quatview_option_docs (generate_option_docs.cpp) writes them at build time; a test checks the docs.
#include <string>
#include <vector>

namespace quatview {

std::string manPage(const std::string& version);  // roff, man(7)
std::string bashCompletion();
std::string zshCompletion();
std::string fishCompletion();
std::string markdownSynopsis();  // a fenced block of every command's usage and flags

// `text` with its synopsis block (between "<!-- synopsis -->" and "<!-- /synopsis -->") replaced by
// markdownSynopsis(); throws std::invalid_argument when the markers are missing.
std::string withSynopsis(const std::string& text);

}  // namespace quatview
