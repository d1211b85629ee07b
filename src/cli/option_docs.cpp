#include "cli/option_docs.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

#include "cli/option_table.h"
#include "viewer/viewer.h"

namespace quatview {
namespace {

constexpr const char* kSummary = "a glTF 2.0 viewer whose rotations are quaternions done right";
constexpr const char* kModelPattern = "*.@(gltf|glb|GLTF|GLB)";

std::vector<std::string> splitAlternatives(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t bar; (bar = text.find('|', start)) != std::string::npos; start = bar + 1)
    parts.push_back(text.substr(start, bar - start));
  parts.push_back(text.substr(start));
  return parts;
}

bool isLiteralWord(const std::string& word) {
  if (word.empty()) return false;
  for (char c : word)
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '-'))
      return false;
  return true;
}

// roff: a backslash is \e, a hyphen in a flag \-, and a line may not start with . or '.
std::string roff(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '\\' ? std::string("\\e") : c == '-' ? std::string("\\-") : std::string(1, c);
  return out;
}

std::string roffLine(const std::string& text) {
  const std::string line = roff(text);
  return (!line.empty() && (line[0] == '.' || line[0] == '\'')) ? "\\&" + line : line;
}

// Single quotes for the shells: ' becomes '\''.
std::string shellQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string joined(const std::vector<std::string>& words, const char* separator) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : separator) + w;
  return out;
}

// `text` with every `from` replaced by `to` (a character the completion syntax reserves).
std::string replaced(std::string text, char from, char to) {
  std::replace(text.begin(), text.end(), from, to);
  return text;
}

std::string flagList(const CommandSpec& spec) {
  std::string out;
  for (const OptionSpec& o : spec.options)
    out += (out.empty() ? "" : " ") + std::string(o.name) + (o.alias ? std::string(" ") + o.alias : "");
  return out + (out.empty() ? "" : " ") + "--help";
}

// Whether a usage line names the flag as a word of its own (" --json]", "(--times T", " -o OUT").
bool mentions(const std::string& usage, const std::string& flag) {
  for (std::size_t at = usage.find(flag); at != std::string::npos; at = usage.find(flag, at + 1)) {
    const char before = at == 0 ? ' ' : usage[at - 1];
    const char after = at + flag.size() < usage.size() ? usage[at + flag.size()] : ' ';
    if ((before == ' ' || before == '[' || before == '(' || before == '|') &&
        (after == ' ' || after == ']' || after == ')' || after == '|'))
      return true;
  }
  return false;
}

// Every command name, and "help".
std::vector<std::string> commandWords() {
  std::vector<std::string> words;
  for (const CommandSpec& spec : commandSpecs()) words.emplace_back(spec.name);
  words.emplace_back("help");
  return words;
}

std::string commandNames() { return joined(commandWords(), " "); }

}  // namespace

ValueCompletion valueCompletion(const char* value) {
  ValueCompletion completion;
  if (!value) return completion;
  for (const std::string& part : splitAlternatives(value)) {
    if (isLiteralWord(part))
      completion.words.push_back(part);
    else if (part == "DIR")
      completion.directory = true;
    else if (part.find('.') != std::string::npos)  // OUT.png, FILE.hdr, KEYS.json, JOBS.jsonl
      completion.file = true;
  }
  return completion;
}

std::string manPage(const std::string& version) {
  std::ostringstream out;
  out << ".\\\" Generated from quatview's option table (src/cli/option_docs.cpp). Do not edit.\n"
      << ".TH QUATVIEW 1 \"\" \"quatview " << version << "\" \"User Commands\"\n"
      << ".SH NAME\nquatview \\- " << kSummary << "\n.SH SYNOPSIS\n.nf\n";
  for (const CommandSpec& spec : commandSpecs()) out << roffLine(spec.usage) << "\n";
  out << "quatview \\-\\-help | \\-\\-version | help COMMAND\n.fi\n"
      << ".SH DESCRIPTION\n"
         "quatview opens glTF 2.0 models (.gltf, .glb) in a window, where dragging turns the model with "
         "Ken Shoemake's quaternion arcball, and renders them offscreen (OSMesa or EGL, no display needed) "
         "to PNG images that tests can compare and whose orientation can be read back from the pixels.\n"
      << ".SH COMMANDS\n";
  for (const CommandSpec& spec : commandSpecs()) {
    out << ".SS \"" << roff(spec.usage) << "\"\n" << roffLine(spec.summary) << "\n";
    for (const OptionSpec& o : spec.options) {
      out << ".TP\n";
      const std::string names = roff(o.name) + (o.alias ? ", " + roff(o.alias) : "");
      if (o.value)
        out << ".BI \"" << names << " \" \"" << roff(o.value) << "\"\n";
      else
        out << ".B " << names << "\n";
      out << roffLine(o.help) << "\n";
    }
  }
  out << ".SH VIEWER CONTROLS\n.nf\n";
  std::istringstream controls(kViewerControls);
  for (std::string line; std::getline(controls, line);) out << roffLine(line) << "\n";
  out << ".fi\n.SH NOTES\n"
      << roffLine(kRotationFlagsText) << ".SH EXIT STATUS\n"
      << roffLine(kExitCodesText)
      << ".SH FILES\n.TP\n.I PREFIX/share/quatview/quatview_axes.gltf\nthe model opened when none is given\n"
         ".TP\n.I $XDG_CACHE_HOME/quatview\nprefiltered image-based light of user .hdr files, keyed by content\n"
         ".SH SEE ALSO\n.BR f3d (1)\n";
  return out.str();
}

std::string bashCompletion() {
  std::ostringstream out;
  out << "# bash completion for quatview. Generated from its option table (src/cli/option_docs.cpp).\n"
         "_quatview() {\n"
         "  local cur prev command word i\n"
         "  cur=${COMP_WORDS[COMP_CWORD]}\n"
         "  prev=${COMP_WORDS[COMP_CWORD-1]}\n"
         "  command=view\n"
         "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
         "    word=${COMP_WORDS[i]}\n"
         "    case $word in "
      << joined(commandWords(), "|")
      << ") command=$word; break ;; esac\n"
         "  done\n"
         "  if [ \"$COMP_CWORD\" -eq 1 ] && [[ $cur != -* ]]; then\n"
         "    COMPREPLY=($(compgen -W "
      << shellQuoted(commandNames()) << " -- \"$cur\") $(compgen -f -X '!" << kModelPattern
      << "' -- \"$cur\") $(compgen -d -- \"$cur\"))\n"
         "    return\n"
         "  fi\n"
         "  case $command:$prev in\n";
  for (const CommandSpec& spec : commandSpecs())
    for (const OptionSpec& o : spec.options) {
      if (!o.value) continue;
      const ValueCompletion c = valueCompletion(o.value);
      out << "    " << spec.name << ":" << o.name;
      if (o.alias) out << "|" << spec.name << ":" << o.alias;
      out << ") COMPREPLY=(";
      if (!c.words.empty()) out << "$(compgen -W " << shellQuoted(joined(c.words, " ")) << " -- \"$cur\") ";
      if (c.file) out << "$(compgen -f -- \"$cur\") ";
      if (c.directory) out << "$(compgen -d -- \"$cur\") ";
      out << "); return ;;\n";
    }
  out << "  esac\n"
         "  case $command in\n";
  for (const CommandSpec& spec : commandSpecs())
    out << "    " << spec.name << ") [[ $cur == -* ]] && COMPREPLY=($(compgen -W " << shellQuoted(flagList(spec))
        << " -- \"$cur\")) || COMPREPLY=($(compgen -f -X '!" << kModelPattern
        << "' -- \"$cur\") $(compgen -d -- \"$cur\")) ;;\n";
  out << "    help) COMPREPLY=($(compgen -W " << shellQuoted(commandNames()) << " -- \"$cur\")) ;;\n"
      << "  esac\n"
         "}\n"
         "shopt -s extglob 2>/dev/null\n"
         "complete -o filenames -F _quatview quatview\n";
  return out.str();
}

std::string zshCompletion() {
  std::ostringstream out;
  out << "#compdef quatview\n# zsh completion for quatview. Generated from its option table "
         "(src/cli/option_docs.cpp).\n\n_quatview() {\n  local -a commands\n  commands=(\n";
  for (const CommandSpec& spec : commandSpecs())
    out << "    " << shellQuoted(std::string(spec.name) + ":" + replaced(spec.summary, ':', ';')) << "\n";
  out << "    'help:print the help of a command'\n  )\n"
         "  if (( CURRENT == 2 )) && [[ $words[2] != -* ]]; then\n"
         "    _describe -t commands 'quatview command' commands\n"
         "    _files -g '*.(gltf|glb)(-.)'\n"
         "    return\n"
         "  fi\n"
         "  local command=view\n"
         "  (( ${commands[(I)${words[2]}:*]} )) && command=$words[2]\n"
         "  case $command in\n";
  for (const CommandSpec& spec : commandSpecs()) {
    out << "    " << spec.name << ")\n      _arguments -s";
    for (const OptionSpec& o : spec.options)
      for (const char* spelling : {o.name, o.alias}) {
        if (!spelling) continue;
        const std::string help = replaced(replaced(replaced(o.help, ':', ';'), '[', '('), ']', ')');
        // Repeatable flags (rotations, folders, limits) may come again: '*' before each.
        std::string argument = "*" + std::string(spelling) + "[" + help + "]";
        if (o.value) {
          const ValueCompletion c = valueCompletion(o.value);
          std::string action = c.directory ? "_files -/" : c.file ? "_files" : "";
          if (!c.words.empty() && !c.file && !c.directory) action = "(" + joined(c.words, " ") + ")";
          argument += ":" + replaced(o.value, ':', ';') + ":" + action;
        }
        out << " \\\n        " << shellQuoted(argument);
      }
    out << " \\\n        '*:model:_files -g \"*.(gltf|glb)(-.)\"' ;;\n";
  }
  out << "    help) _describe -t commands 'quatview command' commands ;;\n  esac\n}\n\n_quatview \"$@\"\n";
  return out.str();
}

std::string fishCompletion() {
  std::ostringstream out;
  out << "# fish completion for quatview. Generated from its option table (src/cli/option_docs.cpp).\n"
         "complete -c quatview -f\n";
  const std::string none = "__fish_use_subcommand";
  for (const CommandSpec& spec : commandSpecs()) {
    out << "complete -c quatview -n " << none << " -a " << spec.name << " -d " << shellQuoted(spec.summary) << "\n";
  }
  out << "complete -c quatview -n " << none << " -a help -d 'print the help of a command'\n"
      << "complete -c quatview -n " << none << " -l help -d 'print the help'\n"
      << "complete -c quatview -n " << none << " -l version -d 'print the version'\n"
      << "complete -c quatview -k -a '(__fish_complete_suffix .gltf; __fish_complete_suffix .glb)'\n";
  for (const CommandSpec& spec : commandSpecs()) {
    const std::string when = std::string(spec.name) == "view"
                                 ? "'not __fish_seen_subcommand_from " + commandNames() + "'"
                                 : "'__fish_seen_subcommand_from " + std::string(spec.name) + "'";
    for (const OptionSpec& o : spec.options) {
      const std::string name = o.name;
      out << "complete -c quatview -n " << when << " "
          << (name.rfind("--", 0) == 0 ? "-l " + name.substr(2) : "-s " + name.substr(1));
      if (o.alias) out << " -l " << std::string(o.alias).substr(2);
      if (o.value) {
        const ValueCompletion c = valueCompletion(o.value);
        out << " -r";
        if (c.file || c.directory) out << " -F";
        if (!c.words.empty()) out << " -a " << shellQuoted(joined(c.words, " "));
      }
      out << " -d " << shellQuoted(o.help) << "\n";
    }
  }
  return out.str();
}

std::string markdownSynopsis() {
  std::ostringstream out;
  out << "```\n";
  for (const CommandSpec& spec : commandSpecs()) {
    std::string line = spec.usage;
    const std::size_t options = line.find(" [options]");
    if (options != std::string::npos) line.erase(options);
    for (const OptionSpec& o : spec.options) {
      const std::string flag = "[" + std::string(o.name) + (o.value ? std::string(" ") + o.value : "") + "]";
      if (mentions(spec.usage, o.name)) continue;  // already in the usage line
      const std::size_t lastBreak = line.rfind('\n');
      if (line.size() - (lastBreak == std::string::npos ? 0 : lastBreak + 1) + flag.size() + 1 > 100)
        line += "\n    ";
      else
        line += " ";
      line += flag;
    }
    out << line << "\n";
  }
  out << "quatview --help | --version | help COMMAND\n```\n";
  return out.str();
}

std::string withSynopsis(const std::string& text) {
  const std::string begin = "<!-- synopsis -->\n", end = "<!-- /synopsis -->";
  const std::size_t from = text.find(begin);
  const std::size_t to = from == std::string::npos ? from : text.find(end, from);
  if (to == std::string::npos) throw std::invalid_argument("no <!-- synopsis --> ... <!-- /synopsis --> block");
  return text.substr(0, from + begin.size()) + markdownSynopsis() + text.substr(to);
}

}  // namespace quatview
