#include "app/SessionYacht.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/SessionError.hpp"
#include "app/SessionGrid.hpp"
#include "app/SessionHull.hpp"
#include "solver/geometry/Hydrostatics.hpp"
#include "solver/geometry/WaterlineSearch.hpp"

namespace sailtank {
namespace {

const char* const kDofKeys[kDofCount] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

std::string dofPointer(Dof d) { return std::string("/procedure/dofs/") + kDofKeys[int(d)]; }

bool isTowed(ProcedureType t) { return t != ProcedureType::FreeRunning; }

// The leeway-heel test starts upright and straight ahead and ramps heel and leeway in after the
// speed ramp (paper, "Simulation procedure"); every other test starts at the session attitude.
bool rampsAttitude(const ProcedureSpec& p) {
    return p.type == ProcedureType::LeewayHeel && p.attitude_ramp_time_s > 0.0;
}

HullAttitude startAttitude(const Session& s) {
    HullAttitude a = s.hull.attitude;
    if (rampsAttitude(s.procedure)) a.heel_deg = a.leeway_deg = 0.0;
    return a;
}

LiftingSurface liftingSurface(const FoilSpec& f, const std::string& name,
                              const std::filesystem::path& file, const std::string& pointer) {
    if (f.three_d_factor)
        throw SessionError(file.string(), pointer + "/three_d_factor",
                           "no three_d_factor: the yacht model's lift slope has the Helmbold "
                           "aspect-ratio correction of the planform (remove the field)");
    LiftingSurface s;
    s.name = name;
    s.planform = {f.span_m,          f.root_chord_m, f.tip_chord_m, degToRad(f.sweep_deg),
                  f.thickness_ratio, f.section};
    s.root = f.position_m;
    s.rake_rad = degToRad(f.rake_deg);
    s.rootAgainstHull = true;
    s.sectionSlopeFactor = f.lift_curve_slope_per_rad / (2.0 * kPi);
    s.stallAngle_rad = degToRad(f.stall_angle_deg);
    s.profileDrag = f.cd0;
    return s;
}

// The bulb as a low-aspect lifting body: its side elevation (length x diameter) is the
// planform, hanging from its top, with the session's drag on the frontal area carried over to
// that planform.
LiftingSurface bulbSurface(const BulbSpec& b) {
    LiftingSurface s;
    s.name = "bulb";
    s.planform = {b.diameter_m,
                  b.length_m,
                  b.length_m,
                  0.0,
                  b.diameter_m / b.length_m,
                  "bulb (low-aspect body)"};
    s.root = b.position_m + Vec3(0.0, 0.0, 0.5 * b.diameter_m);
    s.rootAgainstHull = false;
    s.stallAngle_rad = degToRad(25.0);
    s.profileDrag = b.cd0 * (0.25 * kPi * b.diameter_m * b.diameter_m) / s.planform.area();
    return s;
}

// Coefficients of a sail that gives no force: the session's procedure runs with no sails set.
SailCoefficientTable bareMast() { return {{0.0, 180.0}, {0.0, 0.0}, {0.0, 0.0}}; }

// A forced history in the session is measured from the initial attitude, in deg or m; the
// rigid body follows it in generalised coordinates (rad, m), held before its first and after its
// last knot.
DofSetting forcedSetting(const ForcedHistory& h, Dof d, double initial) {
    ForcedMotion m{ForcedMotion::Kind::Piecewise};
    m.knotTime_s = h.time_s;
    for (double v : h.value) m.knotValue.push_back(initial + (isRotation(d) ? degToRad(v) : v));
    return DofSetting::forcedBy(m);
}

// The section of the hull placed at `a` below z = 0 at station xs: the polygon round the girth
// clipped to the half plane z <= 0 (Sutherland-Hodgman), its area by the shoelace formula, and
// its lowest point.
struct ImmersedSection {
    double area_m2 = 0.0;
    double lowest_z = 0.0;
};
ImmersedSection immersedSection(const HullSurface& hull, const Attitude& a, double xs) {
    constexpr int kGirth = 360;
    std::vector<Vec3> ring(kGirth);
    for (int k = 0; k < kGirth; ++k) ring[k] = a.toGround(hull.point(xs, 2.0 * kPi * k / kGirth));
    std::vector<Eigen::Vector2d> clipped;
    ImmersedSection out;
    for (int k = 0; k < kGirth; ++k) {
        const Vec3& p = ring[k];
        const Vec3& q = ring[(k + 1) % kGirth];
        out.lowest_z = std::min(out.lowest_z, p.z());
        if (p.z() <= 0.0) clipped.emplace_back(p.y(), p.z());
        if ((p.z() < 0.0) != (q.z() < 0.0) && p.z() != q.z()) {
            const double s = p.z() / (p.z() - q.z());
            clipped.emplace_back(p.y() + s * (q.y() - p.y()), 0.0);
        }
    }
    for (std::size_t k = 0; k < clipped.size(); ++k) {
        const Eigen::Vector2d& p = clipped[k];
        const Eigen::Vector2d& q = clipped[(k + 1) % clipped.size()];
        out.area_m2 += 0.5 * (p.x() * q.y() - q.x() * p.y());
    }
    out.area_m2 = std::abs(out.area_m2);
    return out;
}

}  // namespace

ReferenceScales sessionScales(const Session& s) {
    ReferenceScales sc;
    sc.length_m = s.hull.reference_length_m;
    sc.speed_mps = s.procedure.speed.metresPerSecond(sc.length_m, sc.constants.gravity);
    return sc;
}

MassProperties sessionMass(const Session& s) {
    MassProperties m;
    m.mass_kg = s.mass.mass_kg;
    m.inertia_kgm2 = inertiaTensor(s.mass, s.hull.reference_length_m);
    m.centreOfGravity = s.mass.cg_m;
    return m;
}

Appendages sessionAppendages(const Session& s, const std::filesystem::path& file) {
    const AppendageSpec& a = s.appendages;
    const std::string needs = "the yacht model (paper Eqs. 17-22) needs a keel fin and a rudder";
    if (!a.keel) throw SessionError(file.string(), "/appendages/keel", "a keel: " + needs);
    if (!a.rudder) throw SessionError(file.string(), "/appendages/rudder", "a rudder: " + needs);
    Appendages out;
    out.keel = liftingSurface(*a.keel, "keel", file, "/appendages/keel");
    out.rudder = liftingSurface(*a.rudder, "rudder", file, "/appendages/rudder");
    if (a.bulb) out.bulb = bulbSurface(*a.bulb);
    if (a.trim_tab) {
        // The solver carries the trim tab as a plain flap on the keel of chord fraction E.
        const auto meanChord = [](const FoilSpec& f) {
            return 0.5 * (f.root_chord_m + f.tip_chord_m);
        };
        const double e = meanChord(*a.trim_tab) / meanChord(*a.keel);
        if (!(e > 0.0 && e < 1.0))
            throw SessionError(file.string(), "/appendages/trim_tab",
                               "a trim tab of mean chord below the keel's (flap chord fraction " +
                                   std::to_string(e) + " not in (0, 1))");
        out.keel.flapChordFraction = e;
    }
    out.interaction.c1 = a.interaction.c1;
    out.interaction.c2 = a.interaction.c2;
    return out;
}

SailPlan sessionSailPlan(const Session& s, const std::filesystem::path& file) {
    SailPlan plan;
    plan.airDensity = PhysicalConstants{}.air_density;
    if (!s.sails) {
        plan.sails = {{"none (no sails in the session)", 1.0, Vec3::Zero(), bareMast()}};
        return plan;
    }
    const SailPlanSpec& p = *s.sails;
    auto sail = [](const std::string& name, const SailSpec& spec, SailCoefficientTable table) {
        return Sail{name, spec.area_m2, Vec3(spec.ce_x_m, 0.0, spec.ce_height_m), std::move(table)};
    };
    plan.sails.push_back(sail("main", p.main, SailCoefficientTable::imsMainsail()));
    if (p.jib) plan.sails.push_back(sail("jib", *p.jib, SailCoefficientTable::imsJib()));
    plan.flat = p.flat;
    plan.reef = p.reef;
    // The session gives centres of effort, not the rig: a triangular mainsail's centre of effort
    // stands at about 0.4 of the mast height (a third of the luff above a boom at 0.1), and the
    // IMS effective height is 1.1 times the mast height above the water.
    if (!(p.main.ce_height_m > 0.0))
        throw SessionError(file.string(), "/sails/main/ce_height_m", "a height above 0 m");
    plan.deckHeight_m = 0.0;
    plan.effectiveRigHeight_m = 1.1 * p.main.ce_height_m / 0.4;
    return plan;
}

Wind sessionWind(const Session& s) {
    if (!s.wind) return Wind{};
    const WindSpec& w = *s.wind;
    const ReferenceScales sc = sessionScales(s);
    Wind wind = Wind::fromTrueWindAngle(
        w.true_wind_speed.metresPerSecond(sc.length_m, sc.constants.gravity),
        degToRad(w.true_wind_angle_deg), degToRad(startAttitude(s).leeway_deg));
    wind.referenceHeight_m = w.reference_height_m;
    wind.gradientExponent = w.gradient_exponent;
    return wind;
}

AutopilotGains sessionAutopilotGains(const Session& s) {
    if (!s.autopilot) return {};
    return AutopilotGains::fromNonDimensionalGains(s.autopilot->gp, s.autopilot->gd,
                                                   sessionScales(s));
}

RudderLimits sessionRudderLimits(const Session& s) {
    RudderLimits limits;
    if (s.autopilot) {
        limits.maxAngle_rad = degToRad(s.autopilot->rudder_limit_deg);
        limits.maxRate_radps = degToRad(s.autopilot->rudder_rate_limit_deg_per_s);
    }
    return limits;
}

Procedure sessionProcedure(const Session& s, const std::filesystem::path& file) {
    const ProcedureSpec& p = s.procedure;
    const double speed = sessionScales(s).speed_mps;
    const bool towed = isTowed(p.type);
    const double speedRampEnd = towed ? p.speed_ramp_time_s : 0.0;
    const double attitudeRampEnd = speedRampEnd + (rampsAttitude(p) ? p.attitude_ramp_time_s : 0.0);
    const bool pilot = !towed && s.autopilot.has_value();

    // Phase boundaries: the ends of the ramps, the releases, the autopilot engagement. Between
    // two boundaries every DOF has one setting; a forced history runs through them.
    std::vector<double> starts = {0.0, speedRampEnd, attitudeRampEnd};
    if (pilot) starts.push_back(s.autopilot->start_time_s);
    for (const DofSpec& d : p.dofs) starts.push_back(d.released_at_s);
    for (int i = 0; i < kDofCount; ++i) {
        const DofSpec& d = p.dofs[i];
        if (d.mode != DofBinding::Forced) continue;
        const std::string key = isRotation(Dof(i)) ? "/forced/value_deg" : "/forced/value_m";
        if (d.forced.value.empty() || d.forced.value.front() != 0.0)
            throw SessionError(file.string(), dofPointer(Dof(i)) + key + "/0",
                               "0 (forced values are measured from the initial attitude)");
    }
    const DofVector initial = generalisedCoordinates(initialYachtState(s).body);
    std::erase_if(starts, [](double t) { return !(t >= 0.0); });
    std::sort(starts.begin(), starts.end());
    starts.erase(std::unique(starts.begin(), starts.end()), starts.end());

    const HullAttitude target = s.hull.attitude;
    Procedure procedure;
    for (std::size_t k = 0; k < starts.size(); ++k) {
        const double a = starts[k];
        const bool last = k + 1 == starts.size();
        const double b = last ? std::numeric_limits<double>::infinity() : starts[k + 1];
        const double mid = last ? a + 1.0 : 0.5 * (a + b);
        ProcedurePhase phase;
        phase.duration_s = last ? 0.0 : b - a;
        phase.name = mid < speedRampEnd                      ? "accelerate"
                     : mid < attitudeRampEnd                 ? "set heel and leeway"
                     : p.type == ProcedureType::FreeRunning  ? "free running"
                     : p.type == ProcedureType::ForcedMotion ? "forced motion"
                                                             : "measure";
        for (int i = 0; i < kDofCount; ++i) {
            const Dof d = Dof(i);
            const DofSpec& spec = p.dofs[i];
            DofSetting& out = phase.dofs[i];
            // Not yet released: held where the phase finds it.
            const DofBinding mode = mid < spec.released_at_s ? DofBinding::Fixed : spec.mode;
            switch (mode) {
                case DofBinding::Free:
                    out = DofSetting::free();
                    break;
                case DofBinding::Damped:
                    out = DofSetting::free(spec.damping);
                    break;
                case DofBinding::Forced:
                    out = forcedSetting(spec.forced, d, initial(i));
                    break;
                case DofBinding::Fixed:
                    out = DofSetting::fixed();
                    // Surge fixed to the carriage, which runs up to the procedure speed.
                    if (d == Dof::Surge)
                        out = DofSetting::forcedBy({ForcedMotion::Kind::Rate, 0.0, speed,
                                                    mid < speedRampEnd ? speedRampEnd - a : 0.0});
                    // The carriage sets the heel and the leeway of the leeway-heel test.
                    if (mid >= speedRampEnd && mid < attitudeRampEnd &&
                        (d == Dof::Roll || d == Dof::Yaw))
                        out = DofSetting::forcedBy(
                            {ForcedMotion::Kind::RampTo,
                             degToRad(d == Dof::Roll ? target.heel_deg : target.leeway_deg), 0.0,
                             attitudeRampEnd - a});
                    break;
            }
        }
        if (k == 0) phase.autopilotEngaged = false;
        if (pilot && a == s.autopilot->start_time_s) {
            phase.autopilotEngaged = true;
            phase.gains = sessionAutopilotGains(s);
            phase.targetHeading_rad =
                sessionReferenceHeading(s) + degToRad(s.autopilot->target_heading_deg);
        }
        procedure.phases.push_back(phase);
    }
    return procedure;
}

double sessionTimeStep(const Session& s) {
    const TimeStepSpec& ts = s.numerics.time_step;
    if (ts.kind == TimeStepSpec::Kind::Fixed) return ts.value;
    const ReferenceScales sc = sessionScales(s);
    const int ni = sessionGridDimensions(s.numerics).ni;
    return ts.value * (sc.length_m / ni) / sc.speed_mps;
}

double sessionReferenceHeading(const Session& s) { return degToRad(startAttitude(s).leeway_deg); }

long sessionLastStep(const Session& s, double dt) {
    if (s.procedure.duration_s) return std::lround(*s.procedure.duration_s / dt);
    return s.numerics.max_steps;
}

YachtModel sessionYachtModel(const Session& s, const std::filesystem::path& file) {
    YachtModel m;
    m.mass = sessionMass(s);
    m.appendages = sessionAppendages(s, file);
    m.sails = sessionSailPlan(s, file);
    m.rudderLimits = sessionRudderLimits(s);
    m.procedure = sessionProcedure(s, file);
    try {
        validate(m);
    } catch (const std::invalid_argument& e) {
        throw SessionError(file.string(), "", std::string("a consistent yacht model: ") + e.what());
    }
    return m;
}

YachtState initialYachtState(const Session& s) {
    const Attitude a = toAttitude(startAttitude(s));
    YachtState st;
    st.body.orientation = quaternionFromEuler(a.heel_rad, a.trim_rad, a.heading_rad);
    st.body.position = a.toGround(s.mass.cg_m);
    const bool fromRest = isTowed(s.procedure.type) && s.procedure.speed_ramp_time_s > 0.0;
    if (!fromRest) st.body.velocity = Vec3(sessionScales(s).speed_mps, 0.0, 0.0);
    if (s.appendages.rudder) st.rudder_rad = degToRad(s.appendages.rudder->deflection_deg);
    if (s.appendages.trim_tab) st.trimTab_rad = degToRad(s.appendages.trim_tab->deflection_deg);
    st.autopilot.commandedRudder_rad = st.rudder_rad;
    st.wind = sessionWind(s);
    return st;
}

CanoeBody sessionCanoeBody(const Session& s, const HullSurface& hull,
                           const std::filesystem::path& file, std::vector<std::string>& warnings) {
    // The regression's particulars are those of the upright hull floating free at the session's
    // mass and centre of gravity.
    const Hydrostatics hydrostatics(hull);
    const EquilibriumResult floating =
        hydrostatics.equilibrium(s.mass.mass_kg, s.mass.cg_m, 0.0, 0.0);
    if (!floating.converged)
        throw SessionError(file.string(), "/mass/mass_kg",
                           "a mass the hull floats upright at (" + floating.message + ")");
    const Attitude a = Attitude::fromHeelTrimSinkage(0.0, floating.trim_rad, floating.sinkage_m);
    Waterlines waterlines;
    try {
        waterlines =
            WaterlineSearch(PlacedHull{&hull, a}, [](double, double) { return 0.0; }).search();
    } catch (const std::runtime_error& e) {
        throw SessionError(file.string(), "/hull",
                           std::string("a hull with a waterline floating upright: ") + e.what());
    }
    const HydrostaticResult r = hydrostatics.compute(a, s.mass.cg_m);
    constexpr int kStations = 201;
    double draft = 0.0, maxSection = 0.0;
    for (int i = 0; i < kStations; ++i) {
        const double xs = hull.xsMin() + (hull.xsMax() - hull.xsMin()) * i / (kStations - 1);
        const ImmersedSection sec = immersedSection(hull, a, xs);
        draft = std::max(draft, -sec.lowest_z);
        maxSection = std::max(maxSection, sec.area_m2);
    }
    const double xFore = a.toHull(waterlines.fore.x).x();
    CanoeBody c;
    c.lwl_m = r.lwl_m;
    c.bwl_m = r.bwl_m;
    c.draft_m = draft;
    c.volume_m3 = r.volume_m3;
    c.waterplaneArea_m2 = r.waterplaneArea_m2;
    c.wettedArea_m2 = r.wettedArea_m2;
    c.prismaticCoefficient = r.volume_m3 / (maxSection * r.lwl_m);
    c.lcbFraction = (xFore - r.lcb_m) / r.lwl_m;
    c.lcfFraction = (xFore - a.toHull(r.waterplaneCentroid).x()) / r.lwl_m;
    // The regression is not extrapolated in its form parameters: outside the series they are
    // taken at the edge of its range, and the caller is told.
    const auto toRange = [&](const char* name, double& v, double lo, double hi) {
        const double clamped = std::clamp(v, lo, hi);
        if (clamped != v)
            warnings.push_back(file.string() + ": warning: /hull: canoe-body " + name + " " +
                               std::to_string(v) + " outside the DSYHS range [" +
                               std::to_string(lo) + ", " + std::to_string(hi) +
                               "]: the fast hull model takes " + std::to_string(clamped));
        v = clamped;
    };
    toRange("prismatic coefficient", c.prismaticCoefficient, 0.52, 0.60);
    toRange("LCB fraction", c.lcbFraction, 0.50, 0.582);
    toRange("LCF fraction", c.lcfFraction, 0.518, 0.595);
    c.resistanceCentre = Vec3(r.lcb_m, 0.0, r.vcb_m);
    // Slender-body side force grows where the span grows: its centre lies in the fore body, taken
    // a third of the waterline length aft of the fore end.
    c.sideForceCentre = Vec3(xFore - r.lwl_m / 3.0, 0.0, r.vcb_m);
    try {
        validate(c);
    } catch (const std::invalid_argument& e) {
        throw SessionError(
            file.string(), "/hull",
            std::string("a canoe body inside the fast hull model's range: ") + e.what());
    }
    return c;
}

std::shared_ptr<FastHullModel> sessionFastHullModel(const Session& s,
                                                    const std::filesystem::path& file,
                                                    std::vector<std::string>& warnings) {
    const HullSurface hull = sessionHullSurface(s, file);
    const CanoeBody canoe = sessionCanoeBody(s, hull, file, warnings);
    // Coarse integration: the restoring force is evaluated at every RK4 stage.
    HydrostaticsOptions coarse;
    coarse.stations = 41;
    coarse.girthPoints = 81;
    return std::make_shared<FastHullModel>(
        canoe, sessionMass(s), std::make_shared<HullHydrostaticRestoring>(hull, coarse));
}

}  // namespace sailtank
