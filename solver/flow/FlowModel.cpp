#include "solver/flow/FlowModel.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace sailtank {

const char* sideName(GridSide s) {
    static const char* names[] = {"i-min", "i-max", "j-min", "j-max", "k-min", "k-max"};
    return names[int(s)];
}

namespace {

std::array<int, 2> tangentialSizes(const FlowModel& m, GridSide s) {
    const int n[3] = {m.ni, m.nj, m.nk};
    const int d = sideDirection(s);
    return {n[(d + 1) % 3], n[(d + 2) % 3]};
}

}  // namespace

std::vector<BoundaryPatch> FlowModel::resolvedPatches() const {
    if (ni < 1 || nj < 1 || nk < 1)
        throw std::invalid_argument("FlowModel: grid sizes ni, nj, nk must be >= 1");
    if (!(reynolds > 0.0)) throw std::invalid_argument("FlowModel: reynolds must be > 0");
    std::vector<BoundaryPatch> out = patches;
    for (auto& p : out) {
        if (!p.condition)
            throw std::invalid_argument(std::string("FlowModel: patch on ") + sideName(p.side) +
                                        " has no condition");
        const auto n = tangentialSizes(*this, p.side);
        if (p.aEnd < 0) p.aEnd = n[0];
        if (p.bEnd < 0) p.bEnd = n[1];
        if (p.aBegin < 0 || p.aBegin >= p.aEnd || p.aEnd > n[0] || p.bBegin < 0 ||
            p.bBegin >= p.bEnd || p.bEnd > n[1])
            throw std::invalid_argument(std::string("FlowModel: patch range on ") +
                                        sideName(p.side) + " outside the side's cells");
    }
    return out;
}

std::vector<int> FlowModel::patchOfFaces(GridSide s) const {
    const auto patchesNow = resolvedPatches();
    const auto n = tangentialSizes(*this, s);
    std::vector<int> owner(static_cast<std::size_t>(n[0]) * n[1], -1);
    for (std::size_t p = 0; p < patchesNow.size(); ++p) {
        const auto& patch = patchesNow[p];
        if (patch.side != s) continue;
        for (int b = patch.bBegin; b < patch.bEnd; ++b)
            for (int a = patch.aBegin; a < patch.aEnd; ++a) {
                int& o = owner[std::size_t(a) + std::size_t(n[0]) * b];
                if (o >= 0)
                    throw std::invalid_argument(std::string("FlowModel: face (") +
                                                std::to_string(a) + ", " + std::to_string(b) +
                                                ") of " + sideName(s) + " has two conditions");
                o = int(p);
            }
    }
    for (std::size_t f = 0; f < owner.size(); ++f)
        if (owner[f] < 0)
            throw std::invalid_argument(std::string("FlowModel: face (") +
                                        std::to_string(f % n[0]) + ", " +
                                        std::to_string(f / n[0]) + ") of " + sideName(s) +
                                        " has no boundary condition");
    return owner;
}

bool FlowModel::periodic(int d) const {
    const auto all = resolvedPatches();
    bool any[2] = {false, false}, all2[2] = {true, true};
    for (int s = 0; s < 2; ++s) {
        const GridSide side = GridSide(2 * d + s);
        const auto owner = patchOfFaces(side);
        for (int o : owner) {
            const bool p = all[std::size_t(o)].condition->fluxRule() == FaceFluxRule::Periodic;
            any[s] = any[s] || p;
            all2[s] = all2[s] && p;
        }
    }
    if ((any[0] && !all2[0]) || (any[1] && !all2[1]) || any[0] != any[1])
        throw std::invalid_argument(std::string("FlowModel: periodic conditions must cover both ") +
                                    sideName(GridSide(2 * d)) + " and " +
                                    sideName(GridSide(2 * d + 1)) + " completely");
    return any[0];
}

}  // namespace sailtank
