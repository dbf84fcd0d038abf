#pragma once
// Wall quantities of the eddy-viscosity models, non-dimensional (L, U): the kinematic viscosity
// is 1/Re and the density 1, so the wall shear stress tau_w is kinematic, the friction velocity
// is u_tau = sqrt(tau_w) and the wall unit is y+ = y u_tau Re.
//
// The friction velocity of a wall face is found from the first cell off the wall through
// Spalding's (1961) single formula for the law of the wall. It is the viscous sublayer law
// u+ = y+ below y+ ~ 5 and the log law above y+ ~ 30, so one formula serves a first cell at any
// y+: a grid that resolves the sublayer gets tau_w = U_1 / (Re y_1), a coarser one the log law.
namespace sailtank::turbulence {

// y+ = u+ + exp(-kappa B) [exp(kappa u+) - 1 - kappa u+ - (kappa u+)^2/2 - (kappa u+)^3/6].
struct SpaldingLaw {
    double kappa = 0.41;
    double b = 5.0;

    double yPlus(double uPlus) const;
    double dyPlusDuPlus(double uPlus) const;
    // The inverse u+(y+), by a bracketed Newton iteration (y+ >= 0).
    double uPlus(double yPlus) const;
};

// u_tau = sqrt(|tau_w|) for a kinematic wall shear stress.
double frictionVelocityFromShear(double tauWall);

// u_tau of a wall face from the speed of the first cell relative to the wall, tangential to it,
// at wall distance y_1: the root of U_1 / u_tau = u+(y_1 u_tau Re) of the wall law. Zero when the
// cell is at rest relative to the wall.
double frictionVelocity(double tangentialSpeed, double wallDistance, double reynolds,
                        const SpaldingLaw& law = {});

// y+ = y u_tau Re.
inline double yPlus(double wallDistance, double frictionVelocity, double reynolds) {
    return wallDistance * frictionVelocity * reynolds;
}

// Van Driest's damping factor 1 - exp(-y+/A+) of the mixing length near a wall.
double vanDriestDamping(double yPlus, double aPlus);

}  // namespace sailtank::turbulence
