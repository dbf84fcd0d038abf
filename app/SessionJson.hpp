#pragma once
// The session file's JSON form (docs/session-format.md): reading with validation, upgrade of older
// format versions, and the canonical writing that makes save -> load -> save byte-identical.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/Session.hpp"

namespace sailtank {

// Reads a document of any format_version this build knows (older layouts are upgraded first).
// A bad field throws SessionError naming `file`, the field's JSON pointer and what was expected;
// unknown fields and upgrades append a message to `warnings`. A hull file is looked up at load.
Session sessionFromJson(const nlohmann::ordered_json& document, const std::filesystem::path& file,
                        std::vector<std::string>& warnings);

// The canonical document of the current format_version: fixed key order, every defaulted field
// written out, optional sections only when present.
nlohmann::ordered_json sessionToJson(const Session& session);

// Where a relative hull file name is looked for, in order: the session file's folder, the folder
// in $SAILTANK_HULLS_DIR if set, and the repository's hulls/.
std::vector<std::filesystem::path> hullSearchDirectories(const std::filesystem::path& sessionFile);

}  // namespace sailtank
