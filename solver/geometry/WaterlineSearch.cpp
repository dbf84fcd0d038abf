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
constexpr int kMaxEndIterations = 200;
constexpr double kEndBackOff = 1e-6;  // of the hull axis' span: see endPoint()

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

HullPoint WaterlineSearch::bisect(double xsDry, double thetaDry, double xsWet,
                                  double thetaWet) const {
    // Fig. 8: shrink the parameter interval, keeping one end dry and one wet. The new point is
    // where the height above the surface, linear between the ends, is zero (regula falsi), with
    // the Illinois rule (an end kept twice has its height halved) so that both ends close in:
    // about 8 evaluations of h to the tolerance where halving takes 25. It falls back to halving
    // where the interpolated point is not strictly inside the interval.
    const double xs0 = xsDry, th0 = thetaDry, dXs = xsWet - xsDry, dTh = thetaWet - thetaDry;
    double tDry = 0.0, tWet = 1.0;
    Vec3 xDry = hull_.point(xsDry, thetaDry), xWet = hull_.point(xsWet, thetaWet);
    double gDry = heightAboveSurface(xDry), gWet = heightAboveSurface(xWet);
    const bool bracketed = gDry >= 0.0 && gWet < 0.0;
    int kept = 0;  // the end the last step kept: +1 dry, -1 wet
    for (int it = 0; it < 200 && (xDry - xWet).norm() > options_.tolerance; ++it) {
        double t = bracketed ? tDry + (tWet - tDry) * gDry / (gDry - gWet) : 0.5 * (tDry + tWet);
        if (!(t > tDry && t < tWet)) t = 0.5 * (tDry + tWet);
        if (!(t > tDry && t < tWet)) break;  // parameters at round-off
        const Vec3 p = hull_.point(xs0 + t * dXs, th0 + t * dTh);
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
    HullPoint r;
    const double t = 0.5 * (tDry + tWet);
    r.xs = xs0 + t * dXs;
    r.theta = wrapTheta(th0 + t * dTh);
    r.x = hull_.point(r.xs, r.theta);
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
    // Fig. 9: section waterline points L, R; their midpoint M on the hull; the waterline on the
    // line from M towards the end (constant theta); move the section there; repeat until the
    // end point stops moving.
    const HullSurface& hull = *hull_.hull;
    const double span = hull.xsMax() - hull.xsMin();
    // The end section itself may be degenerate (a stem line, where r jumps in theta); its waterline
    // is taken this close to it, where the angle still resolves the section to round-off.
    const double xsLast = (direction > 0 ? hull.xsMax() : hull.xsMin()) -
                          direction * std::max(options_.tolerance, 1e-8 * span);
    // The section is moved to kEndBackOff short of the last line crossing, not onto it. At the
    // crossing itself the wet arc is a sliver whose L and R are set by round-off: on a spoon bow,
    // flat across at the tip, M then wandered 1e-4 m to either side from one time step to the next
    // and the pole cells, y+ ~ 1 thin, saw that as a grid velocity. Behind the tip L and R are
    // resolved and M moves smoothly with the attitude and the surface (on a symmetric hull and
    // surface it is the centre line, as it should be).
    const double backOff = kEndBackOff * span;
    double xs = xsStart;
    std::optional<HullPoint> lineCrossing;
    for (int it = 0; it < kMaxEndIterations; ++it) {
        const SectionWaterline s = sectionWaterline(xs);
        if (s.anyWet && !s.anyDry)
            throw std::runtime_error("waterline search: deck edge immersed " + at(xs) +
                                     " (the whole section is under the free surface)");
        if (!s.anyWet) {
            // Stepped exactly onto the tip: the last line crossing is the end point.
            if (lineCrossing) return {*lineCrossing, std::nullopt};
            throw std::runtime_error("waterline search: section " + at(xs) + " is dry");
        }
        double thetaM = 0.5 * (s.portTheta + s.stbdTheta);
        if (!wet(hull_.point(xs, thetaM))) thetaM = s.thetaWet;
        if (!wet(hull_.point(xsLast, thetaM))) {
            const HullPoint crossing = bisect(xsLast, thetaM, xs, thetaM);
            if (lineCrossing && std::abs(crossing.xs - lineCrossing->xs) <= 10.0 * options_.tolerance) {
                // L, R and the end point have met on the line
                checkOnShell(crossing);
                return {crossing, std::nullopt};
            }
            lineCrossing = crossing;
            // Short of the crossing, but never behind the section we came from.
            const double behind = crossing.xs - direction * backOff;
            xs = direction * (behind - xs) > 0.0 ? behind : 0.5 * (xs + crossing.xs);
            continue;
        }
        lineCrossing.reset();
        if (std::abs(xsLast - xs) > 10.0 * options_.tolerance) {
            xs = xsLast;
            continue;
        }
        // The waterline reaches the end section: L and R meet there (a stem line, which
        // tabulated r(theta) widens to a sliver) or stay apart across an immersed end face
        // (a transom).
        checkOnShell(s.port);
        checkOnShell(s.stbd);
        if ((s.port.x - s.stbd.x).norm() <= 1e-3 * span) return {s.port, std::nullopt};
        HullPoint mid;
        mid.xs = xs;
        mid.theta = wrapTheta(thetaM);
        mid.x = hull_.point(mid.xs, mid.theta);
        return {mid, std::pair{s.port, s.stbd}};
    }
    throw std::runtime_error("waterline search: the " +
                             std::string(direction > 0 ? "fore" : "aft") +
                             " end point did not converge in " + std::to_string(kMaxEndIterations) +
                             " iterations");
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
