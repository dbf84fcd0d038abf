#pragma once
// Michell's thin-ship wave resistance (Michell 1898; in the form of Tuck 1989), deep water:
//   R_w = 4 rho g^2 / (pi U^2) * Int_1^inf |A(lambda)|^2 lambda^2 / sqrt(lambda^2 - 1) dlambda,
//   A(lambda) = Int Int f_x(x, z) exp(k0 lambda^2 z + i k0 lambda x) dx dz,   k0 = g / U^2,
// over the centre plane, y = +/- f(x, z) the hull's half-breadth. The reference the towing tank's
// pressure resistance is compared with (validation of the free-surface solver).
// f must vanish at the bow and stern ends (no transom): then A = -i k0 lambda Int Int f e^(...).
#include <functional>

namespace sailtank {

struct ThinShip {
    std::function<double(double x, double z)> halfBreadth;  // f(x, z) >= 0 [m]
    double xAft = 0.0;    // [m]
    double xFore = 1.0;   // [m]
    double draft = 0.1;   // f is integrated over -draft <= z <= 0 [m]
};

struct MichellOptions {
    int xPanels = 96;     // Gauss-Legendre panels along the hull (8 points each)
    int zPanels = 6;      // and down the draft
    int lambdaPanels = 48;
    double lambdaMax = 60.0;  // upper end of the wave-angle integral (lambda = sec of the angle)
    double gravity = 9.80665;
};

// Wave resistance [N] at speed U [m/s] for water density rho [kg/m^3].
double michellWaveResistance(const ThinShip& hull, double speed_mps, double rho,
                             const MichellOptions& options = {});

// The same for the Wigley hull f = (B/2)(1 - (2x/L)^2)(1 - (z/T)^2), with the x and z integrals in
// closed form: an independent check of the quadrature above.
double michellWaveResistanceWigley(double length, double beam, double draft, double speed_mps,
                                   double rho, const MichellOptions& options = {});

}  // namespace sailtank
