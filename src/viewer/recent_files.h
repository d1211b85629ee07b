#pragma once
// The files the window opened last, newest first, kept between sessions in
// $XDG_STATE_HOME/quatview/recent (default ~/.local/state/quatview/recent): one absolute path a line.
// The file is another program's to damage: whatever it holds is read within a budget and only its
// usable lines kept, and it is only ever replaced whole (AtomicFile).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace quatview {

inline constexpr std::size_t kRecentFiles = 10;            // how many are kept
inline constexpr std::size_t kMaxRecentFileBytes = 65536;  // a larger file is ignored, unread
inline constexpr std::size_t kMaxRecentPathBytes = 4096;   // PATH_MAX: a longer line is no path

// Where the list lives: $XDG_STATE_HOME (when absolute, as the XDG spec asks), else $HOME/.local/state,
// joined with quatview/recent; empty when neither names a folder.
std::filesystem::path recentFilesPath();

// The list in `file`: its lines that are absolute paths without control characters, duplicates dropped,
// at most kRecentFiles. A missing, unreadable, oversized or garbled file gives what is usable of it
// (nothing at worst); never throws.
std::vector<std::string> readRecentFiles(const std::filesystem::path& file);

// `list` with `opened` first (made absolute; an earlier entry of the same path removed), at most kRecentFiles.
std::vector<std::string> withRecentFile(std::vector<std::string> list, const std::string& opened);

// Writes `list` to `file` whole or not at all (AtomicFile), creating its folder. Throws SystemError or
// InputError (the target is a folder, the folder cannot be made) naming the file.
void writeRecentFiles(const std::filesystem::path& file, const std::vector<std::string>& list);

}  // namespace quatview
