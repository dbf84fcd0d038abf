#include "app/results/BoatScene.hpp"

#include <cmath>
#include <stdexcept>

#include "app/SessionHull.hpp"

namespace sailtank {

SurfaceMesh hullSurfaceMesh(const PlacedHull& placed, int stations, int girth) {
    if (stations < 2 || girth < 3)
        throw std::invalid_argument("hull mesh: expected >= 2 stations and >= 3 girth points");
    const HullSurface& hull = *placed.hull;
    SurfaceMesh mesh;
    mesh.points.reserve(static_cast<std::size_t>(stations * girth));
    for (int i = 0; i < stations; ++i) {
        const double xs = hull.xsMin() + (hull.xsMax() - hull.xsMin()) * i / (stations - 1);
        for (int j = 0; j < girth; ++j) {
            const double theta =
                kThetaDeckStart + (kThetaDeckEnd - kThetaDeckStart) * j / girth;  // periodic
            mesh.points.push_back(placed.point(xs, theta));
        }
    }
    for (int i = 0; i + 1 < stations; ++i)
        for (int j = 0; j < girth; ++j) {
            const int j1 = (j + 1) % girth;
            mesh.quads.push_back(
                {i * girth + j, (i + 1) * girth + j, (i + 1) * girth + j1, i * girth + j1});
        }
    return mesh;
}

SurfaceMesh flatFreeSurfaceMesh(double xMin, double xMax, double yMin, double yMax, int nx, int ny) {
    if (nx < 1 || ny < 1 || !(xMax > xMin) || !(yMax > yMin))
        throw std::invalid_argument("free-surface mesh: expected a non-empty rectangle");
    SurfaceMesh mesh;
    std::vector<double>& h = mesh.pointScalars[kFieldWaveHeight];
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            mesh.points.emplace_back(xMin + (xMax - xMin) * i / nx, yMin + (yMax - yMin) * j / ny,
                                     0.0);
            h.push_back(0.0);
        }
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int k = j * (nx + 1) + i;
            mesh.quads.push_back({k, k + 1, k + nx + 2, k + nx + 1});
        }
    return mesh;
}

namespace {

// Appends `part` to `mesh` (points and cells; neither carries fields).
void append(SurfaceMesh& mesh, const SurfaceMesh& part) {
    const int base = static_cast<int>(mesh.points.size());
    mesh.points.insert(mesh.points.end(), part.points.begin(), part.points.end());
    for (const auto& t : part.triangles) mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    for (const auto& q : part.quads)
        mesh.quads.push_back({q[0] + base, q[1] + base, q[2] + base, q[3] + base});
}

SurfaceMesh placedMesh(const SurfaceMesh& hullFixed, const Attitude& attitude) {
    SurfaceMesh out = hullFixed;
    for (Vec3& p : out.points) p = attitude.toGround(p);
    return out;
}

}  // namespace

SurfaceMesh foilPlanformMesh(const FoilSpec& foil, double deflection_rad) {
    // The surface's own frame, as LiftingSurface's: span axis down, chord aft, raked about Y.
    const Eigen::AngleAxisd rake(degToRad(foil.rake_deg), Vec3::UnitY());
    const Vec3 span = rake * Vec3(0.0, 0.0, -1.0);
    const Vec3 aft = rake * Vec3(-1.0, 0.0, 0.0);
    const Vec3 rootQuarter = foil.position_m;
    const Vec3 tipQuarter = rootQuarter + foil.span_m * span +
                            foil.span_m * std::tan(degToRad(foil.sweep_deg)) * aft;
    // Deflection turns the planform about the span axis through the root quarter chord.
    const Eigen::AngleAxisd turn(deflection_rad, span);
    auto at = [&](const Vec3& quarter, double chord, double fraction) {
        return Vec3(rootQuarter + turn * (quarter - rootQuarter + (fraction - 0.25) * chord * aft));
    };
    SurfaceMesh mesh;
    mesh.points = {at(rootQuarter, foil.root_chord_m, 0.0), at(rootQuarter, foil.root_chord_m, 1.0),
                   at(tipQuarter, foil.tip_chord_m, 1.0), at(tipQuarter, foil.tip_chord_m, 0.0)};
    mesh.quads = {{0, 1, 2, 3}};
    return mesh;
}

SurfaceMesh bulbMesh(const BulbSpec& bulb, int stations, int girth) {
    if (stations < 2 || girth < 3)
        throw std::invalid_argument("bulb mesh: expected >= 2 stations and >= 3 girth points");
    SurfaceMesh mesh;
    const double a = 0.5 * bulb.length_m, r = 0.5 * bulb.diameter_m;
    // Stations spaced evenly in the polar angle, so that the rounded ends are resolved; the
    // two ends are single points.
    for (int i = 0; i <= stations; ++i) {
        const double eta = kPi * i / stations;
        const double x = a * std::cos(eta), radius = r * std::sin(eta);
        const int ring = (i == 0 || i == stations) ? 1 : girth;
        for (int j = 0; j < ring; ++j) {
            const double phi = 2.0 * kPi * j / girth;
            mesh.points.push_back(bulb.position_m +
                                  Vec3(x, radius * std::cos(phi), radius * std::sin(phi)));
        }
    }
    const int nose = 0, tail = 1 + (stations - 1) * girth;
    auto ringPoint = [girth](int i, int j) { return 1 + (i - 1) * girth + (j % girth); };
    // Counter-clockwise seen from outside: from the nose (+x) aft, then round in phi.
    for (int j = 0; j < girth; ++j) {
        mesh.triangles.push_back({nose, ringPoint(1, j), ringPoint(1, j + 1)});
        mesh.triangles.push_back({tail, ringPoint(stations - 1, j + 1), ringPoint(stations - 1, j)});
        for (int i = 1; i + 1 < stations; ++i)
            mesh.quads.push_back(
                {ringPoint(i, j), ringPoint(i + 1, j), ringPoint(i + 1, j + 1), ringPoint(i, j + 1)});
    }
    return mesh;
}

SurfaceMesh sailPlanMesh(const SailPlanSpec& sails) {
    SurfaceMesh mesh;
    const double reef = sails.reef;
    // Main: luff on the mast from the boom (0.1 H) to the head (H), foot along the boom; its
    // centroid is a third of the luff above the boom and a third of the foot aft of the mast.
    const double mastHeight = reef * sails.main.ce_height_m / 0.4;
    const double boom = 0.1 * mastHeight, luff = 0.9 * mastHeight;
    const double mainFoot = 2.0 * reef * reef * sails.main.area_m2 / luff;
    const double mastX = sails.main.ce_x_m + mainFoot / 3.0;
    mesh.points = {Vec3(mastX, 0.0, boom), Vec3(mastX, 0.0, mastHeight),
                   Vec3(mastX - mainFoot, 0.0, boom)};
    mesh.triangles = {{0, 2, 1}};
    if (sails.jib) {
        // Jib: head on the mast at three times the centre-of-effort height, tack and clew on
        // deck (z = 0) where the centroid and the area put them.
        const double head = 3.0 * reef * sails.jib->ce_height_m;
        const double foot = 2.0 * reef * reef * sails.jib->area_m2 / head;
        const double tackPlusClew = 3.0 * sails.jib->ce_x_m - mastX;
        const double tack = 0.5 * (tackPlusClew + foot), clew = 0.5 * (tackPlusClew - foot);
        mesh.points.insert(mesh.points.end(),
                           {Vec3(tack, 0.0, 0.0), Vec3(mastX, 0.0, head), Vec3(clew, 0.0, 0.0)});
        mesh.triangles.push_back({3, 5, 4});
    }
    return mesh;
}

SessionBoat::SessionBoat(const Session& session, const std::filesystem::path& sessionFile)
    : session_(session) {
    const HullSurface hull = sessionHullSurface(session, sessionFile);
    hull_ = hullSurfaceMesh(PlacedHull{&hull, Attitude{}});
    length_ = hull.xsMax() - hull.xsMin();
    xMid_ = 0.5 * (hull.xsMax() + hull.xsMin());
    if (session.sails) sails_ = sailPlanMesh(*session.sails);
    pose_.attitude = toAttitude(session.hull.attitude);
    if (session.appendages.rudder)
        pose_.rudder_rad = degToRad(session.appendages.rudder->deflection_deg);
    if (session.appendages.trim_tab)
        pose_.trimTab_rad = degToRad(session.appendages.trim_tab->deflection_deg);
}

RigMeshes SessionBoat::rig(const BoatPose& pose) const {
    const AppendageSpec& a = session_.appendages;
    SurfaceMesh appendages;
    if (a.keel) append(appendages, foilPlanformMesh(*a.keel, 0.0));
    if (a.bulb) append(appendages, bulbMesh(*a.bulb));
    if (a.rudder) append(appendages, foilPlanformMesh(*a.rudder, pose.rudder_rad));
    if (a.trim_tab) append(appendages, foilPlanformMesh(*a.trim_tab, pose.trimTab_rad));
    RigMeshes rig;
    if (!appendages.empty()) rig.appendages = placedMesh(appendages, pose.attitude);
    if (sails_) rig.sails = placedMesh(*sails_, pose.attitude);
    return rig;
}

TankSceneData SessionBoat::place(const BoatPose& pose) const {
    TankSceneData data;
    data.hull = placedMesh(hull_, pose.attitude);
    data.freeSurface = flatFreeSurfaceMesh(xMid_ - 1.5 * length_, xMid_ + 1.5 * length_,
                                           -0.75 * length_, 0.75 * length_, 60, 30);
    return data;
}

BoatPose historyPose(const HistoryRow& row, const Vec3& cg_m) {
    BoatPose pose;
    pose.attitude.heel_rad = row.euler_rad.x();
    pose.attitude.trim_rad = row.euler_rad.y();
    pose.attitude.heading_rad = row.euler_rad.z();
    pose.attitude.origin = row.position - pose.attitude.rotation() * cg_m;
    pose.rudder_rad = row.rudder_rad;
    pose.trimTab_rad = row.trimTab_rad;
    return pose;
}

BoatPose tankPose(BoatPose pose) {
    pose.attitude.origin.x() = 0.0;
    pose.attitude.origin.y() = 0.0;
    return pose;
}

TankSceneData sceneInTank(TankSceneData scene, const BoatPose& pose) {
    const Vec3 shift = tankPose(pose).attitude.origin - pose.attitude.origin;
    for (std::optional<SurfaceMesh>* mesh : {&scene.hull, &scene.freeSurface, &scene.section})
        if (*mesh)
            for (Vec3& p : (*mesh)->points) p += shift;
    return scene;
}

TankSceneData sessionSceneData(const Session& session, const std::filesystem::path& sessionFile) {
    const SessionBoat boat(session, sessionFile);
    return boat.place(boat.sessionPose());
}

}  // namespace sailtank
