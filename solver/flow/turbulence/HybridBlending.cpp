#include "solver/flow/turbulence/HybridBlending.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sailtank::turbulence {

namespace {

// Distance aft of the fore end point, whichever way the stations run.
double aftOf(const HullStations& st, double x) { return st.xAP > st.xFP ? x - st.xFP : st.xFP - x; }

}  // namespace

void HullStations::validate() const {
    const double mid = aftOf(*this, xMID), ap = aftOf(*this, xAP);
    if (!(mid > 0.0 && mid < ap))
        throw std::invalid_argument("hybrid turbulence model: x_MID = " + std::to_string(xMID) +
                                    " must lie strictly between x_FP = " + std::to_string(xFP) +
                                    " and x_AP = " + std::to_string(xAP));
    if (!sectionalArea)
        throw std::invalid_argument("hybrid turbulence model: no sectional-area curve s(x) given");
    const double sMid = sectionalArea(xMID);
    if (!(sMid > 0.0))
        throw std::invalid_argument("hybrid turbulence model: sectional area at midship s(x_MID) = " +
                                    std::to_string(sMid) + ", expected > 0");
}

HybridRegion HullStations::region(double x) const {
    const double a = aftOf(*this, x);
    if (a < 0.0) return HybridRegion::Upstream;
    if (a < aftOf(*this, xMID)) return HybridRegion::BaldwinLomax;
    if (a < aftOf(*this, xAP)) return HybridRegion::Blend;
    return HybridRegion::Subgrid;
}

double HullStations::blendFactor(double x) const {
    switch (region(x)) {
        case HybridRegion::Upstream:
        case HybridRegion::BaldwinLomax: return 1.0;
        case HybridRegion::Blend:
            return std::clamp(std::sqrt(std::max(0.0, sectionalArea(x)) / sectionalArea(xMID)), 0.0, 1.0);
        case HybridRegion::Subgrid: return 0.0;
    }
    return 0.0;
}

double HullStations::eddyViscosity(double x, double nuBaldwinLomax, double nuSubgrid) const {
    if (region(x) == HybridRegion::Upstream) return 0.0;
    const double b = blendFactor(x);
    return b * nuBaldwinLomax + (1.0 - b) * nuSubgrid;
}

}  // namespace sailtank::turbulence
