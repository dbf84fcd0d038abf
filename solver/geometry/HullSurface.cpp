// The hull surface r(Xs, theta) of paper Eq. 22: tables on a uniform theta grid per station,
// second-order (blended quadratic) interpolation in Xs and theta; or the analytic Wigley hull.
#include "solver/geometry/HullSurface.hpp"

#include "solver/geometry/SectionRay.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sailtank {

namespace {

constexpr double kTwoPi = 2.0 * kPi;

// Angles of one section table: uniform, periodic over the closed parametrisation.
constexpr int kThetaNodes = 720;

// Second-order interpolation weights on x in [n_i, n_{i+1}]: the average of the quadratics
// through (i-1, i, i+1) and (i, i+1, i+2), weighted linearly by position in the interval, so
// that the interpolant passes through the data and is continuous (C1 on uniform nodes).
struct Stencil {
    int first = 0;  // index of w[0]
    int count = 0;
    std::array<double, 4> w{};
};

std::array<double, 3> lagrange3(const double* n, double x) {
    return {(x - n[1]) * (x - n[2]) / ((n[0] - n[1]) * (n[0] - n[2])),
            (x - n[0]) * (x - n[2]) / ((n[1] - n[0]) * (n[1] - n[2])),
            (x - n[0]) * (x - n[1]) / ((n[2] - n[0]) * (n[2] - n[1]))};
}

Stencil blendedQuadratic(const std::vector<double>& nodes, double x) {
    const int n = static_cast<int>(nodes.size());
    Stencil s;
    x = std::clamp(x, nodes.front(), nodes.back());
    int i = static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), x) - nodes.begin()) - 1;
    i = std::clamp(i, 0, n - 2);
    const double t = (x - nodes[i]) / (nodes[i + 1] - nodes[i]);
    const bool hasLeft = i >= 1, hasRight = i + 2 <= n - 1;
    if (hasLeft && hasRight) {
        const auto a = lagrange3(&nodes[i - 1], x);
        const auto b = lagrange3(&nodes[i], x);
        s.first = i - 1;
        s.count = 4;
        s.w = {(1.0 - t) * a[0], (1.0 - t) * a[1] + t * b[0], (1.0 - t) * a[2] + t * b[1],
               t * b[2]};
    } else {
        const int f = hasLeft ? i - 1 : i;  // n >= 3 guarantees one quadratic fits
        const auto a = lagrange3(&nodes[f], x);
        s.first = f;
        s.count = 3;
        s.w = {a[0], a[1], a[2], 0.0};
    }
    return s;
}

// The same blend on the uniform periodic theta grid (Catmull-Rom weights).
struct PeriodicStencil {
    int index[4];
    double w[4];
};

PeriodicStencil periodicQuadratic(double theta) {
    const double step = kTwoPi / kThetaNodes;
    const double u = (wrapTheta(theta) - kThetaDeckStart) / step;
    const int j = std::min(static_cast<int>(u), kThetaNodes - 1);
    const double t = u - j;
    PeriodicStencil s;
    for (int k = 0; k < 4; ++k) s.index[k] = (j - 1 + k + kThetaNodes) % kThetaNodes;
    s.w[0] = (1.0 - t) * t * (t - 1.0) / 2.0;
    s.w[1] = (1.0 - t) * (1.0 - t * t) + t * (t - 1.0) * (t - 2.0) / 2.0;
    s.w[2] = (1.0 - t) * t * (t + 1.0) / 2.0 + t * t * (2.0 - t);
    s.w[3] = t * t * (t - 1.0) / 2.0;
    return s;
}

double interpolate(const std::vector<double>& nodes, const std::vector<double>& values, double x) {
    const Stencil s = blendedQuadratic(nodes, x);
    double v = 0.0;
    for (int k = 0; k < s.count; ++k) v += s.w[k] * values[s.first + k];
    return v;
}

// Parameters of the analytic Wigley hull.
struct WigleyShape {
    double length = 0.0, beam = 0.0, draft = 0.0, freeboard = 0.0;

    double halfBeam(double x) const {
        const double xi = 2.0 * x / length;
        return std::max(0.0, 0.5 * beam * (1.0 - xi * xi));
    }
    double axis() const { return 0.5 * (freeboard - draft); }

    // Distance from the axis (0, Za) to the convex section (lens below z = 0, wall-sided up to
    // the deck) along the ray (cos theta, -sin theta) in (Y, Z).
    double radius(double x, double theta) const {
        const double b = halfBeam(x), za = axis(), t = draft, f = freeboard;
        const double c = std::abs(std::cos(theta)), s = -std::sin(theta);  // s: dZ/dr
        if (b <= 0.0) {
            // The end section is the stem line on the centre plane: only the vertical rays meet it.
            if (std::abs(std::cos(theta)) > 1e-14) return 0.0;
            return s > 0.0 ? f - za : za + t;
        }
        // Deck Z = f.
        if (s > 0.0) {
            const double rd = (f - za) / s;
            if (rd * c <= b) return rd;
        }
        // Wall |Y| = b for 0 <= Z <= f.
        if (c > 0.0) {
            const double rw = b / c;
            const double z = za + rw * s;
            if (z >= 0.0 && z <= f) return rw;
        }
        // Lens |Y| = b (1 - Z^2 / T^2): (b s^2/T^2) r^2 + (c + 2 b Za s / T^2) r - b (1 - Za^2/T^2) = 0.
        const double a = b * s * s / (t * t);
        const double bq = c + 2.0 * b * za * s / (t * t);
        const double cq = -b * (1.0 - za * za / (t * t));
        const double disc = std::sqrt(std::max(0.0, bq * bq - 4.0 * a * cq));
        return bq >= 0.0 ? -2.0 * cq / (bq + disc) : (disc - bq) / (2.0 * a);
    }
};

}  // namespace

struct HullSurface::Data {
    std::string name;
    bool analytic = false;
    WigleyShape wigley;
    // Tables: one row of kThetaNodes radii per station, for the shell (continued past the sheers)
    // and for the deck line (continued past the sheers), so that neither interpolation in Xs
    // straddles the sheer's kink: the kink sits at the interpolated sheer angle.
    std::vector<double> xs, za, portSheer, starboardSheer, rShell, rDeck;
};

namespace {

double tableRadius(const HullSurface::Data& d, double xs, double theta) {
    const Stencil sx = blendedQuadratic(d.xs, xs);
    const PeriodicStencil st = periodicQuadratic(theta);
    const double tw = wrapTheta(theta);
    const bool onDeck = tw < interpolate(d.xs, d.portSheer, xs) ||
                        tw > interpolate(d.xs, d.starboardSheer, xs);
    const std::vector<double>& table = onDeck ? d.rDeck : d.rShell;
    double v = 0.0;
    for (int a = 0; a < sx.count; ++a) {
        const double* row = &table[static_cast<size_t>(sx.first + a) * kThetaNodes];
        double ra = 0.0;
        for (int b = 0; b < 4; ++b) ra += st.w[b] * row[st.index[b]];
        v += sx.w[a] * ra;
    }
    // Overshoot of the quadratic next to a sharp end section must not flip the point across the axis.
    return std::max(0.0, v);
}

// A section in its (Y, Z) plane, port sheer first.
struct Section2 {
    double x = 0.0;
    std::vector<Eigen::Vector2d> p;
    double zKeel = 0.0, zTop = 0.0;
};

// Whether the closed polygon (section + deck line from the last point to the first) is
// star-shaped about (0, za): its polar angle never turns back.
bool starShaped(const Section2& s, double za) {
    const Eigen::Vector2d a(0.0, za);
    const size_t n = s.p.size();
    for (size_t k = 0; k < n; ++k) {
        const Eigen::Vector2d u = s.p[k] - a, v = s.p[(k + 1) % n] - a;
        // Walking port -> keel -> starboard -> deck is clockwise in (Y, Z): cross <= 0.
        if (u.x() * v.y() - u.y() * v.x() > 1e-12 * (u.squaredNorm() + v.squaredNorm())) return false;
    }
    return true;
}

// Radii of one section about (0, za) at angle theta: the shell polyline (port sheer, keel,
// starboard sheer), continued straight past each sheer; and the deck line through the sheers.
struct SectionRadii {
    double shell = 0.0, deck = 0.0;
};

SectionRadii sectionRadii(const Section2& s, double za, double theta) {
    const Eigen::Vector2d a(0.0, za), d = rayDirection(theta);
    const auto& p = s.p;
    const size_t n = p.size();
    SectionRadii r;
    double shell = -1.0;
    for (size_t k = 0; k + 1 < n; ++k) shell = std::max(shell, rayHitsSegment(a, d, p[k], p[k + 1] - p[k]));
    if (shell < 0.0) {
        // Past a sheer: the nearest crossing with the continued end segments.
        const double reach = 100.0 * ((p.front() - a).norm() + (p.back() - a).norm() + 1.0);
        double ext = -1.0;
        for (int side = 0; side < 2 && n >= 2; ++side) {
            const Eigen::Vector2d end = side ? p.back() : p.front();
            size_t k = side ? n - 2 : 1;
            // The first point distinct from the sheer gives the continued direction.
            while (k > 0 && k + 1 < n && (p[k] - end).norm() == 0.0) k += side ? -1 : 1;
            const Eigen::Vector2d dir = end - p[k];
            if (dir.norm() == 0.0) continue;
            const double t = rayHitsSegment(a, d, end, dir.normalized() * reach);
            if (t >= 0.0) ext = ext < 0.0 ? t : std::min(ext, t);
        }
        shell = ext;
    }
    // Deck line through the sheer points (horizontal where they coincide).
    Eigen::Vector2d e = p.front() - p.back();
    if (e.norm() == 0.0) e = Eigen::Vector2d(1.0, 0.0);
    const Eigen::Vector2d q = p.back() - a;
    const double den = d.x() * e.y() - d.y() * e.x();
    const double deck = std::abs(den) > 1e-14 * e.norm() ? (q.x() * e.y() - q.y() * e.x()) / den : -1.0;
    r.shell = shell >= 0.0 ? shell : std::max(deck, 0.0);
    r.deck = deck >= 0.0 ? deck : r.shell;
    return r;
}

}  // namespace

HullSurface HullSurface::fromSections(const std::vector<SectionPoints>& sections,
                                      std::string name, std::optional<double> axisHeight) {
    if (sections.size() < 3) {
        std::ostringstream m;
        m << "hull '" << name << "': " << sections.size()
          << " sections given, at least 3 expected (second-order interpolation in X)";
        throw std::runtime_error(m.str());
    }
    std::vector<Section2> secs;
    for (size_t i = 0; i < sections.size(); ++i) {
        const auto& pts = sections[i].points;
        if (pts.empty()) {
            std::ostringstream m;
            m << "hull '" << name << "': section " << i << " has no points";
            throw std::runtime_error(m.str());
        }
        Section2 s;
        for (const Vec3& q : pts) {
            if (!q.allFinite()) {
                std::ostringstream m;
                m << "hull '" << name << "': section " << i << " has a non-finite coordinate";
                throw std::runtime_error(m.str());
            }
            s.x += q.x();
            s.p.emplace_back(q.y(), q.z());
        }
        s.x /= static_cast<double>(pts.size());
        if (s.p.front().x() < s.p.back().x()) std::reverse(s.p.begin(), s.p.end());
        s.zKeel = s.zTop = s.p.front().y();
        for (const auto& q : s.p) {
            s.zKeel = std::min(s.zKeel, q.y());
            s.zTop = std::max(s.zTop, q.y());
        }
        if (!secs.empty() && !(s.x > secs.back().x)) {
            std::ostringstream m;
            m << "hull '" << name << "': section " << i << " at X = " << s.x
              << " m does not lie forward of the previous one (X = " << secs.back().x
              << " m); sections must be ordered by increasing X";
            throw std::runtime_error(m.str());
        }
        secs.push_back(std::move(s));
    }

    auto d = std::make_shared<Data>();
    d->name = std::move(name);
    const size_t n = secs.size();
    // Axis height midway between keel and deck, smoothed by one [1 2 1]/4 pass where the section
    // stays star-shaped about the smoothed point (so that r(theta) is single-valued, Eq. 22).
    std::vector<double> mid(n);
    for (size_t i = 0; i < n; ++i) mid[i] = 0.5 * (secs[i].zKeel + secs[i].zTop);
    d->za = mid;
    for (size_t i = 1; i + 1 < n && !axisHeight; ++i) {
        const double smooth = 0.25 * (mid[i - 1] + 2.0 * mid[i] + mid[i + 1]);
        if (smooth > secs[i].zKeel && smooth < secs[i].zTop && starShaped(secs[i], smooth))
            d->za[i] = smooth;
    }
    for (size_t i = 0; i < n && axisHeight; ++i) {
        d->za[i] = *axisHeight;
        const bool inside = secs[i].zTop == secs[i].zKeel ||
                            (*axisHeight > secs[i].zKeel && *axisHeight < secs[i].zTop);
        if (!inside || !starShaped(secs[i], *axisHeight)) {
            std::ostringstream m;
            m << "hull '" << d->name << "': section " << i << " (X = " << secs[i].x
              << " m) is not star-shaped about the axis at Z = " << *axisHeight
              << " m; expected an axis height that sees the whole section (or 'axis auto')";
            throw std::runtime_error(m.str());
        }
    }
    d->rShell.resize(n * kThetaNodes);
    d->rDeck.resize(n * kThetaNodes);
    for (size_t i = 0; i < n; ++i) {
        const Section2& s = secs[i];
        d->xs.push_back(s.x);
        for (int j = 0; j < kThetaNodes; ++j) {
            const SectionRadii r = sectionRadii(s, d->za[i], kThetaDeckStart + j * kTwoPi / kThetaNodes);
            d->rShell[i * kThetaNodes + j] = r.shell;
            d->rDeck[i * kThetaNodes + j] = r.deck;
        }
        const Eigen::Vector2d port = s.p.front(), stbd = s.p.back();
        d->portSheer.push_back(wrapTheta(std::atan2(d->za[i] - port.y(), port.x())));
        double ts = wrapTheta(std::atan2(d->za[i] - stbd.y(), stbd.x()));
        if (ts < kPi / 2.0 && std::abs(stbd.x()) < 1e-12) ts += kTwoPi;  // zero-width: deck end
        d->starboardSheer.push_back(ts);
    }
    HullSurface h;
    h.data_ = d;
    return h;
}

HullSurface HullSurface::wigley(double length, double beam, double draft, double freeboard) {
    if (!(length > 0.0 && beam > 0.0 && draft > 0.0 && freeboard > 0.0)) {
        std::ostringstream m;
        m << "Wigley hull: length, beam, draft and freeboard must be positive (got " << length
          << ", " << beam << ", " << draft << ", " << freeboard << " m)";
        throw std::runtime_error(m.str());
    }
    auto d = std::make_shared<Data>();
    std::ostringstream n;
    n << "Wigley L " << length << " m, B " << beam << " m, T " << draft << " m";
    d->name = n.str();
    d->analytic = true;
    d->wigley = WigleyShape{length, beam, draft, freeboard};
    HullSurface h;
    h.data_ = d;
    return h;
}

const std::string& HullSurface::name() const { return data_->name; }
bool HullSurface::isAnalytic() const { return data_->analytic; }

double HullSurface::xsMin() const {
    return data_->analytic ? -0.5 * data_->wigley.length : data_->xs.front();
}
double HullSurface::xsMax() const {
    return data_->analytic ? 0.5 * data_->wigley.length : data_->xs.back();
}

double HullSurface::axisHeight(double xs) const {
    return data_->analytic ? data_->wigley.axis() : interpolate(data_->xs, data_->za, xs);
}

double HullSurface::radius(double xs, double theta) const {
    xs = std::clamp(xs, xsMin(), xsMax());
    return data_->analytic ? data_->wigley.radius(xs, theta) : tableRadius(*data_, xs, theta);
}

Vec3 HullSurface::point(double xs, double theta) const {
    xs = std::clamp(xs, xsMin(), xsMax());
    const double r = radius(xs, theta);
    return Vec3(xs, r * std::cos(theta), axisHeight(xs) - r * std::sin(theta));
}

Vec3 HullSurface::normal(double xs, double theta) const {
    // Outward normal X_xs x X_theta (Eq. 22), central differences of the interpolant
    // (one-sided at the ends of the axis).
    const double span = xsMax() - xsMin();
    const double hx = 1e-6 * span, ht = 1e-6;
    const double x0 = std::max(xsMin(), xs - hx), x1 = std::min(xsMax(), xs + hx);
    const Vec3 dxs = (point(x1, theta) - point(x0, theta)) / (x1 - x0);
    const Vec3 dth = (point(xs, theta + ht) - point(xs, theta - ht)) / (2.0 * ht);
    Vec3 n = dxs.cross(dth);
    const double len = n.norm();
    if (dth.norm() > 1e-12 * span && len > 1e-12 * dxs.norm() * dth.norm()) return n / len;
    // Degenerate (zero-radius end, stem line): the axis end closes the hull, outward along X.
    return Vec3(xs < 0.5 * (xsMin() + xsMax()) ? -1.0 : 1.0, 0.0, 0.0);
}

double HullSurface::portSheerTheta(double xs) const {
    if (data_->analytic) {
        const auto& w = data_->wigley;
        return std::atan2(w.axis() - w.freeboard, w.halfBeam(std::clamp(xs, xsMin(), xsMax())));
    }
    return interpolate(data_->xs, data_->portSheer, xs);
}

double HullSurface::starboardSheerTheta(double xs) const {
    if (data_->analytic) return kPi - portSheerTheta(xs);
    return interpolate(data_->xs, data_->starboardSheer, xs);
}

bool HullSurface::contains(const Vec3& X) const {
    if (!(X.x() >= xsMin() && X.x() <= xsMax())) return false;
    const double dz = axisHeight(X.x()) - X.z();
    const double rho = std::hypot(X.y(), dz);
    if (rho == 0.0) return radius(X.x(), 0.0) > 0.0 || radius(X.x(), kPi) > 0.0;
    return rho < radius(X.x(), std::atan2(dz, X.y()));
}

}  // namespace sailtank
