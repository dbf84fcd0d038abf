#include "app/SessionJson.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <sstream>

#include <Eigen/Cholesky>

#include "app/SessionError.hpp"

namespace sailtank {
namespace {

using Json = nlohmann::ordered_json;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- validation vocabulary -------------------------------------------------------------------

std::string describeValue(const Json& v) {
    std::string text = v.dump(-1, ' ', false, Json::error_handler_t::replace);
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return std::string(v.type_name()) + " " + text;
}

std::string formatNumber(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

// An allowed interval of a number, with its unit for the message.
struct Range {
    double lo = -kInf;
    double hi = kInf;
    bool loOpen = false;
    bool hiOpen = false;
    std::string unit;

    bool contains(double x) const {
        if (!std::isfinite(x)) return false;
        if (loOpen ? x <= lo : x < lo) return false;
        if (hiOpen ? x >= hi : x > hi) return false;
        return true;
    }
    std::string describe(const char* what = "a number") const {
        std::string s = what;
        const bool hasLo = lo > -kInf, hasHi = hi < kInf;
        if (hasLo && hasHi) {
            s += std::string(" in ") + (loOpen ? "(" : "[") + formatNumber(lo) + ", " +
                 formatNumber(hi) + (hiOpen ? ")" : "]");
        } else if (hasLo) {
            s += std::string(loOpen ? " > " : " >= ") + formatNumber(lo);
        } else if (hasHi) {
            s += std::string(hiOpen ? " < " : " <= ") + formatNumber(hi);
        }
        if (!unit.empty()) s += " [" + unit + "]";
        return s;
    }
};

Range anyNumber(std::string unit) {
    return Range{-kInf, kInf, false, false, std::move(unit)};
}
Range positive(std::string unit, double hi = kInf) {
    return Range{0.0, hi, true, false, std::move(unit)};
}
Range nonNegative(std::string unit, double hi = kInf) {
    return Range{0.0, hi, false, false, std::move(unit)};
}
Range closed(double lo, double hi, std::string unit) {
    return Range{lo, hi, false, false, std::move(unit)};
}

// The names of an enumeration in the file, shared by reading and writing.
template <class E>
using NameTable = std::vector<std::pair<std::string, E>>;

template <class E>
const std::string& nameOf(E value, const NameTable<E>& table) {
    for (const auto& [name, v] : table)
        if (v == value) return name;
    return table.front().first;  // unreachable for a complete table
}

template <class E>
std::string listNames(const NameTable<E>& table) {
    std::string s;
    for (const auto& [name, v] : table) s += (s.empty() ? "" : " | ") + name;
    return s;
}

// The file being read: where errors and warnings go.
class ReadContext {
public:
    ReadContext(std::filesystem::path file, std::vector<std::string>& warnings)
        : file_(std::move(file)), warnings_(warnings) {}
    [[noreturn]] void fail(const std::string& pointer, const std::string& expected) const {
        throw SessionError(file_.string(), pointer, expected);
    }
    void warn(const std::string& pointer, const std::string& message) {
        warnings_.push_back(file_.string() + ": warning: " + pointer + ": " + message);
    }
    const std::filesystem::path& file() const { return file_; }

private:
    std::filesystem::path file_;
    std::vector<std::string>& warnings_;
};

double toNumber(const Json& v, const std::string& pointer, const Range& range, ReadContext& ctx) {
    if (!v.is_number())
        ctx.fail(pointer, "expected " + range.describe() + ", got " + describeValue(v));
    const double x = v.get<double>();
    if (!range.contains(x))
        ctx.fail(pointer, "expected " + range.describe() + ", got " + formatNumber(x));
    return x;
}

std::string integerRange(int lo, int hi) {
    return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

int toInteger(const Json& v, const std::string& pointer, int lo, int hi, ReadContext& ctx) {
    const std::string expected = integerRange(lo, hi);
    if (!v.is_number_integer())
        ctx.fail(pointer, "expected " + expected + ", got " + describeValue(v));
    const auto n = v.get<long long>();
    if (n < lo || n > hi) ctx.fail(pointer, "expected " + expected + ", got " + std::to_string(n));
    return static_cast<int>(n);
}

// One JSON object being read: typed access by key with the field's pointer in every error, and
// the keys never asked for reported as unknown by finish().
class ObjectReader {
public:
    ObjectReader(const Json& value, std::string pointer, ReadContext& ctx)
        : value_(value), pointer_(std::move(pointer)), ctx_(ctx) {
        if (!value_.is_object())
            ctx_.fail(pointerOrRoot(), "expected an object, got " + describeValue(value_));
    }

    const std::string& pointer() const { return pointer_; }
    std::string at(const std::string& key) const { return pointer_ + "/" + jsonPointerToken(key); }
    ReadContext& context() { return ctx_; }
    bool has(const std::string& key) const { return value_.contains(key); }
    [[noreturn]] void fail(const std::string& key, const std::string& expected) const {
        ctx_.fail(at(key), expected);
    }

    const Json& field(const std::string& key) {
        used_.insert(key);
        return value_.at(key);
    }
    const Json& required(const std::string& key, const std::string& expected) {
        if (!has(key)) fail(key, "missing; expected " + expected);
        return field(key);
    }
    // A key this reader knows but deliberately does not use here.
    void ignore(const std::string& key, const std::string& why) {
        if (!has(key)) return;
        used_.insert(key);
        ctx_.warn(at(key), "ignored: " + why);
    }

    double number(const std::string& key, const Range& range) {
        return toNumber(required(key, range.describe()), at(key), range, ctx_);
    }
    double number(const std::string& key, double fallback, const Range& range) {
        return has(key) ? toNumber(field(key), at(key), range, ctx_) : fallback;
    }
    std::optional<double> optionalNumber(const std::string& key, const Range& range) {
        if (!has(key)) return std::nullopt;
        return toNumber(field(key), at(key), range, ctx_);
    }
    int integer(const std::string& key, int fallback, int lo, int hi) {
        return has(key) ? toInteger(field(key), at(key), lo, hi, ctx_) : fallback;
    }
    int integer(const std::string& key, int lo, int hi) {
        return toInteger(required(key, integerRange(lo, hi)), at(key), lo, hi, ctx_);
    }
    std::string text(const std::string& key, const std::string& fallback, bool allowEmpty) {
        if (!has(key)) return fallback;
        const Json& v = field(key);
        const char* expected = allowEmpty ? "expected a string" : "expected a non-empty string";
        if (!v.is_string()) fail(key, std::string(expected) + ", got " + describeValue(v));
        std::string s = v.get<std::string>();
        if (s.empty() && !allowEmpty) fail(key, std::string(expected) + ", got \"\"");
        return s;
    }
    template <class E>
    E choice(const std::string& key, const NameTable<E>& names, std::optional<E> fallback) {
        const std::string expected = "one of " + listNames(names);
        if (!has(key)) {
            if (fallback) return *fallback;
            fail(key, "missing; expected " + expected);
        }
        const Json& v = field(key);
        if (v.is_string())
            for (const auto& [name, e] : names)
                if (v.get<std::string>() == name) return e;
        fail(key, "expected " + expected + ", got " + describeValue(v));
    }
    std::vector<double> numbers(const std::string& key, const Range& range, std::size_t minCount) {
        const std::string expected =
            "an array of at least " + std::to_string(minCount) + " numbers [" + range.unit + "]";
        const Json& v = required(key, expected);
        if (!v.is_array() || v.size() < minCount)
            fail(key, "expected " + expected + ", got " + describeValue(v));
        std::vector<double> out;
        for (std::size_t i = 0; i < v.size(); ++i)
            out.push_back(toNumber(v[i], at(key) + "/" + std::to_string(i), range, ctx_));
        return out;
    }
    Vec3 vector3(const std::string& key, const Range& range) {
        const std::string expected = "an array of 3 numbers [x, y, z] [" + range.unit + "]";
        const Json& v = required(key, expected);
        return toVector3(v, at(key), range, expected);
    }
    std::optional<Vec3> optionalVector3(const std::string& key, const Range& range) {
        if (!has(key)) return std::nullopt;
        const std::string expected = "an array of 3 numbers [" + range.unit + "]";
        return toVector3(field(key), at(key), range, expected);
    }
    ObjectReader object(const std::string& key, const std::string& contents) {
        if (!has(key)) fail(key, "missing section; expected an object with " + contents);
        return ObjectReader(field(key), at(key), ctx_);
    }
    std::optional<ObjectReader> optionalObject(const std::string& key) {
        if (!has(key)) return std::nullopt;
        return ObjectReader(field(key), at(key), ctx_);
    }
    // Which of mutually exclusive keys is given; none is an error when `required`.
    std::optional<std::string> oneOf(const std::vector<std::string>& keys, bool required) {
        std::vector<std::string> present;
        std::string list;
        for (const auto& k : keys) {
            if (has(k)) present.push_back(k);
            list += (list.empty() ? "" : ", ") + k;
        }
        if (present.size() > 1)
            ctx_.fail(pointerOrRoot(), "expected only one of " + list + ", got " + present[0] +
                                           " and " + present[1]);
        if (present.empty()) {
            if (required) ctx_.fail(pointerOrRoot(), "missing; expected one of " + list);
            return std::nullopt;
        }
        return present.front();
    }
    void finish() {
        for (const auto& item : value_.items())
            if (!used_.count(item.key())) ctx_.warn(at(item.key()), "unknown field, ignored");
    }

private:
    std::string pointerOrRoot() const { return pointer_.empty() ? "/" : pointer_; }
    Vec3 toVector3(const Json& v, const std::string& pointer, const Range& range,
                   const std::string& expected) {
        if (!v.is_array() || v.size() != 3)
            ctx_.fail(pointer, "expected " + expected + ", got " + describeValue(v));
        Vec3 out;
        for (int i = 0; i < 3; ++i)
            out[i] = toNumber(v[i], pointer + "/" + std::to_string(i), range, ctx_);
        return out;
    }

    const Json& value_;
    std::string pointer_;
    ReadContext& ctx_;
    std::set<std::string> used_;
};

Json toJson(const Vec3& v) {
    return Json::array({v.x(), v.y(), v.z()});
}

// ---- speeds: one of several keys, each with its unit -------------------------------------------

struct SpeedKey {
    std::string key;
    SpeedValue::Unit unit;
    Range range;
};

const std::vector<SpeedKey>& procedureSpeedKeys() {
    static const std::vector<SpeedKey> keys = {
        {"froude_number", SpeedValue::Unit::FroudeNumber, positive("-", 3.0)},
        {"speed_kn", SpeedValue::Unit::Knots, positive("kn", 100.0)},
        {"speed_mps", SpeedValue::Unit::MetresPerSecond, positive("m/s", 50.0)}};
    return keys;
}
const std::vector<SpeedKey>& windSpeedKeys() {
    static const std::vector<SpeedKey> keys = {
        {"true_wind_speed_kn", SpeedValue::Unit::Knots, nonNegative("kn", 100.0)},
        {"true_wind_speed_mps", SpeedValue::Unit::MetresPerSecond, nonNegative("m/s", 50.0)}};
    return keys;
}

SpeedValue readSpeed(ObjectReader& o, const std::vector<SpeedKey>& keys) {
    std::vector<std::string> names;
    for (const auto& k : keys) names.push_back(k.key);
    const std::string key = *o.oneOf(names, true);
    for (const auto& k : keys)
        if (k.key == key) return SpeedValue{k.unit, o.number(key, k.range)};
    return {};
}
void writeSpeed(Json& j, const SpeedValue& speed, const std::vector<SpeedKey>& keys) {
    for (const auto& k : keys)
        if (k.unit == speed.unit) j[k.key] = speed.value;
}

// ---- hull -------------------------------------------------------------------------------------

std::string lowercaseExtension(const std::filesystem::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext;
}

HullFileRef readHullFile(ObjectReader& hull) {
    HullFileRef ref;
    ref.path = hull.text("file", "", false);
    const std::filesystem::path name(ref.path);
    const std::string ext = lowercaseExtension(name);
    if (ext != ".hull" && ext != ".stl")
        hull.fail("file", "expected a .hull or .stl file, got \"" + ref.path + "\"");
    std::string searched;
    if (name.is_absolute()) {
        if (std::filesystem::is_regular_file(name)) ref.resolved = name;
        searched = name.parent_path().string();
    } else {
        for (const auto& dir : hullSearchDirectories(hull.context().file())) {
            if (ref.resolved.empty() && std::filesystem::is_regular_file(dir / name))
                ref.resolved = (dir / name).lexically_normal();
            searched += (searched.empty() ? "" : ", ") + dir.string();
        }
    }
    if (ref.resolved.empty())
        hull.fail("file",
                  "expected an existing hull file; \"" + ref.path + "\" is not in " + searched);
    return ref;
}

HullSpec readHull(ObjectReader& o) {
    HullSpec h;
    const std::string kind = *o.oneOf({"file", "wigley"}, true);
    if (kind == "file") {
        h.shape = readHullFile(o);
        h.reference_length_m = o.number("reference_length_m", positive("m"));
    } else {
        ObjectReader w = o.object("wigley", "length_m, beam_m, draft_m");
        WigleyHull wigley;
        wigley.length_m = w.number("length_m", positive("m"));
        wigley.beam_m = w.number("beam_m", positive("m"));
        wigley.draft_m = w.number("draft_m", positive("m"));
        wigley.freeboard_m = w.optionalNumber("freeboard_m", nonNegative("m"));
        w.finish();
        h.shape = wigley;
        h.reference_length_m = o.number("reference_length_m", wigley.length_m, positive("m"));
    }
    if (auto a = o.optionalObject("attitude")) {
        h.attitude.heel_deg = a->number("heel_deg", 0.0, closed(-180.0, 180.0, "deg"));
        h.attitude.trim_deg = a->number("trim_deg", 0.0, closed(-90.0, 90.0, "deg"));
        h.attitude.sinkage_m = a->number("sinkage_m", 0.0, anyNumber("m"));
        h.attitude.leeway_deg = a->number("leeway_deg", 0.0, closed(-90.0, 90.0, "deg"));
        a->finish();
    }
    o.finish();
    return h;
}

Json writeHull(const HullSpec& h) {
    Json j;
    if (const auto* file = std::get_if<HullFileRef>(&h.shape)) {
        j["file"] = file->path;
    } else {
        const auto& w = std::get<WigleyHull>(h.shape);
        Json wj;
        wj["length_m"] = w.length_m;
        wj["beam_m"] = w.beam_m;
        wj["draft_m"] = w.draft_m;
        if (w.freeboard_m) wj["freeboard_m"] = *w.freeboard_m;
        j["wigley"] = wj;
    }
    j["reference_length_m"] = h.reference_length_m;
    j["attitude"] = {{"heel_deg", h.attitude.heel_deg},
                     {"trim_deg", h.attitude.trim_deg},
                     {"sinkage_m", h.attitude.sinkage_m},
                     {"leeway_deg", h.attitude.leeway_deg}};
    return j;
}

// ---- mass -------------------------------------------------------------------------------------

Mat3 readInertia(ObjectReader& o) {
    const std::string key = "inertia_kgm2";
    const std::string expected = "a symmetric positive-definite 3x3 array of arrays [kg m^2]";
    const Json& v = o.field(key);
    if (!v.is_array() || v.size() != 3)
        o.fail(key, "expected " + expected + ", got " + describeValue(v));
    Mat3 m;
    for (int r = 0; r < 3; ++r) {
        const std::string row = o.at(key) + "/" + std::to_string(r);
        if (!v[r].is_array() || v[r].size() != 3)
            o.context().fail(row,
                             "expected an array of 3 numbers [kg m^2], got " + describeValue(v[r]));
        for (int c = 0; c < 3; ++c)
            m(r, c) =
                toNumber(v[r][c], row + "/" + std::to_string(c), anyNumber("kg m^2"), o.context());
    }
    const double scale = m.cwiseAbs().maxCoeff();
    const bool symmetric = (m - m.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale;
    if (!symmetric || m.llt().info() != Eigen::Success || scale == 0.0)
        o.fail(key, "expected " + expected + ", got a matrix that is not");
    return m;
}

MassSpec readMass(ObjectReader& o) {
    MassSpec m;
    m.mass_kg = o.number("mass_kg", positive("kg", 1e9));
    m.cg_m = o.vector3("cg_m", anyNumber("m"));
    o.oneOf({"radii_of_gyration_m", "inertia_kgm2"}, false);
    m.radii_of_gyration_m = o.optionalVector3("radii_of_gyration_m", positive("m"));
    if (o.has("inertia_kgm2")) m.inertia_kgm2 = readInertia(o);
    o.finish();
    return m;
}

Json writeMass(const MassSpec& m) {
    Json j;
    j["mass_kg"] = m.mass_kg;
    j["cg_m"] = toJson(m.cg_m);
    if (m.radii_of_gyration_m) j["radii_of_gyration_m"] = toJson(*m.radii_of_gyration_m);
    if (m.inertia_kgm2) {
        Json rows = Json::array();
        for (int r = 0; r < 3; ++r) rows.push_back(toJson(m.inertia_kgm2->row(r).transpose()));
        j["inertia_kgm2"] = rows;
    }
    return j;
}

// ---- appendages ------------------------------------------------------------------------------

FoilSpec readFoil(ObjectReader& o) {
    FoilSpec f;
    f.span_m = o.number("span_m", positive("m"));
    f.root_chord_m = o.number("root_chord_m", positive("m"));
    f.tip_chord_m = o.number("tip_chord_m", nonNegative("m"));
    f.sweep_deg = o.number("sweep_deg", f.sweep_deg, closed(-60.0, 60.0, "deg"));
    f.thickness_ratio = o.number("thickness_ratio", f.thickness_ratio, positive("-", 0.5));
    f.section = o.text("section", f.section, false);
    f.position_m = o.vector3("position_m", anyNumber("m"));
    f.rake_deg = o.number("rake_deg", f.rake_deg, closed(-60.0, 60.0, "deg"));
    f.deflection_deg = o.number("deflection_deg", f.deflection_deg, closed(-60.0, 60.0, "deg"));
    f.lift_curve_slope_per_rad =
        o.number("lift_curve_slope_per_rad", f.lift_curve_slope_per_rad, positive("1/rad", 10.0));
    f.three_d_factor = o.optionalNumber("three_d_factor", positive("-", 1.0));
    f.stall_angle_deg = o.number("stall_angle_deg", f.stall_angle_deg, positive("deg", 45.0));
    f.cd0 = o.number("cd0", f.cd0, nonNegative("-", 0.5));
    o.finish();
    return f;
}

Json writeFoil(const FoilSpec& f) {
    Json j;
    j["span_m"] = f.span_m;
    j["root_chord_m"] = f.root_chord_m;
    j["tip_chord_m"] = f.tip_chord_m;
    j["sweep_deg"] = f.sweep_deg;
    j["thickness_ratio"] = f.thickness_ratio;
    j["section"] = f.section;
    j["position_m"] = toJson(f.position_m);
    j["rake_deg"] = f.rake_deg;
    j["deflection_deg"] = f.deflection_deg;
    j["lift_curve_slope_per_rad"] = f.lift_curve_slope_per_rad;
    if (f.three_d_factor) j["three_d_factor"] = *f.three_d_factor;
    j["stall_angle_deg"] = f.stall_angle_deg;
    j["cd0"] = f.cd0;
    return j;
}

AppendageSpec readAppendages(ObjectReader& o) {
    AppendageSpec a;
    if (auto k = o.optionalObject("keel")) a.keel = readFoil(*k);
    if (auto b = o.optionalObject("bulb")) {
        BulbSpec bulb;
        bulb.length_m = b->number("length_m", positive("m"));
        bulb.diameter_m = b->number("diameter_m", positive("m"));
        bulb.position_m = b->vector3("position_m", anyNumber("m"));
        bulb.cd0 = b->number("cd0", bulb.cd0, nonNegative("-", 2.0));
        b->finish();
        a.bulb = bulb;
    }
    if (auto r = o.optionalObject("rudder")) a.rudder = readFoil(*r);
    if (auto t = o.optionalObject("trim_tab")) a.trim_tab = readFoil(*t);
    if (auto i = o.optionalObject("interaction")) {
        a.interaction.c1 = i->number("c1", a.interaction.c1, closed(0.0, 4.0, "-"));
        a.interaction.c2 = i->number("c2", a.interaction.c2, closed(0.0, 2.0, "-"));
        i->finish();
    }
    o.finish();
    return a;
}

Json writeAppendages(const AppendageSpec& a) {
    Json j = Json::object();
    if (a.keel) j["keel"] = writeFoil(*a.keel);
    if (a.bulb) {
        j["bulb"] = {{"length_m", a.bulb->length_m},
                     {"diameter_m", a.bulb->diameter_m},
                     {"position_m", toJson(a.bulb->position_m)},
                     {"cd0", a.bulb->cd0}};
    }
    if (a.rudder) j["rudder"] = writeFoil(*a.rudder);
    if (a.trim_tab) j["trim_tab"] = writeFoil(*a.trim_tab);
    j["interaction"] = {{"c1", a.interaction.c1}, {"c2", a.interaction.c2}};
    return j;
}

// ---- sails, wind, autopilot ------------------------------------------------------------------

SailSpec readSail(ObjectReader& o) {
    SailSpec s;
    s.area_m2 = o.number("area_m2", positive("m^2"));
    s.ce_height_m = o.number("ce_height_m", positive("m"));
    s.ce_x_m = o.number("ce_x_m", 0.0, anyNumber("m"));
    o.finish();
    return s;
}
Json writeSail(const SailSpec& s) {
    return {{"area_m2", s.area_m2}, {"ce_height_m", s.ce_height_m}, {"ce_x_m", s.ce_x_m}};
}

SailPlanSpec readSails(ObjectReader& o) {
    SailPlanSpec s;
    ObjectReader main = o.object("main", "area_m2, ce_height_m");
    s.main = readSail(main);
    if (auto jib = o.optionalObject("jib")) s.jib = readSail(*jib);
    s.flat = o.number("flat", s.flat, positive("-", 1.0));
    s.reef = o.number("reef", s.reef, positive("-", 1.0));
    o.finish();
    return s;
}
Json writeSails(const SailPlanSpec& s) {
    Json j;
    j["main"] = writeSail(s.main);
    if (s.jib) j["jib"] = writeSail(*s.jib);
    j["flat"] = s.flat;
    j["reef"] = s.reef;
    return j;
}

WindSpec readWind(ObjectReader& o) {
    WindSpec w;
    w.true_wind_speed = readSpeed(o, windSpeedKeys());
    w.true_wind_angle_deg = o.number("true_wind_angle_deg", closed(-180.0, 180.0, "deg"));
    w.gradient_exponent = o.number("gradient_exponent", w.gradient_exponent, closed(0.0, 1.0, "-"));
    w.reference_height_m = o.number("reference_height_m", w.reference_height_m, positive("m"));
    o.finish();
    return w;
}
Json writeWind(const WindSpec& w) {
    Json j;
    writeSpeed(j, w.true_wind_speed, windSpeedKeys());
    j["true_wind_angle_deg"] = w.true_wind_angle_deg;
    j["gradient_exponent"] = w.gradient_exponent;
    j["reference_height_m"] = w.reference_height_m;
    return j;
}

AutopilotSpec readAutopilot(ObjectReader& o) {
    AutopilotSpec a;
    a.target_heading_deg = o.number("target_heading_deg", closed(-180.0, 180.0, "deg"));
    a.gp = o.number("gp", nonNegative("-"));
    a.gd = o.number("gd", nonNegative("-"));
    a.rudder_limit_deg = o.number("rudder_limit_deg", a.rudder_limit_deg, positive("deg", 60.0));
    a.rudder_rate_limit_deg_per_s = o.number(
        "rudder_rate_limit_deg_per_s", a.rudder_rate_limit_deg_per_s, positive("deg/s", 100.0));
    a.start_time_s = o.number("start_time_s", a.start_time_s, nonNegative("s"));
    o.finish();
    return a;
}
Json writeAutopilot(const AutopilotSpec& a) {
    return {{"target_heading_deg", a.target_heading_deg},
            {"gp", a.gp},
            {"gd", a.gd},
            {"rudder_limit_deg", a.rudder_limit_deg},
            {"rudder_rate_limit_deg_per_s", a.rudder_rate_limit_deg_per_s},
            {"start_time_s", a.start_time_s}};
}

// ---- procedure --------------------------------------------------------------------------------

const NameTable<ProcedureType>& procedureNames() {
    static const NameTable<ProcedureType> t = {{"towing", ProcedureType::Towing},
                                               {"acceleration", ProcedureType::Acceleration},
                                               {"free_running", ProcedureType::FreeRunning},
                                               {"forced_motion", ProcedureType::ForcedMotion},
                                               {"leeway_heel", ProcedureType::LeewayHeel}};
    return t;
}
const NameTable<DofBinding>& dofModeNames() {
    static const NameTable<DofBinding> t = {{"fixed", DofBinding::Fixed},
                                         {"free", DofBinding::Free},
                                         {"forced", DofBinding::Forced},
                                         {"damped", DofBinding::Damped}};
    return t;
}
const std::array<std::string, kDofCount> kDofNames = {"surge", "sway",  "heave",
                                                      "roll",  "pitch", "yaw"};

// Unit-suffixed keys of a degree of freedom: translations in m, rotations in deg.
std::string dampingKey(Dof d) {
    return isRotation(d) ? "damping_n_m_s_per_rad" : "damping_n_s_per_m";
}
std::string forcedValueKey(Dof d) {
    return isRotation(d) ? "value_deg" : "value_m";
}

ForcedHistory readForced(ObjectReader& o, Dof d) {
    ForcedHistory h;
    h.time_s = o.numbers("time_s", nonNegative("s"), 2);
    h.value = o.numbers(forcedValueKey(d), anyNumber(isRotation(d) ? "deg" : "m"), 2);
    if (h.value.size() != h.time_s.size())
        o.fail(forcedValueKey(d), "expected as many values as time_s has (" +
                                      std::to_string(h.time_s.size()) + "), got " +
                                      std::to_string(h.value.size()));
    for (std::size_t i = 1; i < h.time_s.size(); ++i)
        if (h.time_s[i] <= h.time_s[i - 1])
            o.context().fail(o.at("time_s") + "/" + std::to_string(i),
                             "expected times increasing strictly, got " +
                                 formatNumber(h.time_s[i]) + " after " +
                                 formatNumber(h.time_s[i - 1]));
    o.finish();
    return h;
}

DofSpec readDof(ObjectReader& o, Dof d, DofBinding fallback) {
    DofSpec s;
    s.mode = o.choice("mode", dofModeNames(), std::optional<DofBinding>(fallback));
    if (s.mode == DofBinding::Damped) {
        s.damping = o.number(dampingKey(d), positive(isRotation(d) ? "N m s/rad" : "N s/m"));
    } else {
        o.ignore(dampingKey(d), "used only when mode is damped");
    }
    if (s.mode == DofBinding::Free || s.mode == DofBinding::Damped) {
        s.released_at_s = o.number("released_at_s", s.released_at_s, nonNegative("s"));
    } else {
        o.ignore("released_at_s", "used only when mode is free or damped");
    }
    if (s.mode == DofBinding::Forced) {
        ObjectReader f = o.object("forced", "time_s and " + forcedValueKey(d));
        s.forced = readForced(f, d);
    } else {
        o.ignore("forced", "used only when mode is forced");
    }
    o.finish();
    return s;
}

ProcedureSpec readProcedure(ObjectReader& o) {
    ProcedureSpec p;
    p.type = o.choice("type", procedureNames(), std::optional<ProcedureType>());
    p.speed = readSpeed(o, procedureSpeedKeys());
    p.speed_ramp_time_s = o.number("speed_ramp_time_s", p.speed_ramp_time_s, nonNegative("s"));
    p.attitude_ramp_time_s =
        o.number("attitude_ramp_time_s", p.attitude_ramp_time_s, nonNegative("s"));
    p.duration_s = o.optionalNumber("duration_s", positive("s"));
    const auto modes = defaultDofModes(p.type);
    std::optional<ObjectReader> dofs = o.optionalObject("dofs");
    for (int i = 0; i < kDofCount; ++i) {
        const Dof d = static_cast<Dof>(i);
        std::optional<ObjectReader> dof = dofs ? dofs->optionalObject(kDofNames[i]) : std::nullopt;
        if (dof)
            p.dofs[i] = readDof(*dof, d, modes[i]);
        else
            p.dofs[i].mode = modes[i];
    }
    if (dofs) dofs->finish();
    if (p.type == ProcedureType::ForcedMotion &&
        std::none_of(p.dofs.begin(), p.dofs.end(),
                     [](const DofSpec& s) { return s.mode == DofBinding::Forced; }))
        o.fail("dofs",
               "expected at least one degree of freedom with mode forced for a forced_motion "
               "procedure");
    o.finish();
    return p;
}

Json writeProcedure(const ProcedureSpec& p) {
    Json j;
    j["type"] = nameOf(p.type, procedureNames());
    writeSpeed(j, p.speed, procedureSpeedKeys());
    j["speed_ramp_time_s"] = p.speed_ramp_time_s;
    j["attitude_ramp_time_s"] = p.attitude_ramp_time_s;
    if (p.duration_s) j["duration_s"] = *p.duration_s;
    Json dofs;
    for (int i = 0; i < kDofCount; ++i) {
        const Dof d = static_cast<Dof>(i);
        const DofSpec& s = p.dofs[i];
        Json dj;
        dj["mode"] = nameOf(s.mode, dofModeNames());
        if (s.mode == DofBinding::Damped) dj[dampingKey(d)] = s.damping;
        if (s.released_at_s > 0.0) dj["released_at_s"] = s.released_at_s;
        if (s.mode == DofBinding::Forced)
            dj["forced"] = {{"time_s", s.forced.time_s}, {forcedValueKey(d), s.forced.value}};
        dofs[kDofNames[i]] = dj;
    }
    j["dofs"] = dofs;
    return j;
}

// ---- numerics and view ------------------------------------------------------------------------

const NameTable<TurbulenceModel>& turbulenceNames() {
    static const NameTable<TurbulenceModel> t = {{"laminar", TurbulenceModel::Laminar},
                                                 {"baldwin_lomax", TurbulenceModel::BaldwinLomax},
                                                 {"smagorinsky", TurbulenceModel::Smagorinsky},
                                                 {"hybrid", TurbulenceModel::Hybrid}};
    return t;
}

const NameTable<WaterSurface>& waterSurfaceNames() {
    static const NameTable<WaterSurface> t = {{"free", WaterSurface::Free}, {"double_body", WaterSurface::DoubleBody}};
    return t;
}

const NameTable<PoleLayers>& poleLayerNames() {
    static const NameTable<PoleLayers> t = {{"explicit", PoleLayers::Explicit}, {"implicit", PoleLayers::Implicit}};
    return t;
}

NumericsSpec readNumerics(ObjectReader& o) {
    NumericsSpec n;
    if (auto g = o.optionalObject("grid")) {
        const auto kind = g->oneOf({"cells", "ni"}, true);
        if (*kind == "cells") {
            n.grid = GridCells{g->integer("cells", 1000, 100000000)};
        } else {
            n.grid = GridDimensions{g->integer("ni", 4, 4000), g->integer("nj", 4, 4000),
                                    g->integer("nk", 4, 4000)};
        }
        g->finish();
    }
    if (const auto step = o.oneOf({"time_step_s", "cfl"}, false)) {
        n.time_step =
            *step == "cfl"
                ? TimeStepSpec{TimeStepSpec::Kind::Cfl, o.number("cfl", positive("-", 10.0))}
                : TimeStepSpec{TimeStepSpec::Kind::Fixed, o.number("time_step_s", positive("s"))};
    }
    n.reynolds_number = o.number("reynolds_number", n.reynolds_number, closed(1e2, 1e10, "-"));
    n.turbulence_model =
        o.choice("turbulence_model", turbulenceNames(), std::optional(n.turbulence_model));
    n.water_surface = o.choice("water_surface", waterSurfaceNames(), std::optional(n.water_surface));
    n.pole_layers = o.choice("pole_layers", poleLayerNames(), std::optional(n.pole_layers));
    if (auto s = o.optionalObject("steady_state")) {
        n.steady_state.force_tolerance =
            s->number("force_tolerance", n.steady_state.force_tolerance, positive("-", 1.0));
        if (s->oneOf({"window_steps", "window_s"}, false) == "window_s")
            n.steady_state.window_s = s->number("window_s", positive("s"));
        else
            n.steady_state.window_steps = s->integer("window_steps", n.steady_state.window_steps, 1, 1000000);
        s->finish();
    }
    n.max_steps = o.integer("max_steps", n.max_steps, 1, 1000000000);
    o.finish();
    return n;
}

Json writeNumerics(const NumericsSpec& n) {
    Json j;
    if (const auto* cells = std::get_if<GridCells>(&n.grid)) {
        j["grid"] = {{"cells", cells->cells}};
    } else {
        const auto& d = std::get<GridDimensions>(n.grid);
        j["grid"] = {{"ni", d.ni}, {"nj", d.nj}, {"nk", d.nk}};
    }
    j[n.time_step.kind == TimeStepSpec::Kind::Cfl ? "cfl" : "time_step_s"] = n.time_step.value;
    j["reynolds_number"] = n.reynolds_number;
    j["turbulence_model"] = nameOf(n.turbulence_model, turbulenceNames());
    j["water_surface"] = nameOf(n.water_surface, waterSurfaceNames());
    j["pole_layers"] = nameOf(n.pole_layers, poleLayerNames());
    j["steady_state"] = {{"force_tolerance", n.steady_state.force_tolerance}};
    if (n.steady_state.window_s)
        j["steady_state"]["window_s"] = *n.steady_state.window_s;
    else
        j["steady_state"]["window_steps"] = n.steady_state.window_steps;
    j["max_steps"] = n.max_steps;
    return j;
}

const NameTable<CameraPreset>& cameraNames() {
    static const NameTable<CameraPreset> t = {{"perspective", CameraPreset::Perspective},
                                              {"side", CameraPreset::Side},
                                              {"top", CameraPreset::Top},
                                              {"bow", CameraPreset::Bow},
                                              {"stern", CameraPreset::Stern},
                                              {"below", CameraPreset::Below}};
    return t;
}
const NameTable<ViewField>& fieldNames() {
    static const NameTable<ViewField> t = {{"wave_height", ViewField::WaveHeight},
                                           {"pressure_coefficient", ViewField::PressureCoefficient},
                                           {"velocity_magnitude", ViewField::VelocityMagnitude},
                                           {"eddy_viscosity", ViewField::EddyViscosity}};
    return t;
}

ViewSpec readView(ObjectReader& o) {
    ViewSpec v;
    v.camera = o.choice("camera", cameraNames(), std::optional(v.camera));
    v.field = o.choice("field", fieldNames(), std::optional(v.field));
    if (o.has("colour_range")) {
        const auto r = o.numbers("colour_range", anyNumber("field unit"), 2);
        if (r.size() != 2 || !(r[0] < r[1]))
            o.fail("colour_range", "expected [min, max] with min < max, got " +
                                       describeValue(o.field("colour_range")));
        v.colour_range = std::array<double, 2>{r[0], r[1]};
    }
    o.finish();
    return v;
}
Json writeView(const ViewSpec& v) {
    Json j;
    j["camera"] = nameOf(v.camera, cameraNames());
    j["field"] = nameOf(v.field, fieldNames());
    if (v.colour_range)
        j["colour_range"] = Json::array({(*v.colour_range)[0], (*v.colour_range)[1]});
    return j;
}

// ---- format versions --------------------------------------------------------------------------

// Version 1 gave the true wind only in knots, as wind.speed_knots with wind.angle_deg; version 2
// names both with their unit and also takes m/s.
void upgradeFrom1(Json& doc) {
    if (!doc.contains("wind") || !doc["wind"].is_object()) return;
    Json& wind = doc["wind"];
    Json upgraded = Json::object();
    for (auto& [key, value] : wind.items()) {
        const std::string name = key == "speed_knots" ? "true_wind_speed_kn"
                                 : key == "angle_deg" ? "true_wind_angle_deg"
                                                      : key;
        upgraded[name] = value;
    }
    wind = upgraded;
}

Json upgradeToCurrent(const Json& document, ReadContext& ctx) {
    if (!document.is_object())
        ctx.fail("/", "expected a JSON object, got " + describeValue(document));
    const std::string expected = integerRange(1, kSessionFormatVersion);
    if (!document.contains("format_version"))
        ctx.fail("/format_version", "missing; expected " + expected);
    const int version = toInteger(document["format_version"], "/format_version", 1,
                                  std::max(kSessionFormatVersion, 1000000), ctx);
    if (version > kSessionFormatVersion)
        ctx.fail("/format_version", "expected " + expected + " (this build reads up to " +
                                        std::to_string(kSessionFormatVersion) + "), got " +
                                        std::to_string(version) + " from a newer sailtank");
    Json doc = document;
    if (version < 2) {
        upgradeFrom1(doc);
        ctx.warn("/format_version", "upgraded from format_version 1; saving writes version 2");
    }
    doc["format_version"] = kSessionFormatVersion;
    return doc;
}

}  // namespace

std::vector<std::filesystem::path> hullSearchDirectories(const std::filesystem::path& sessionFile) {
    std::vector<std::filesystem::path> dirs;
    dirs.push_back(sessionFile.parent_path().empty() ? std::filesystem::path(".")
                                                     : sessionFile.parent_path());
    if (const char* env = std::getenv("SAILTANK_HULLS_DIR"); env && *env) dirs.emplace_back(env);
    dirs.emplace_back(SAILTANK_HULLS_DIR);
    return dirs;
}

Session sessionFromJson(const Json& document, const std::filesystem::path& file,
                        std::vector<std::string>& warnings) {
    ReadContext ctx(file, warnings);
    const Json doc = upgradeToCurrent(document, ctx);
    ObjectReader top(doc, "", ctx);
    top.field("format_version");
    Session s;
    s.description = top.text("description", "", true);
    {
        ObjectReader hull = top.object("hull", "file or wigley, reference_length_m, attitude");
        s.hull = readHull(hull);
    }
    {
        ObjectReader mass = top.object("mass", "mass_kg, cg_m");
        s.mass = readMass(mass);
    }
    if (auto a = top.optionalObject("appendages")) s.appendages = readAppendages(*a);
    if (auto sails = top.optionalObject("sails")) s.sails = readSails(*sails);
    if (auto wind = top.optionalObject("wind")) s.wind = readWind(*wind);
    if (auto ap = top.optionalObject("autopilot")) {
        s.autopilot = readAutopilot(*ap);
        if (!s.appendages.rudder)
            ctx.fail("/autopilot",
                     "expected a rudder to steer with in /appendages/rudder, got none");
    }
    {
        ObjectReader procedure = top.object("procedure", "type and a speed");
        s.procedure = readProcedure(procedure);
    }
    if (auto n = top.optionalObject("numerics")) s.numerics = readNumerics(*n);
    if (auto v = top.optionalObject("view")) s.view = readView(*v);
    if (top.has("restart")) {
        const Json& r = top.field("restart");
        if (!r.is_object())
            ctx.fail("/restart", "expected an object (a saved run state), got " + describeValue(r));
        s.restart = r;
    }
    top.finish();
    return s;
}

Json sessionToJson(const Session& s) {
    Json j;
    j["format_version"] = kSessionFormatVersion;
    j["description"] = s.description;
    j["hull"] = writeHull(s.hull);
    j["mass"] = writeMass(s.mass);
    const AppendageSpec& a = s.appendages;
    if (a.keel || a.bulb || a.rudder || a.trim_tab || a.interaction != KeelRudderInteractionSpec{})
        j["appendages"] = writeAppendages(a);
    if (s.sails) j["sails"] = writeSails(*s.sails);
    if (s.wind) j["wind"] = writeWind(*s.wind);
    if (s.autopilot) j["autopilot"] = writeAutopilot(*s.autopilot);
    j["procedure"] = writeProcedure(s.procedure);
    j["numerics"] = writeNumerics(s.numerics);
    j["view"] = writeView(s.view);
    if (s.restart) j["restart"] = *s.restart;
    return j;
}

}  // namespace sailtank
