#pragma once
// What is wrong with a session file, said once: the file, where in it (a JSON pointer such as
// /mass/mass_kg, or "line 3, column 14" for malformed JSON) and what was expected.
#include <stdexcept>
#include <string>

namespace sailtank {

// One key as a JSON-pointer token (RFC 6901: "~" -> "~0", "/" -> "~1").
inline std::string jsonPointerToken(const std::string& key) {
    std::string out;
    for (char c : key) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

class SessionError : public std::runtime_error {
public:
    SessionError(std::string file, std::string location, std::string expected)
        : std::runtime_error(compose(file, location, expected)),
          file_(std::move(file)),
          location_(std::move(location)),
          expected_(std::move(expected)) {}

    const std::string& file() const { return file_; }
    const std::string& location() const { return location_; }
    const std::string& expected() const { return expected_; }

private:
    static std::string compose(const std::string& file, const std::string& location,
                               const std::string& expected) {
        return file + ": " + (location.empty() ? std::string() : location + ": ") + expected;
    }
    std::string file_;
    std::string location_;
    std::string expected_;
};

}  // namespace sailtank
