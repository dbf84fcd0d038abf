// Fast hull model (not CFD): roll and heave decay periods against 2 pi sqrt(I/(Delta GM)) and
// 2 pi sqrt(m/(rho g A_wp)); DSYHS resistance and slender-body side force properties; the
// flow-solver coupling path (forces held over the step, sub-iterations) and its order.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "IaccYacht.hpp"

using namespace sailtank;
using namespace sailtank::testing;

namespace {

// Mean period from the upward zero crossings of x(t) - mean.
double measuredPeriod(const std::vector<double>& t, const std::vector<double>& x, double mean) {
    std::vector<double> crossings;
    for (std::size_t i = 1; i < x.size(); ++i) {
        const double a = x[i - 1] - mean, b = x[i] - mean;
        if (a < 0.0 && b >= 0.0) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
    }
    return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

// Free decay of one DOF (the others fixed) from state s under loads plus gravity.
double decayPeriod(const MassProperties& mass, RigidBodyState s, int dof, const LoadFunction& hull,
                   double dt, int steps, double mean) {
    MotionConstraints c;
    for (auto& d : c.settings) d = DofSetting::fixed();
    c.settings[dof] = DofSetting::free();
    c.anchor.q0 = generalisedCoordinates(s);
    const double weight = mass.mass_kg * PhysicalConstants{}.gravity;
    const LoadFunction f = [&](const RigidBodyState& b) {
        Wrench w = hull(b);
        w.force.z() -= weight;
        return w;
    };
    std::vector<double> t, x;
    for (int n = 0; n < steps; ++n) {
        s = step(mass, s, c, f, dt);
        t.push_back(s.time_s);
        x.push_back(generalisedCoordinates(s)(dof));
    }
    return measuredPeriod(t, x, mean);
}

// A flow-solver stand-in: the fast model's forces, but only at the accepted (or advanced) flow
// state, as a CFD solver would give them.
class HeldFlowHull final : public HullForces {
public:
    explicit HeldFlowHull(std::shared_ptr<FastHullModel> m) : model_(std::move(m)) {}
    std::string name() const override { return "held-flow stand-in for CFD (test)"; }
    bool evaluatesTrialStates() const override { return false; }
    HullLoad forces(const RigidBodyState& s) override { return model_->forces(s); }
    void advance(const RigidBodyState&, const RigidBodyState&, double) override { ++advances; }
    void accept() override { ++accepts; }
    int advances = 0, accepts = 0;

private:
    std::shared_ptr<FastHullModel> model_;
};

Procedure heaveOnly() {
    ProcedurePhase p;
    p.name = "heave decay";
    for (auto& d : p.dofs) d = DofSetting::fixed();
    p.dofs[2] = DofSetting::free();
    return {{p}};
}

double heaveAfter(std::shared_ptr<HullForces> hull, int subIterations, double dt, int steps) {
    YachtModel m = iaccModel(heaveOnly());
    m.coupling.subIterations = subIterations;
    SailingYacht yacht(m, hull);
    YachtState s;
    s.body.position = Vec3(0.0, 0.0, -2.7 + 0.05);
    for (int n = 0; n < steps; ++n) yacht.advance(s, dt);
    return s.body.position.z();
}

}  // namespace

TEST(FastHullModel, HeaveAndRollDecayPeriods) {
    // The IACC-like fast model with the linearised restoring fixture, added mass zero.
    const MassProperties mass = iaccMass();
    auto hull = iaccFastHull();
    const auto restoring = iaccRestoring();
    const LoadFunction loads = [&](const RigidBodyState& b) { return hull->forces(b).total; };
    const double g = PhysicalConstants{}.gravity;
    for (int dof : {2, 3}) {
        RigidBodyState s;
        s.position = Vec3(0.0, 0.0, restoring->equilibriumHeight_m + (dof == 2 ? 0.05 : 0.0));
        if (dof == 3) s.orientation = quaternionFromEuler(degToRad(2.0), 0.0, 0.0);
        const double expected = dof == 2
            ? 2.0 * kPi * std::sqrt(mass.mass_kg / (1025.0 * g * restoring->waterplaneArea_m2))
            : 2.0 * kPi * std::sqrt(mass.inertia_kgm2(0, 0) /
                                    (1025.0 * g * restoring->volume_m3 * restoring->gmTransverse_m));
        const double period = decayPeriod(mass, s, dof, loads, expected / 400.0, 400 * 6,
                                          dof == 2 ? restoring->equilibriumHeight_m : 0.0);
        std::printf("%s: period %.5f s, %s = %.5f s, rel. diff %.2e\n", dof == 2 ? "heave" : "roll ",
                    period, dof == 2 ? "2 pi sqrt(m/(rho g A_wp))" : "2 pi sqrt(I/(Delta GM))", expected,
                    std::abs(period - expected) / expected);
        EXPECT_NEAR(period, expected, 0.02 * expected);
    }
}

TEST(FastHullModel, DecayWithHullHydrostaticsOfAWigleyHull) {
    // The geometric restoring (solver/geometry Hydrostatics) of a Wigley hull, L/B 5, B/T 6,
    // floating at its design draft; periods against GM and A_wp from the same hydrostatics.
    const double L = 17.8, B = 3.56, T = 0.6;
    HydrostaticsOptions opt;
    opt.stations = 41;
    opt.girthPoints = 81;
    auto restoring = std::make_shared<HullHydrostaticRestoring>(HullSurface::wigley(L, B, T, 1.0), opt);
    MassProperties mass;
    mass.centreOfGravity = Vec3(0.0, 0.0, -0.1);
    const HydrostaticResult rest = restoring->hydrostatics().compute(Attitude{}, mass.centreOfGravity);
    mass.mass_kg = rest.displacement_kg;
    mass.inertia_kgm2 = Vec3(mass.mass_kg * std::pow(0.4 * B, 2), 1.0, 1.0).asDiagonal();
    std::printf("Wigley: displacement %.2f kg (4/9 L B T rho = %.2f), A_wp %.4f m^2, GM_T %.5f m\n",
                rest.displacement_kg, 4.0 / 9.0 * L * B * T * 1025.0, rest.waterplaneArea_m2,
                rest.gmTransverse_m);
    const double g = PhysicalConstants{}.gravity;
    const LoadFunction loads = [&](const RigidBodyState& b) { return restoring->restoring(b, mass); };
    for (int dof : {2, 3}) {
        RigidBodyState s;
        s.position = Vec3(0.0, 0.0, -0.1 + (dof == 2 ? 0.02 : 0.0));
        if (dof == 3) s.orientation = quaternionFromEuler(degToRad(3.0), 0.0, 0.0);
        const double expected = dof == 2
            ? 2.0 * kPi * std::sqrt(mass.mass_kg / (1025.0 * g * rest.waterplaneArea_m2))
            : 2.0 * kPi * std::sqrt(mass.inertia_kgm2(0, 0) / (mass.mass_kg * g * rest.gmTransverse_m));
        const double period = decayPeriod(mass, s, dof, loads, expected / 40.0, 100, dof == 2 ? -0.1 : 0.0);
        std::printf("%s: period %.5f s, expected %.5f s, rel. diff %.2e (%s)\n", dof == 2 ? "heave" : "roll ",
                    period, expected, std::abs(period - expected) / expected, restoring->name().c_str());
        EXPECT_NEAR(period, expected, 0.02 * expected);
    }
}

TEST(FastHullModel, ResistanceAndSideForce) {
    FastHullModel hull(iaccCanoeBody(), iaccMass(), iaccRestoring());
    EXPECT_NE(hull.name().find("fast model (not CFD)"), std::string::npos);
    const CanoeBody c = iaccCanoeBody();
    std::printf("%6s %10s %12s %12s %12s\n", "Fn", "Rr/(rho g V)", "R_f [N]", "R_r [N]", "total [N]");
    double previous = 0.0;
    for (double fn = 0.15; fn <= 0.451; fn += 0.05) {
        RigidBodyState s;
        s.position.z() = -2.7;
        s.velocity.x() = fn * std::sqrt(9.80665 * c.lwl_m);
        const HullLoad l = hull.forces(s);
        const double u = s.velocity.x();
        const double re = u * 0.7 * c.lwl_m / 1.1892e-6;
        const double rf = 0.5 * 1025.0 * u * u * c.wettedArea_m2 * ittc1957Cf(re);
        std::printf("%6.2f %10.6f %12.2f %12.2f %12.2f\n", fn, hull.residuaryResistanceRatio(fn),
                    l.frictionalResistance_n, l.residuaryResistance_n, -l.hydrodynamic.force.x());
        EXPECT_NEAR(l.frictionalResistance_n, rf, 1e-9 * rf);
        EXPECT_NEAR(-l.hydrodynamic.force.x(), l.frictionalResistance_n + l.residuaryResistance_n, 1e-6);
        // The series' resistance hump: Rr/Delta rises steadily up to Fn 0.45.
        EXPECT_GT(hull.residuaryResistanceRatio(fn), previous);
        previous = hull.residuaryResistanceRatio(fn);
    }
    // Side force L = pi q Tc^2 sin(2 beta)/2 to port for a bow-to-port leeway; induced D = L beta/2.
    for (double leewayDeg : {-3.0, 3.0}) {
        RigidBodyState s;
        const double beta = degToRad(leewayDeg), u = 4.6;
        s.orientation = quaternionFromEuler(0.0, 0.0, beta);
        s.velocity.x() = u;
        const HullLoad l = hull.forces(s);
        const double lift = kPi * 0.5 * 1025.0 * u * u * c.draft_m * c.draft_m * 0.5 * std::sin(2.0 * beta);
        std::printf("leeway %+.1f deg: side force %.3f N (exact %.3f), induced %.4f N (exact %.4f)\n",
                    leewayDeg, l.hydrodynamic.force.y(), lift, l.inducedResistance_n, 0.5 * lift * beta);
        EXPECT_NEAR(l.hydrodynamic.force.y(), lift, 1e-9 * std::abs(lift));
        EXPECT_NEAR(l.inducedResistance_n, 0.5 * lift * beta, 1e-9);
        EXPECT_NEAR(l.leeway_rad, beta, 1e-12);
    }
    CanoeBody wide = c;
    wide.bwl_m = 8.0;
    try {
        FastHullModel bad(wide, iaccMass(), iaccRestoring());
        ADD_FAILURE() << "no error for LWL/BWL out of range";
    } catch (const std::invalid_argument& e) {
        std::printf("bad input: %s\n", e.what());
        EXPECT_NE(std::string(e.what()).find("lwl_m / bwl_m"), std::string::npos);
    }
}

TEST(HullCoupling, FlowSolverPathHoldsForcesAndSubIterates) {
    const double period = 2.0 * kPi * std::sqrt(kIaccMass / (1025.0 * 9.80665 * 44.0));
    const double reference = heaveAfter(iaccFastHull(), 1, period / 3200.0, 3200);
    std::printf("heave after one period with hull forces held per step (reference z = %.8f m)\n", reference);
    std::printf("%6s %12s %12s %8s %12s %8s\n", "steps", "dt", "explicit", "order", "2 sub-its", "order");
    double prev1 = 0.0, prev2 = 0.0;
    for (int n = 25; n <= 200; n *= 2) {
        auto held1 = std::make_shared<HeldFlowHull>(iaccFastHull());
        auto held2 = std::make_shared<HeldFlowHull>(iaccFastHull());
        const double e1 = std::abs(heaveAfter(held1, 1, period / n, n) - reference);
        const double e2 = std::abs(heaveAfter(held2, 2, period / n, n) - reference);
        const double o1 = prev1 > 0.0 ? std::log2(prev1 / e1) : 0.0;
        const double o2 = prev2 > 0.0 ? std::log2(prev2 / e2) : 0.0;
        std::printf("%6d %12.5f %12.4e %8.3f %12.4e %8.3f\n", n, period / n, e1, o1, e2, o2);
        EXPECT_EQ(held1->accepts, n);
        EXPECT_EQ(held1->advances, n);
        EXPECT_EQ(held2->advances, 2 * n);
        if (prev1 > 0.0) {
            EXPECT_GT(o1, 0.8);
            EXPECT_GT(o2, 1.8);
        }
        EXPECT_LT(e2, e1);
        prev1 = e1;
        prev2 = e2;
    }
}
