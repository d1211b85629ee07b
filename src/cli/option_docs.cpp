#include "cli/option_docs.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

#include "cli/option_table.h"
#include "core/doc_block.h"
#include "viewer/viewer.h"

namespace quatview {
namespace {

constexpr const char* kSummary = "a glTF 2.0 viewer whose rotations are quaternions done right";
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

// Every command's name: the topics of `help COMMAND` (help is no command of the table, so none of them).
std::vector<std::string> topicWords() {
  std::vector<std::string> words;
  for (const CommandSpec& spec : commandSpecs()) words.emplace_back(spec.name);
  return words;
}

// What can stand first: every command's name, and "help".
std::vector<std::string> commandWords() {
  std::vector<std::string> words = topicWords();
  words.emplace_back("help");
  return words;
}

std::string commandNames() { return joined(commandWords(), " "); }
std::string topicNames() { return joined(topicWords(), " "); }

}  // namespace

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

namespace {

// The shell patterns of a file kind: bash's extglob "*.@(png|PNG)", zsh's "*.(png|PNG)", "" for any file.
std::string extensionAlternatives(const ValueKind& kind) {
  std::vector<std::string> names;
  for (const std::string& e : kind.extensions) names.push_back(e.substr(1));
  for (const std::string& e : kind.extensions) {
    std::string upper = e.substr(1);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    names.push_back(upper);
  }
  return joined(names, "|");
}
std::string bashPattern(const ValueKind& kind) {
  return kind.extensions.empty() ? "" : "*.@(" + extensionAlternatives(kind) + ")";
}
std::string zshPattern(const ValueKind& kind) {
  return kind.extensions.empty() ? "*" : "*.(" + extensionAlternatives(kind) + ")";
}

bool prefixWords(const ValueKind& kind) {
  return std::any_of(kind.words.begin(), kind.words.end(), [](const std::string& w) { return w.back() == '='; });
}

// COMPREPLY's words for a value of this kind (bash): its words, files (of its extensions, and folders to
// reach them) or folders.
std::string bashReply(const ValueKind& kind) {
  std::string out;
  if (!kind.words.empty()) out += "$(compgen -W " + shellQuoted(joined(kind.words, " ")) + " -- \"$cur\") ";
  if (kind.file && kind.extensions.empty()) out += "$(compgen -f -- \"$cur\") ";
  if (kind.file && !kind.extensions.empty())
    out += "$(compgen -f -X '!" + bashPattern(kind) + "' -- \"$cur\") $(compgen -d -- \"$cur\") ";
  if (kind.folder) out += "$(compgen -d -- \"$cur\") ";
  return out;
}

// The _arguments action of a value (zsh).
std::string zshAction(const ValueKind& kind) {
  if (kind.folder) return "_files -/";
  if (kind.file) {
    if (kind.words.empty()) return kind.extensions.empty() ? "_files" : "_files -g \"" + zshPattern(kind) + "(-.)\"";
    // _arguments splits a spec at its colons: those of _alternative's arguments are escaped.
    return "{_alternative \"words\\:word\\:(" + joined(kind.words, " ") + ")\" \"files\\:file\\:_files" +
           (kind.extensions.empty() ? "" : " -g '" + zshPattern(kind) + "(-.)'") + "\"}";
  }
  if (kind.words.empty()) return " ";
  if (prefixWords(kind)) return "{compadd -S '' -- " + joined(kind.words, " ") + "}";
  return "(" + joined(kind.words, " ") + ")";
}

// fish: the files of the kind's extensions and the folders, as a command substitution for -a
// (__fish_complete_suffix only puts them first; string match leaves the others out).
std::string fishFiles(const ValueKind& kind) {
  std::string names;
  for (const std::string& e : kind.extensions) names += (names.empty() ? "" : "|") + e.substr(1);
  return "(__fish_complete_suffix " + kind.extensions.front() + " | string match -ri -- \".*(?:/|\\.(?:" + names +
         "))\\$\")";
}

// fish: the arguments after the flag's spelling: a value's words and files, or none.
std::string fishValue(const ValueKind& kind) {
  std::string out = " -r";
  if (kind.folder) return out + " -F -a '(__fish_complete_directories)'";
  if (kind.file) {
    if (kind.extensions.empty())
      return out + " -F" + (kind.words.empty() ? "" : " -a " + shellQuoted(joined(kind.words, " ")));
    std::vector<std::string> candidates = kind.words;
    candidates.push_back(fishFiles(kind));
    return out + " -f -a " + shellQuoted(joined(candidates, " "));  // one -a: fish keeps the last only
  }
  out += " -f";
  if (!kind.words.empty()) out += " -a " + shellQuoted(joined(kind.words, " "));
  return out;
}

ValueKind models() { return {{}, true, {".gltf", ".glb"}, false}; }

}  // namespace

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
      << shellQuoted(commandNames()) << " -- \"$cur\") " << bashReply(models())
      << ")\n"
         "    return\n"
         "  fi\n"
         "  case $command:$prev in\n";
  for (const CommandSpec& spec : commandSpecs())
    for (const OptionSpec& o : spec.options) {
      if (!o.value) continue;
      out << "    " << spec.name << ":" << o.name;
      if (o.alias) out << "|" << spec.name << ":" << o.alias;
      out << ") ";
      if (prefixWords(o.kind)) out << "compopt -o nospace; ";  // NAME= is followed by its number
      out << "COMPREPLY=(" << bashReply(o.kind) << "); return ;;\n";
    }
  out << "  esac\n"
         "  case $command in\n";
  for (const CommandSpec& spec : commandSpecs())
    out << "    " << spec.name << ") [[ $cur == -* ]] && COMPREPLY=($(compgen -W " << shellQuoted(flagList(spec))
        << " -- \"$cur\")) || COMPREPLY=(" << bashReply(spec.operands) << ") ;;\n";
  out << "    help) COMPREPLY=($(compgen -W " << shellQuoted(topicNames()) << " -- \"$cur\")) ;;\n"
      << "  esac\n"
         "}\n"
         "shopt -s extglob 2>/dev/null\n"
         "complete -o filenames -F _quatview quatview\n";
  return out.str();
}

std::string zshCompletion() {
  std::ostringstream out;
  out << "#compdef quatview\n# zsh completion for quatview. Generated from its option table "
         "(src/cli/option_docs.cpp).\n\n_quatview() {\n  local -a topics commands\n  topics=(\n";
  for (const CommandSpec& spec : commandSpecs())
    out << "    " << shellQuoted(std::string(spec.name) + ":" + replaced(spec.summary, ':', ';')) << "\n";
  out << "  )\n  commands=($topics 'help:print the help of a command')\n"
         "  if (( CURRENT == 2 )) && [[ $words[2] != -* ]]; then\n"
         "    _describe -t commands 'quatview command' commands\n"
         "    _files -g \""
      << zshPattern(models())
      << "(-.)\"\n"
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
        // A flag of one value is offered once; a repeatable one ('*') again after each use.
        std::string argument =
            std::string(o.repeat == Repeat::Many || !o.value ? "*" : "") + spelling + "[" + help + "]";
        if (o.value) argument += ":" + replaced(o.value, ':', ';') + ":" + zshAction(o.kind);
        out << " \\\n        " << shellQuoted(argument);
      }
    const std::string operand = zshAction(spec.operands);
    out << " \\\n        " << shellQuoted("*:file:" + operand) << " ;;\n";
  }
  out << "    help) _describe -t commands 'quatview command' topics ;;\n  esac\n}\n\n_quatview \"$@\"\n";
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
      << "complete -c quatview -n "
      << shellQuoted("__fish_seen_subcommand_from help; and not __fish_seen_subcommand_from " + topicNames()) << " -a "
      << shellQuoted(topicNames()) << "\n";
  for (const CommandSpec& spec : commandSpecs()) {
    const std::string when = std::string(spec.name) == "view"
                                 ? "'not __fish_seen_subcommand_from " + commandNames() + "'"
                                 : "'__fish_seen_subcommand_from " + std::string(spec.name) + "'";
    // The operands: files of the command's kind (models, images; any file for thumbnail's output).
    out << "complete -c quatview -n " << when
        << (spec.operands.extensions.empty() ? " -F" : " -k -a " + shellQuoted(fishFiles(spec.operands))) << "\n";
    for (const OptionSpec& o : spec.options) {
      const std::string name = o.name;
      out << "complete -c quatview -n " << when << " "
          << (name.rfind("--", 0) == 0 ? "-l " + name.substr(2) : "-s " + name.substr(1));
      if (o.alias) out << " -l " << std::string(o.alias).substr(2);
      if (o.value) out << fishValue(o.kind);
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

std::string withSynopsis(const std::string& text) { return withDocBlock(text, "synopsis", markdownSynopsis()); }

}  // namespace quatview
