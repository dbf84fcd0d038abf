#pragma once
// A scene whose fields are known in closed form, for the image and file tests:
//   hull: a sphere of radius R at the origin in a uniform stream U along -x (the boat's frame),
//         potential flow Cp = 1 - (9/4) sin^2(angle from the stream axis), in [-1.25, 1];
//   free surface: z = 0 over [-3R, 3R] x [-2R, 2R], h = A sin(2 pi x / lambda) exp(-|y| / R);
//   section: x = -1.5 R behind the sphere, a Lamb-Oseen-like vortex of cross flow.
#include <algorithm>
#include <cmath>

#include "app/results/SceneData.hpp"

namespace sailtank::testscene {

inline constexpr double kRadius = 1.0;
inline constexpr double kWaveAmplitude = 0.05;
inline constexpr double kWaveLength = 1.5;

inline SurfaceMesh sphereHull(int rings = 40, int segments = 72) {
    SurfaceMesh m;
    std::vector<double>& cp = m.pointScalars[kFieldPressureCoefficient];
    for (int i = 0; i <= rings; ++i) {
        const double a = kPi * i / rings;  // angle from the +x axis
        for (int j = 0; j < segments; ++j) {
            const double b = 2.0 * kPi * j / segments;
            m.points.emplace_back(kRadius * std::cos(a), kRadius * std::sin(a) * std::cos(b),
                                  kRadius * std::sin(a) * std::sin(b));
            cp.push_back(1.0 - 2.25 * std::sin(a) * std::sin(a));
        }
    }
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const int j1 = (j + 1) % segments;
            m.quads.push_back({i * segments + j, i * segments + j1, (i + 1) * segments + j1,
                               (i + 1) * segments + j});
        }
    return m;
}

inline SurfaceMesh wavyFreeSurface(int nx = 90, int ny = 60) {
    SurfaceMesh m;
    std::vector<double>& h = m.pointScalars[kFieldWaveHeight];
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            const double x = kRadius * (-3.0 + 6.0 * i / nx);
            const double y = kRadius * (-2.0 + 4.0 * j / ny);
            m.points.emplace_back(x, y, 0.0);
            h.push_back(kWaveAmplitude * std::sin(2.0 * kPi * x / kWaveLength) *
                        std::exp(-std::abs(y) / kRadius));
        }
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int k = j * (nx + 1) + i;
            m.quads.push_back({k, k + 1, k + nx + 2, k + nx + 1});
        }
    return m;
}

inline SurfaceMesh vortexSection(int ny = 21, int nz = 11) {
    SurfaceMesh m;
    std::vector<Vec3>& u = m.pointVectors[kFieldVelocity];
    std::vector<double>& cp = m.pointScalars[kFieldPressureCoefficient];
    const double yc = 0.3, zc = -0.5, core = 0.25, circulation = 0.6;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j) {
            const double y = kRadius * (-1.0 + 2.0 * j / (ny - 1));
            const double z = kRadius * (-1.0 * k / (nz - 1));
            const double dy = y - yc, dz = z - zc, r2 = dy * dy + dz * dz;
            const double swirl = circulation / (2.0 * kPi) * (1.0 - std::exp(-r2 / (core * core))) /
                                 std::max(r2, 1e-12);
            m.points.emplace_back(-1.5 * kRadius, y, z);
            u.emplace_back(-1.0, -swirl * dz, swirl * dy);
            cp.push_back(-(swirl * swirl * r2));
        }
    for (int k = 0; k + 1 < nz; ++k)
        for (int j = 0; j + 1 < ny; ++j) {
            const int p = k * ny + j;
            m.quads.push_back({p, p + 1, p + ny + 1, p + ny});
        }
    return m;
}

inline TankSceneData analyticScene() {
    TankSceneData data;
    data.hull = sphereHull();
    data.freeSurface = wavyFreeSurface();
    data.section = vortexSection();
    return data;
}

}  // namespace sailtank::testscene
