#pragma once
// Waterline search on an arbitrary free surface z = h(x, y) (paper Figs. 8 and 9): bisection on
// the hull surface between a dry and a wet point, and the fore and aft end points FP, AP by
// repeated bisection. All positions in the ground frame; the hull placed by its attitude.
#include <functional>
#include <optional>
#include <vector>

#include "solver/geometry/HullSurface.hpp"

namespace sailtank {

using FreeSurfaceHeight = std::function<double(double x, double y)>;

// A point on the hull surface in its parameters and in ground coordinates.
struct HullPoint {
    double xs = 0.0;
    double theta = 0.0;
    Vec3 x = Vec3::Zero();
};

struct Waterlines {
    HullPoint fore;                   // FP: where port and starboard waterlines meet forward
    HullPoint aft;                    // AP
    std::vector<HullPoint> port;      // from FP to AP, first = fore, last = aft
    std::vector<HullPoint> starboard; // from FP to AP, first = fore, last = aft
};

struct WaterlineOptions {
    int stations = 101;           // points along each waterline, FP and AP included
    double tolerance = 1e-10;     // bisection stops when the bracket is below this [m]
};

class WaterlineSearch {
public:
    WaterlineSearch(const PlacedHull& hull, FreeSurfaceHeight h, WaterlineOptions options = {});

    // Fig. 8: the waterline between a dry and a wet hull point (given by parameters).
    HullPoint bisect(double xsDry, double thetaDry, double xsWet, double thetaWet) const;
    // The port or starboard waterline crossing of the section at xs; nullopt if the section is
    // entirely dry or entirely wet on that side.
    std::optional<HullPoint> sectionCrossing(double xs, bool port) const;
    // Fig. 9 and both waterlines. Throws std::runtime_error naming the reason if the hull is out
    // of the water, fully submerged, or the deck edge is immersed.
    Waterlines search() const;

    // Signed height of a ground point above the free surface (positive dry).
    double heightAboveSurface(const Vec3& x) const { return x.z() - h_(x.x(), x.y()); }

private:
    struct SectionWaterline;
    SectionWaterline sectionWaterline(double xs) const;
    // Fig. 9 from a section with a waterline towards the bow (+1) or the stern (-1).
    HullPoint endPoint(double xsStart, int direction) const;
    void checkOnShell(const HullPoint& p) const;
    double height(double xs, double theta) const;

    PlacedHull hull_;
    FreeSurfaceHeight h_;
    WaterlineOptions options_;
};

}  // namespace sailtank
