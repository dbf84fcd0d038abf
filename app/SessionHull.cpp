#include "app/SessionHull.hpp"

#include "app/SessionError.hpp"
#include "solver/geometry/HullFile.hpp"

namespace sailtank {

HullSurface sessionHullSurface(const Session& session, const std::filesystem::path& sessionFile) {
    if (const auto* w = std::get_if<WigleyHull>(&session.hull.shape))
        return HullSurface::wigley(w->length_m, w->beam_m, w->draft_m, w->freeboard());
    const auto& file = std::get<HullFileRef>(session.hull.shape);
    try {
        return loadHullFile(file.resolved.string());
    } catch (const std::exception& e) {
        throw SessionError(sessionFile.string(), "/hull/file",
                           "expected a readable hull file; " + file.resolved.string() + ": " + e.what());
    }
}

}  // namespace sailtank
