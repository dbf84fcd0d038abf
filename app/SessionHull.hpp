#pragma once
// The hull surface a session names: the analytic Wigley hull or a .hull / .stl file.
#include <filesystem>

#include "app/Session.hpp"
#include "solver/geometry/HullSurface.hpp"

namespace sailtank {

// A hull file that cannot be read throws SessionError naming the session file, /hull/file and
// the reader's reason.
HullSurface sessionHullSurface(const Session& session, const std::filesystem::path& sessionFile);

}  // namespace sailtank
