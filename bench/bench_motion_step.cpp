// Cost of the motion solver's steps: the bare rigid-body RK4 step, and one coupled step of the
// sailing yacht (hull, keel, bulb, rudder, two sails, autopilot) with the fast hull model whose
// buoyancy comes from the geometry's Hydrostatics (Wigley hull) at two integration resolutions.
#include <benchmark/benchmark.h>

#include <memory>

#include "solver/motion/SailingYacht.hpp"

using namespace sailtank;

namespace {

void rigidBodyStep(benchmark::State& st) {
    MassProperties m;
    m.inertia_kgm2 = Vec3(1.0, 2.0, 3.0).asDiagonal();
    RigidBodyState s;
    s.angularVelocity = Vec3(0.3, 0.2, 1.0);
    const LoadFunction none = [](const RigidBodyState&) { return Wrench{}; };
    const MotionConstraints free;
    for (auto _ : st) {
        s = step(m, s, free, none, 1e-3);
        benchmark::DoNotOptimize(s);
    }
}
BENCHMARK(rigidBodyStep);

void coupledStep(benchmark::State& st) {
    HydrostaticsOptions opt;
    opt.stations = static_cast<int>(st.range(0));
    opt.girthPoints = static_cast<int>(st.range(1));
    auto restoring = std::make_shared<HullHydrostaticRestoring>(HullSurface::wigley(17.8, 3.56, 0.6, 1.0), opt);
    MassProperties mass;
    mass.centreOfGravity = Vec3(0.0, 0.0, -0.1);
    mass.mass_kg = restoring->hydrostatics().compute(Attitude{}, mass.centreOfGravity).displacement_kg;
    mass.inertia_kgm2 = Vec3(5e4, 3e5, 3e5).asDiagonal();
    CanoeBody hull;  // regression particulars of the same size (the cost does not depend on them)
    hull.lwl_m = 17.8;
    hull.bwl_m = 3.56;
    hull.draft_m = 0.6;
    hull.volume_m3 = 16.9;
    hull.waterplaneArea_m2 = 42.2;
    hull.wettedArea_m2 = 45.0;
    YachtModel model;
    model.mass = mass;
    model.appendages.keel.planform = {3.0, 1.1, 0.9, 0.0, 0.12, "NACA 0012"};
    model.appendages.keel.root = Vec3(0.0, 0.0, -0.6);
    model.appendages.keel.flapChordFraction = 0.25;
    model.appendages.rudder.planform = {1.7, 0.75, 0.45, 0.0, 0.12, "NACA 0012"};
    model.appendages.rudder.root = Vec3(-7.0, 0.0, -0.35);
    model.sails.sails = {{"main", 200.0, Vec3(-2.0, 0.0, 14.6), SailCoefficientTable::imsMainsail()},
                         {"genoa", 110.0, Vec3(3.0, 0.0, 11.5), SailCoefficientTable::imsJib()}};
    model.sails.deckHeight_m = 1.0;
    model.sails.effectiveRigHeight_m = 38.5;
    model.procedure = freeRunningProcedure();
    SailingYacht yacht(model, std::make_shared<FastHullModel>(hull, mass, restoring));
    YachtState s;
    s.body.position = Vec3(0.0, 0.0, -0.1);
    s.body.velocity = Vec3(4.6, 0.0, 0.0);
    s.wind = Wind::fromTrueWindAngle(5.0, degToRad(45.0), 0.0);
    for (auto _ : st) {
        YachtState copy = s;  // the same step each time
        benchmark::DoNotOptimize(yacht.advance(copy, 0.01));
    }
}
BENCHMARK(coupledStep)->Args({41, 81})->Args({201, 241})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
