#pragma once
// Waterline search on an arbitrary free surface z = h(x, y) (paper Figs. 8 and 9): bisection on
// the hull surface between a dry and a wet point, and the fore and aft end points FP, AP by
// repeated bisection. All positions in the ground frame; the hull placed by its attitude.
#include <functional>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "solver/geometry/HullSurface.hpp"

namespace sailtank {

using FreeSurfaceHeight = std::function<double(double x, double y)>;

// Heights between which z = h(x, y) lies everywhere (the units of h), when the caller knows them
// (the tank's sheets: their lowest and highest node). A point above `highest` is dry and one
// below `lowest` wet without evaluating h: most of a section's girth samples lie well clear of
// the waterline. The results are the same with or without it, bit for bit (see
// WaterlineSearch::sectionWaterline); the default, unbounded, evaluates h everywhere.
struct SurfaceHeightRange {
    double lowest = -std::numeric_limits<double>::infinity();
    double highest = std::numeric_limits<double>::infinity();
};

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
    // An immersed end face (a transom under water): the waterlines reach the end of the hull
    // axis apart and do not close at a point. Then the flag is set, port and starboard end on
    // that end section's own crossings L and R (on the shell and the free surface), and fore /
    // aft is the end section's point midway round its wet arc between them (under water).
    bool foreOnEndFace = false;
    bool aftOnEndFace = false;
};

struct WaterlineOptions {
    int stations = 101;           // points along each waterline, FP and AP included
    double tolerance = 1e-10;     // bisection stops when the bracket is below this [m]
    // Spacing of the first station from FP (and of the last from AP) as a fraction of the FP-AP
    // distance; 0: pure cosine spacing. See stationFraction().
    double endStationSpacing = 0.0;
};

// Station i of n (0 = FP, n - 1 = AP) as a fraction u of the way from FP to AP: cosine spacing,
// which crowds the stations towards the ends where the waterline turns, blended with uniform
// spacing so that the first interval is `endSpacing` when that is wider than the cosine's
// (a flow solver's time step scales with the smallest cell, the one at the stem). Symmetric:
// u(n - 1 - i) = 1 - u(i).
double stationFraction(int i, int n, double endSpacing);

class WaterlineSearch {
public:
    WaterlineSearch(const PlacedHull& hull, FreeSurfaceHeight h, WaterlineOptions options = {},
                    SurfaceHeightRange range = {});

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
    // withCrossings false: only whether the section is wet, dry or both, and its wet angle.
    SectionWaterline sectionWaterline(double xs, bool withCrossings = true) const;
    // Fig. 9 from a section with a waterline towards the bow (+1) or the stern (-1).
    struct EndPoint {
        HullPoint point;
        std::optional<std::pair<HullPoint, HullPoint>> faceCrossings;  // L, R on an end face
    };
    EndPoint endPoint(double xsStart, int direction) const;
    // The angle of section xs's bottom line: midway round the arc of its shell that lies within a
    // small height band above its lowest point (the hull's own, in the ground frame).
    double bottomLineAngle(double xs) const;
    // Fig. 8 on a path of hull points p(t), t in [0, 1], p(0) dry and p(1) wet.
    template <class Path>
    HullPoint crossingOnPath(const Path& path) const;
    void checkOnShell(const HullPoint& p) const;
    double height(double xs, double theta) const;
    // heightAboveSurface(x) < 0, asking h only where the range leaves it open.
    bool wet(const Vec3& x) const {
        return x.z() < range_.lowest || (x.z() <= range_.highest && heightAboveSurface(x) < 0.0);
    }

    PlacedHull hull_;
    FreeSurfaceHeight h_;
    WaterlineOptions options_;
    SurfaceHeightRange range_;
};

}  // namespace sailtank
