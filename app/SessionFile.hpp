#pragma once
// Session files on disk: loading with one clear error per bad file, and atomic saving.
#include <filesystem>
#include <string>
#include <vector>

#include "app/Session.hpp"

namespace sailtank {

struct LoadedSession {
    Session session;
    std::vector<std::string> warnings;  // unknown fields, upgrades; "FILE: warning: /ptr: ..."
};

// Throws SessionError naming the file: unreadable, malformed JSON (with line and column), or a
// bad field (with its JSON pointer and what was expected).
LoadedSession loadSession(const std::filesystem::path& file);

// The canonical text of a session (sessionToJson, two-space indent, shortest round-trip numbers,
// trailing newline). Throws SessionError naming `file` and the field for a value that cannot be
// written (a non-finite number, a string that is not UTF-8).
std::string sessionText(const Session& session, const std::filesystem::path& file);

// Writes atomically: a temporary file in the same folder, flushed and fsync'ed, then renamed over
// `file`, so a failed save leaves the old file as it was. Throws SessionError.
void saveSession(const Session& session, const std::filesystem::path& file);

}  // namespace sailtank
