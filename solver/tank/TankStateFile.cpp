#include "solver/tank/TankStateFile.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace sailtank {

namespace {

constexpr char kMagic[16] = "SAILTANK-TANK-1";

class Writer {
public:
    explicit Writer(std::ofstream& out) : out_(out) {}
    void raw(const void* p, std::size_t n) { out_.write(static_cast<const char*>(p), std::streamsize(n)); }
    void i64(std::int64_t v) { raw(&v, sizeof v); }
    void f64(double v) { raw(&v, sizeof v); }
    void vec(const Vec3& v) { raw(v.data(), 3 * sizeof(double)); }
    void doubles(const std::vector<double>& v) {
        i64(std::int64_t(v.size()));
        raw(v.data(), v.size() * sizeof(double));
    }
    void vectors(const std::vector<Vec3>& v) {
        i64(std::int64_t(v.size()));
        for (const Vec3& x : v) vec(x);
    }

private:
    std::ofstream& out_;
};

class Reader {
public:
    Reader(std::ifstream& in, std::string file) : in_(in), file_(std::move(file)) {}
    void raw(void* p, std::size_t n) {
        in_.read(static_cast<char*>(p), std::streamsize(n));
        if (!in_) fail("truncated");
    }
    std::int64_t i64() {
        std::int64_t v;
        raw(&v, sizeof v);
        return v;
    }
    std::size_t count(std::size_t limit) {
        const std::int64_t n = i64();
        if (n < 0 || std::size_t(n) > limit) fail("an array length of " + std::to_string(n) + " is impossible");
        return std::size_t(n);
    }
    double f64() {
        double v;
        raw(&v, sizeof v);
        return v;
    }
    Vec3 vec() {
        Vec3 v;
        raw(v.data(), 3 * sizeof(double));
        return v;
    }
    std::vector<double> doubles() {
        std::vector<double> v(count(kLimit));
        raw(v.data(), v.size() * sizeof(double));
        return v;
    }
    std::vector<Vec3> vectors() {
        std::vector<Vec3> v(count(kLimit));
        for (Vec3& x : v) x = vec();
        return v;
    }
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error(file_ + ": not a readable tank state: " + what);
    }

private:
    static constexpr std::size_t kLimit = std::size_t(1) << 31;
    std::ifstream& in_;
    std::string file_;
};

void writeSheet(Writer& w, const FreeSurfaceSheet& s) {
    w.i64(s.na);
    w.i64(s.nb);
    w.doubles(s.x);
    w.doubles(s.y);
    w.doubles(s.h);
}

FreeSurfaceSheet readSheet(Reader& r) {
    FreeSurfaceSheet s;
    s.na = int(r.count(1 << 20));
    s.nb = int(r.count(1 << 20));
    s.x = r.doubles();
    s.y = r.doubles();
    s.h = r.doubles();
    const std::size_t n = std::size_t(s.na + 1) * (s.nb + 1);
    if (s.x.size() != n || s.y.size() != n || s.h.size() != n) r.fail("a free-surface sheet of inconsistent size");
    return s;
}

}  // namespace

void writeTankState(const std::filesystem::path& path, const TankState& s) {
    const std::filesystem::path tmp = path.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error("cannot write " + tmp.string());
        Writer w(out);
        w.raw(kMagic, sizeof kMagic);
        const FlowState& f = s.flow;
        w.i64(f.grid.ni());
        w.i64(f.grid.nj());
        w.i64(f.grid.nk());
        w.vec(s.attitude.origin);
        w.f64(s.attitude.heel_rad);
        w.f64(s.attitude.trim_rad);
        w.f64(s.attitude.heading_rad);
        writeSheet(w, s.starboard);
        writeSheet(w, s.port);
        w.vectors(f.grid.nodes());
        w.vectors(f.velocity);
        w.doubles(f.pressure);
        for (int d = 0; d < 3; ++d) w.doubles(f.faceFlux[d]);
        for (int d = 0; d < 3; ++d) w.doubles(f.gridFlux[d]);
        w.doubles(f.eddyViscosity);
        w.i64(std::int64_t(f.bodies.size()));
        for (const RigidBodyMotion& b : f.bodies) {
            w.vec(b.centreOfGravity);
            w.vec(b.velocity);
            w.vec(b.angularVelocity);
            w.vec(b.acceleration);
            w.vec(b.angularAcceleration);
        }
        w.i64(std::int64_t(f.patchPressure.size()));
        for (const auto& p : f.patchPressure) w.doubles(p);
        w.vectors(f.previousIncrement);
        w.f64(f.previousTimeStep);
        w.f64(f.time);
        w.i64(f.step);
        w.f64(s.time);
        w.i64(s.step);
        w.i64(std::int64_t(s.resistanceWindow.size()));
        for (const auto& e : s.resistanceWindow) {
            w.f64(e[0]);
            w.f64(e[1]);
        }
        out.flush();
        if (!out) throw std::runtime_error("cannot write " + tmp.string());
    }
    std::filesystem::rename(tmp, path);
}

TankState readTankState(const std::filesystem::path& path, int ni, int nj, int nk) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path.string() + ": cannot open the tank state");
    Reader r(in, path.string());
    char magic[sizeof kMagic];
    r.raw(magic, sizeof magic);
    if (std::memcmp(magic, kMagic, sizeof kMagic) != 0) r.fail("no SAILTANK-TANK-1 header");
    const std::int64_t fi = r.i64(), fj = r.i64(), fk = r.i64();
    if (fi != ni || fj != nj || fk != nk)
        throw std::runtime_error(path.string() + ": the tank state is on a " + std::to_string(fi) + " x " +
                                 std::to_string(fj) + " x " + std::to_string(fk) + " grid, the session's is " +
                                 std::to_string(ni) + " x " + std::to_string(nj) + " x " + std::to_string(nk));
    TankState s;
    s.attitude.origin = r.vec();
    s.attitude.heel_rad = r.f64();
    s.attitude.trim_rad = r.f64();
    s.attitude.heading_rad = r.f64();
    s.starboard = readSheet(r);
    s.port = readSheet(r);
    FlowState& f = s.flow;
    f.grid = StructuredGrid(ni, nj, nk);
    std::vector<Vec3> nodes = r.vectors();
    if (nodes.size() != f.grid.nodes().size()) r.fail("a node count that does not match the grid");
    f.grid.nodes() = std::move(nodes);
    f.grid.computeMetrics();
    const std::size_t cells = f.grid.cellCount();
    f.velocity = r.vectors();
    f.pressure = r.doubles();
    for (int d = 0; d < 3; ++d) f.faceFlux[d] = r.doubles();
    for (int d = 0; d < 3; ++d) f.gridFlux[d] = r.doubles();
    f.eddyViscosity = r.doubles();
    if (f.velocity.size() != cells || f.pressure.size() != cells || f.eddyViscosity.size() != cells)
        r.fail("cell fields that do not match the grid");
    for (int d = 0; d < 3; ++d)
        if (f.faceFlux[d].size() != f.grid.faceCount(d) ||
            (!f.gridFlux[d].empty() && f.gridFlux[d].size() != f.grid.faceCount(d)))
            r.fail("face fields that do not match the grid");
    f.bodies.resize(r.count(64));
    for (RigidBodyMotion& b : f.bodies) {
        b.centreOfGravity = r.vec();
        b.velocity = r.vec();
        b.angularVelocity = r.vec();
        b.acceleration = r.vec();
        b.angularAcceleration = r.vec();
    }
    f.patchPressure.resize(r.count(64));
    for (auto& p : f.patchPressure) p = r.doubles();
    f.previousIncrement = r.vectors();
    f.previousTimeStep = r.f64();
    f.time = r.f64();
    f.step = r.i64();
    s.time = r.f64();
    s.step = r.i64();
    s.resistanceWindow.resize(r.count(std::size_t(1) << 26));
    for (auto& e : s.resistanceWindow) e = {r.f64(), r.f64()};
    return s;
}

}  // namespace sailtank
