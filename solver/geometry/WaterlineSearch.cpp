// Waterline search (paper Figs. 8 and 9) on the hull surface of Eq. 22.
#include "solver/geometry/WaterlineSearch.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>
#include <string>
#include <vector>
#include <stdexcept>

namespace sailtank {

namespace {

constexpr double kTwoPi = 2.0 * kPi;
constexpr int kGirthSamples = 192;  // sampling round a section to bracket its crossings
// The bottom line of a section (bottomLineAngle): samples along the shell, and the height band
// above the lowest point, as a fraction of the hull axis' span, whose middle it is.
constexpr int kBottomSamples = 96;
constexpr double kBottomBand = 1e-4;

// An angle in [0, 2 pi).
double positiveAngle(double a) { return wrapTheta(a + kThetaDeckStart) - kThetaDeckStart; }

std::string at(double xs) {
    std::ostringstream s;
    s << "at X = " << xs << " m";
    return s.str();
}

}  // namespace

// The waterline of one section: its wet arc between the port and starboard crossings.
struct WaterlineSearch::SectionWaterline {
    bool anyWet = false, anyDry = false;
    double thetaWet = 0.0;               // an angle on the wet arc
    double portTheta = 0.0, stbdTheta = 0.0;  // unwrapped: portTheta <= thetaWet <= stbdTheta
    HullPoint port, stbd;
    bool hasCrossings() const { return anyWet && anyDry; }
};

WaterlineSearch::WaterlineSearch(const PlacedHull& hull, FreeSurfaceHeight h,
                                 WaterlineOptions options, SurfaceHeightRange range)
    : hull_(hull), h_(std::move(h)), options_(options), range_(range) {
    if (!hull_.hull) throw std::runtime_error("WaterlineSearch: no hull given");
    if (!h_) throw std::runtime_error("WaterlineSearch: no free-surface height function given");
    if (options_.stations < 3) {
        std::ostringstream m;
        m << "WaterlineSearch: stations = " << options_.stations << ", at least 3 expected";
        throw std::runtime_error(m.str());
    }
    if (!(options_.tolerance > 0.0)) throw std::runtime_error("WaterlineSearch: tolerance must be > 0");
    if (!(options_.endStationSpacing >= 0.0 && options_.endStationSpacing < 0.5))
        throw std::runtime_error("WaterlineSearch: endStationSpacing must be in [0, 0.5) (fraction of FP-AP)");
    if (!(range_.lowest <= range_.highest))
        throw std::runtime_error("WaterlineSearch: surface height range lowest must be <= highest");
}

double WaterlineSearch::height(double xs, double theta) const {
    return heightAboveSurface(hull_.point(xs, theta));
}

HullPoint WaterlineSearch::bisect(double xsDry, double thetaDry, double xsWet, double thetaWet) const {
    return crossingOnPath([&](double t) {
        HullPoint p;
        p.xs = xsDry + t * (xsWet - xsDry);
        p.theta = thetaDry + t * (thetaWet - thetaDry);
        p.x = hull_.point(p.xs, p.theta);
        return p;
    });
}

template <class Path>
HullPoint WaterlineSearch::crossingOnPath(const Path& path) const {
    // Fig. 8: shrink the parameter interval, keeping one end dry and one wet. The new point is
    // where the height above the surface, linear between the ends, is zero (regula falsi), with
    // the Illinois rule (an end kept twice has its height halved) so that both ends close in:
    // about 8 evaluations of h to the tolerance where halving takes 25. It falls back to halving
    // where the interpolated point is not strictly inside the interval.
    double tDry = 0.0, tWet = 1.0;
    Vec3 xDry = path(0.0).x, xWet = path(1.0).x;
    double gDry = heightAboveSurface(xDry), gWet = heightAboveSurface(xWet);
    const bool bracketed = gDry >= 0.0 && gWet < 0.0;
    int kept = 0;  // the end the last step kept: +1 dry, -1 wet
    for (int it = 0; it < 200 && (xDry - xWet).norm() > options_.tolerance; ++it) {
        double t = bracketed ? tDry + (tWet - tDry) * gDry / (gDry - gWet) : 0.5 * (tDry + tWet);
        if (!(t > tDry && t < tWet)) t = 0.5 * (tDry + tWet);
        if (!(t > tDry && t < tWet)) break;  // parameters at round-off
        const Vec3 p = path(t).x;
        const double g = heightAboveSurface(p);
        if (g < 0.0) {
            tWet = t, gWet = g, xWet = p;
            if (kept == +1) gDry *= 0.5;
            kept = +1;
        } else {
            tDry = t, gDry = g, xDry = p;
            if (kept == -1) gWet *= 0.5;
            kept = -1;
        }
    }
    HullPoint r = path(0.5 * (tDry + tWet));
    if (const double wrapped = wrapTheta(r.theta); wrapped != r.theta) r.theta = wrapped, r.x = hull_.point(r.xs, r.theta);
    return r;
}

WaterlineSearch::SectionWaterline WaterlineSearch::sectionWaterline(double xs, bool withCrossings) const {
    const HullSurface& hull = *hull_.hull;
    // Uniform angles plus the ones where narrow dry or wet arcs sit: deck centre, sheers, keel.
    std::vector<double> theta;
    theta.reserve(kGirthSamples + 4);
    for (int k = 0; k < kGirthSamples; ++k) theta.push_back(kThetaDeckStart + k * kTwoPi / kGirthSamples);
    // The uniform angles are in order: the three others go in where they belong.
    for (double extra : {wrapTheta(hull.portSheerTheta(xs)), wrapTheta(hull.starboardSheerTheta(xs)), kPi / 2.0})
        theta.insert(std::upper_bound(theta.begin(), theta.end(), extra), extra);
    theta.erase(std::unique(theta.begin(), theta.end()), theta.end());  // the keel may repeat
    const int n = static_cast<int>(theta.size());
    // Which samples are dry, and the lowest wet one (the walk round the wet arc starts there; a
    // section has one wet arc, so the crossings do not depend on which of its samples starts
    // it). Both from signs only, which the surface's range gives without h clear of it.
    std::vector<Vec3> x(n);
    std::vector<char> dry(n);
    int wettest = -1;
    SectionWaterline s;
    for (int k = 0; k < n; ++k) {
        x[k] = hull_.point(xs, theta[k]);
        dry[k] = !wet(x[k]);
        s.anyDry = s.anyDry || dry[k];
        if (!dry[k] && (wettest < 0 || x[k].z() < x[wettest].z())) wettest = k;
    }
    if (wettest < 0) {
        // No wet sample: the lowest sample above the surface, round which a narrow wet arc is
        // sought below.
        std::vector<double> g(n);
        for (int k = 0; k < n; ++k) g[k] = heightAboveSurface(x[k]);
        wettest = int(std::min_element(g.begin(), g.end()) - g.begin());
    }
    s.thetaWet = theta[wettest];
    if (dry[wettest]) {
        // A wet arc narrower than the sampling: golden-section search round the lowest sample.
        double a = theta[(wettest + n - 1) % n], b = theta[(wettest + 1) % n];
        if (wettest == 0) a -= kTwoPi;
        if (wettest == n - 1) b += kTwoPi;
        constexpr double kGolden = 0.6180339887498949;
        double c = b - kGolden * (b - a), d = a + kGolden * (b - a);
        double gc = height(xs, c), gd = height(xs, d);
        for (int it = 0; it < 60 && std::min(gc, gd) >= 0.0; ++it) {
            if (gc < gd) {
                b = d, d = c, gd = gc, c = b - kGolden * (b - a), gc = height(xs, c);
            } else {
                a = c, c = d, gc = gd, d = a + kGolden * (b - a), gd = height(xs, d);
            }
        }
        if (std::min(gc, gd) >= 0.0) return s;  // the section is dry
        s.thetaWet = gc < gd ? c : d;
    }
    s.anyWet = true;
    if (!s.anyDry || !withCrossings) return s;
    // Walk from the wet angle both ways round to the first dry sample, then bisect (Fig. 8).
    // Angles are unwrapped about the wet angle, so that a bracket never jumps the seam.
    auto walk = [&](int dir) {
        int k = wettest;
        const double ahead = positiveAngle(dir * (theta[k] - s.thetaWet));
        if (ahead == 0.0 || ahead > kPi) k = (k + dir + n) % n;  // the sample is behind the wet angle
        double prev = s.thetaWet;
        for (int step = 0; step < n; ++step, k = (k + dir + n) % n) {
            double dist = positiveAngle(dir * (theta[k] - s.thetaWet));
            if (dist == 0.0) dist = kTwoPi;  // back round to the wet angle's own sample (last)
            const double tn = s.thetaWet + dir * dist;
            if (dry[k]) return bisect(xs, tn, xs, prev);
            prev = tn;
        }
        return HullPoint{};  // not reached: a dry sample exists
    };
    s.port = walk(-1);
    s.stbd = walk(+1);
    // The crossings in angles unwrapped about the wet angle, for the caller's arc arithmetic.
    s.portTheta = s.thetaWet - positiveAngle(s.thetaWet - s.port.theta);
    s.stbdTheta = s.thetaWet + positiveAngle(s.stbd.theta - s.thetaWet);
    return s;
}

std::optional<HullPoint> WaterlineSearch::sectionCrossing(double xs, bool port) const {
    const SectionWaterline s = sectionWaterline(xs);
    if (!s.hasCrossings()) return std::nullopt;
    return port ? s.port : s.stbd;
}

WaterlineSearch::EndPoint WaterlineSearch::endPoint(double xsStart, int direction) const {
    const HullSurface& hull = *hull_.hull;
    const double span = hull.xsMax() - hull.xsMin();
    // The end section itself may be degenerate (a stem line, where r jumps in theta); its waterline
    // is taken this close to it, where the angle still resolves the section to round-off.
    const double xsLast = (direction > 0 ? hull.xsMax() : hull.xsMin()) -
                          direction * std::max(options_.tolerance, 1e-8 * span);
    // Fig. 9 (L and R of a section, their midpoint M, the waterline on the line from M towards the
    // end, repeated) converges to the point where the waterlines meet, the tip of the wet arc.
    // Where the hull's bottom rises out of the water before its end (an overhang, a spoon bow)
    // that tip is where the bottom line, M's limit as the wet arc shrinks, crosses the surface;
    // FP is found there by Fig. 8's bisection along the bottom line itself. Its lateral position is
    // then the hull's: on the IACC's bow, flat across at the tip, the wet arc's midpoint moved by
    // millimetres under a cross slope of the surface of 1e-6, and since the tank interpolates the
    // surface near FP from the last grid, FP's lateral offset fed back on itself (it grew 14 % a
    // step upright, and jumped between two positions heeled) until the pole cells blew up.
    const auto bottomPoint = [&](double xs) {
        HullPoint p;
        p.xs = xs;
        p.theta = bottomLineAngle(xs);
        p.x = hull_.point(p.xs, p.theta);
        return p;
    };
    const HullPoint last = bottomPoint(xsLast), start = bottomPoint(xsStart);
    if (!wet(last.x) && wet(start.x)) {
        const HullPoint tip = crossingOnPath([&](double t) { return bottomPoint(xsLast + t * (xsStart - xsLast)); });
        checkOnShell(tip);
        return {tip, std::nullopt};
    }
    // The bottom reaches the end of the hull under water: the waterlines end on the end section.
    // There L and R meet (a stem line, which tabulated r(theta) widens to a sliver) or stay apart
    // across an immersed end face (a transom).
    const SectionWaterline s = sectionWaterline(xsLast);
    if (s.anyWet && !s.anyDry)
        throw std::runtime_error("waterline search: deck edge immersed " + at(xsLast) +
                                 " (the whole section is under the free surface)");
    if (!s.anyWet) throw std::runtime_error("waterline search: section " + at(xsLast) + " is dry");
    checkOnShell(s.port);
    checkOnShell(s.stbd);
    if ((s.port.x - s.stbd.x).norm() <= 1e-3 * span) return {s.port, std::nullopt};
    double thetaM = 0.5 * (s.portTheta + s.stbdTheta);
    if (!wet(hull_.point(xsLast, thetaM))) thetaM = s.thetaWet;
    HullPoint mid;
    mid.xs = xsLast;
    mid.theta = wrapTheta(thetaM);
    mid.x = hull_.point(mid.xs, mid.theta);
    return {mid, std::pair{s.port, s.stbd}};
}

double WaterlineSearch::bottomLineAngle(double xs) const {
    // The lowest point of the shell, then the middle of the arc within kBottomBand of it: on a
    // bottom flat across (z ~ c y^4) the lowest point itself is resolved only to (round-off / c)^(1/4),
    // the band's middle to round-off, and it is the centre line of an upright symmetric hull.
    const HullSurface& hull = *hull_.hull;
    const double port = hull.portSheerTheta(xs), stbd = hull.starboardSheerTheta(xs);
    const auto z = [&](double theta) { return hull_.point(xs, theta).z(); };
    const double dTheta = (stbd - port) / kBottomSamples;
    int lowest = 0;
    double zLowest = z(port);
    for (int k = 1; k <= kBottomSamples; ++k)
        if (const double zk = z(port + k * dTheta); zk < zLowest) lowest = k, zLowest = zk;
    const double band = zLowest + kBottomBand * (hull.xsMax() - hull.xsMin());
    const double centre = port + lowest * dTheta;
    // Each side: out from the lowest sample to the first above the band, then halve the bracket.
    const auto bandEdge = [&](int dir) {
        double inside = centre, outside = centre + dir * dTheta;
        while (dir * (outside - (dir > 0 ? stbd : port)) < 0.0 && z(outside) <= band) inside = outside, outside += dir * dTheta;
        if (dir * (outside - (dir > 0 ? stbd : port)) >= 0.0) return dir > 0 ? stbd : port;
        for (int it = 0; it < 100 && std::abs(outside - inside) > 1e-14; ++it) {
            const double mid = 0.5 * (inside + outside);
            (z(mid) <= band ? inside : outside) = mid;
        }
        return 0.5 * (inside + outside);
    };
    return 0.5 * (bandEdge(-1) + bandEdge(+1));
}

void WaterlineSearch::checkOnShell(const HullPoint& p) const {
    // The shell is theta in [port sheer, starboard sheer]; a crossing outside lies on the deck.
    const HullSurface& hull = *hull_.hull;
    const double slack = 1e-9;
    if (p.theta < hull.portSheerTheta(p.xs) - slack)
        throw std::runtime_error("waterline search: deck edge immersed on the port side " + at(p.xs));
    if (p.theta > hull.starboardSheerTheta(p.xs) + slack)
        throw std::runtime_error("waterline search: deck edge immersed on the starboard side " +
                                 at(p.xs));
}

double stationFraction(int i, int n, double endSpacing) {
    const double cosine = 0.5 * (1.0 - std::cos(kPi * i / (n - 1)));
    const double uniform = double(i) / (n - 1);
    const double cosineFirst = 0.5 * (1.0 - std::cos(kPi / (n - 1))), uniformFirst = 1.0 / (n - 1);
    if (endSpacing <= cosineFirst) return cosine;
    // Weight of the cosine in the blend that puts station 1 at endSpacing (uniform beyond it).
    const double w = std::max(0.0, (uniformFirst - endSpacing) / (uniformFirst - cosineFirst));
    return w * cosine + (1.0 - w) * uniform;
}

Waterlines WaterlineSearch::search() const {
    const HullSurface& hull = *hull_.hull;
    const double span = hull.xsMax() - hull.xsMin();
    // A start section with a waterline: the one whose wet arc is deepest.
    // The sections on both cores, then taken in order as a serial loop would.
    constexpr int kStartStations = 64;
    std::vector<SectionWaterline> start(kStartStations);
    std::vector<std::exception_ptr> startFailure(kStartStations);
#pragma omp parallel for schedule(static)
    for (int i = 1; i < kStartStations; ++i) {
        try {
            start[std::size_t(i)] = sectionWaterline(hull.xsMin() + span * i / kStartStations, false);
        } catch (...) {
            startFailure[std::size_t(i)] = std::current_exception();
        }
    }
    bool anyWet = false, anyDry = false, anyAllWet = false;
    double startXs = 0.0, deepest = 0.0;
    bool haveStart = false;
    for (int i = 1; i < kStartStations; ++i) {
        if (startFailure[std::size_t(i)]) std::rethrow_exception(startFailure[std::size_t(i)]);
        const double xs = hull.xsMin() + span * i / kStartStations;
        const SectionWaterline& s = start[std::size_t(i)];
        anyWet = anyWet || s.anyWet;
        anyDry = anyDry || s.anyDry;
        anyAllWet = anyAllWet || (s.anyWet && !s.anyDry);
        if (s.hasCrossings()) {
            const double depth = height(xs, s.thetaWet);
            if (!haveStart || depth < deepest) startXs = xs, deepest = depth, haveStart = true;
        }
    }
    if (!anyWet) throw std::runtime_error("waterline search: the hull is out of the water");
    if (!anyDry) throw std::runtime_error("waterline search: the hull is fully submerged");
    if (anyAllWet || !haveStart)
        throw std::runtime_error("waterline search: deck edge immersed (sections entirely under water)");

    Waterlines w;
    // FP and AP one on each core; a failure at FP is reported first, as in a serial search.
    EndPoint ends[2];
    std::exception_ptr endFailure[2];
#pragma omp parallel for schedule(static, 1)
    for (int e = 0; e < 2; ++e) {
        try {
            ends[e] = endPoint(startXs, e == 0 ? +1 : -1);
        } catch (...) {
            endFailure[e] = std::current_exception();
        }
    }
    for (const std::exception_ptr& f : endFailure)
        if (f) std::rethrow_exception(f);
    const EndPoint& fore = ends[0];
    const EndPoint& aft = ends[1];
    w.fore = fore.point;
    w.aft = aft.point;
    w.foreOnEndFace = fore.faceCrossings.has_value();
    w.aftOnEndFace = aft.faceCrossings.has_value();
    const int n = options_.stations;
    w.port.resize(n);
    w.starboard.resize(n);
    w.port.front() = w.foreOnEndFace ? fore.faceCrossings->first : w.fore;
    w.starboard.front() = w.foreOnEndFace ? fore.faceCrossings->second : w.fore;
    w.port.back() = w.aftOnEndFace ? aft.faceCrossings->first : w.aft;
    w.starboard.back() = w.aftOnEndFace ? aft.faceCrossings->second : w.aft;
    // The sections are independent: both cores share them. The first failing station (in
    // station order, as a serial search would report it) is thrown after the loop.
    std::vector<std::string> failure(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(dynamic) if (n > 32)
    for (int i = 1; i < n - 1; ++i) {
        const double u = stationFraction(i, n, options_.endStationSpacing);
        const double xs = w.fore.xs + (w.aft.xs - w.fore.xs) * u;
        try {
            const SectionWaterline s = sectionWaterline(xs);
            if (s.anyWet && !s.anyDry)
                throw std::runtime_error("waterline search: deck edge immersed " + at(xs));
            if (!s.anyWet)
                throw std::runtime_error("waterline search: the wetted surface is split, section " + at(xs) +
                                         " between FP and AP is dry");
            w.port[i] = s.port;
            w.starboard[i] = s.stbd;
            checkOnShell(s.port);
            checkOnShell(s.stbd);
        } catch (const std::exception& e) {
            failure[std::size_t(i)] = e.what();
        }
    }
    for (const std::string& f : failure)
        if (!f.empty()) throw std::runtime_error(f);
    return w;
}

}  // namespace sailtank
