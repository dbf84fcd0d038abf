#include "app/SessionRestart.hpp"

#include <string>

#include "app/SessionError.hpp"

namespace sailtank {
namespace {

using Json = nlohmann::ordered_json;

template <int N>
Json array(const Eigen::Matrix<double, N, 1>& v) {
    Json j = Json::array();
    for (int i = 0; i < N; ++i) j.push_back(v(i));
    return j;
}

// Reads fields of one object, naming the JSON pointer of what is missing or malformed.
class StateReader {
public:
    StateReader(const Json& j, std::string pointer, const std::filesystem::path& file)
        : j_(j), pointer_(std::move(pointer)), file_(file) {
        if (!j_.is_object()) fail("", "an object");
    }
    const Json& at(const std::string& key) const {
        if (!j_.contains(key)) fail("/" + key, "a value (the restart state is incomplete)");
        return j_.at(key);
    }
    double number(const std::string& key) const {
        const Json& v = at(key);
        if (!v.is_number()) fail("/" + key, "a number");
        return v.get<double>();
    }
    long integer(const std::string& key) const {
        const Json& v = at(key);
        if (!v.is_number_integer()) fail("/" + key, "an integer");
        return v.get<long>();
    }
    bool boolean(const std::string& key) const {
        const Json& v = at(key);
        if (!v.is_boolean()) fail("/" + key, "true or false");
        return v.get<bool>();
    }
    template <int N>
    Eigen::Matrix<double, N, 1> vector(const std::string& key) const {
        const Json& v = at(key);
        if (!v.is_array() || v.size() != N)
            fail("/" + key, "an array of " + std::to_string(N) + " numbers");
        Eigen::Matrix<double, N, 1> out;
        for (int i = 0; i < N; ++i) {
            if (!v[i].is_number()) fail("/" + key + "/" + std::to_string(i), "a number");
            out(i) = v[i].get<double>();
        }
        return out;
    }
    StateReader object(const std::string& key) const {
        return StateReader(at(key), pointer_ + "/" + key, file_);
    }
    [[noreturn]] void fail(const std::string& where, const std::string& expected) const {
        throw SessionError(file_.string(), pointer_ + where, expected);
    }

private:
    const Json& j_;
    std::string pointer_;
    const std::filesystem::path& file_;
};

}  // namespace

Json restartSection(const YachtState& s, double timeStep_s) {
    const RigidBodyState& b = s.body;
    Json body;
    body["time_s"] = b.time_s;
    body["position_m"] = array<3>(b.position);
    body["orientation_wxyz"] = array<4>(Eigen::Vector4d(b.orientation.w(), b.orientation.x(),
                                                        b.orientation.y(), b.orientation.z()));
    body["velocity_mps"] = array<3>(b.velocity);
    body["angular_velocity_radps"] = array<3>(b.angularVelocity);
    Json pilot;
    pilot["engaged"] = s.autopilot.engaged;
    pilot["gp_per_s"] = s.autopilot.gains.proportional_per_s;
    pilot["gd"] = s.autopilot.gains.derivative;
    pilot["target_heading_rad"] = s.autopilot.targetHeading_rad;
    pilot["commanded_rudder_rad"] = s.autopilot.commandedRudder_rad;
    Json wind;
    wind["true_speed_mps"] = s.wind.trueSpeed_mps;
    wind["from_direction_rad"] = s.wind.fromDirection_rad;
    wind["reference_height_m"] = s.wind.referenceHeight_m;
    wind["gradient_exponent"] = s.wind.gradientExponent;
    Json procedure;
    procedure["phase"] = s.procedure.phase;
    procedure["anchor_q0"] = array<6>(s.procedure.anchor.q0);
    procedure["anchor_qdot0"] = array<6>(s.procedure.anchor.qdot0);
    procedure["anchor_t0_s"] = s.procedure.anchor.t0;
    Json state;
    state["body"] = body;
    state["rudder_rad"] = s.rudder_rad;
    state["trim_tab_rad"] = s.trimTab_rad;
    state["autopilot"] = pilot;
    state["wind"] = wind;
    state["procedure"] = procedure;
    state["step_count"] = s.stepCount;
    Json restart;
    restart["yacht_state"] = state;
    restart["time_step_s"] = timeStep_s;
    return restart;
}

YachtState yachtStateFromRestart(const Json& restart, const std::filesystem::path& file) {
    const StateReader r = StateReader(restart, "/restart", file).object("yacht_state");
    YachtState s;
    const StateReader body = r.object("body");
    s.body.time_s = body.number("time_s");
    s.body.position = body.vector<3>("position_m");
    const Eigen::Vector4d q = body.vector<4>("orientation_wxyz");
    s.body.orientation = Eigen::Quaterniond(q(0), q(1), q(2), q(3));
    if (std::abs(s.body.orientation.norm() - 1.0) > 1e-9)
        body.fail("/orientation_wxyz", "a unit quaternion");
    s.body.velocity = body.vector<3>("velocity_mps");
    s.body.angularVelocity = body.vector<3>("angular_velocity_radps");
    s.rudder_rad = r.number("rudder_rad");
    s.trimTab_rad = r.number("trim_tab_rad");
    const StateReader pilot = r.object("autopilot");
    s.autopilot.engaged = pilot.boolean("engaged");
    s.autopilot.gains.proportional_per_s = pilot.number("gp_per_s");
    s.autopilot.gains.derivative = pilot.number("gd");
    s.autopilot.targetHeading_rad = pilot.number("target_heading_rad");
    s.autopilot.commandedRudder_rad = pilot.number("commanded_rudder_rad");
    const StateReader wind = r.object("wind");
    s.wind.trueSpeed_mps = wind.number("true_speed_mps");
    s.wind.fromDirection_rad = wind.number("from_direction_rad");
    s.wind.referenceHeight_m = wind.number("reference_height_m");
    s.wind.gradientExponent = wind.number("gradient_exponent");
    const StateReader procedure = r.object("procedure");
    s.procedure.phase = static_cast<int>(procedure.integer("phase"));
    s.procedure.anchor.q0 = procedure.vector<6>("anchor_q0");
    s.procedure.anchor.qdot0 = procedure.vector<6>("anchor_qdot0");
    s.procedure.anchor.t0 = procedure.number("anchor_t0_s");
    s.stepCount = r.integer("step_count");
    return s;
}

double restartTimeStep(const Json& restart, const std::filesystem::path& file) {
    const double dt = StateReader(restart, "/restart", file).number("time_step_s");
    if (!(dt > 0.0)) throw SessionError(file.string(), "/restart/time_step_s", "a step above 0 s");
    return dt;
}

}  // namespace sailtank
