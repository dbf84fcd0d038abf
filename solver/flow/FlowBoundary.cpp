#include "solver/flow/FlowBoundary.hpp"

#include <stdexcept>
#include <string>

namespace sailtank {

const RigidBodyMotion* NoSlipWall::motion(const BoundaryFace& face) const {
    if (body_ < 0) return nullptr;
    if (!face.bodies || body_ >= int(face.bodies->size()))
        throw std::out_of_range("NoSlipWall: body " + std::to_string(body_) +
                                " is not in FlowState::bodies");
    return &(*face.bodies)[std::size_t(body_)];
}

VelocityGhost NoSlipWall::velocityGhost(const BoundaryFace& face) const {
    const RigidBodyMotion* m = motion(face);
    const Vec3 vb = m ? m->velocityAt(face.centre) : Vec3::Zero();
    return {-Mat3::Identity(), 2.0 * vb};  // Eq. 5: u_dummy = 2 v_b - u_1
}

PressureGhost NoSlipWall::pressureGhost(const BoundaryFace& face, double normalDistance) const {
    const RigidBodyMotion* m = motion(face);
    if (!m) return {1.0, 0.0};
    // Eq. 8 with n_b = -n_out: dP/dn_out = -n_out . dv_b/dt.
    const double dPdn = -face.normal.dot(m->accelerationAt(face.centre));
    return {1.0, dPdn * normalDistance};
}

double NoSlipWall::prescribedFlux(const BoundaryFace& face) const {
    const RigidBodyMotion* m = motion(face);
    return m ? m->velocityAt(face.centre).dot(face.area) : 0.0;
}

Inflow::Inflow(const Vec3& velocity)
    : profile_([velocity](const Vec3&, double) { return velocity; }) {}

VelocityGhost Inflow::velocityGhost(const BoundaryFace& face) const {
    return {-Mat3::Identity(), 2.0 * profile_(face.centre, face.time)};
}

double Inflow::prescribedFlux(const BoundaryFace& face) const {
    return profile_(face.centre, face.time).dot(face.area);
}

VelocityGhost SlipWall::velocityGhost(const BoundaryFace& face) const {
    const Vec3& n = face.normal;
    return {Mat3::Identity() - 2.0 * n * n.transpose(), Vec3::Zero()};
}

}  // namespace sailtank
