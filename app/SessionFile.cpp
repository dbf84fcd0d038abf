#include "app/SessionFile.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/SessionError.hpp"
#include "app/SessionJson.hpp"

namespace sailtank {
namespace {

using Json = nlohmann::ordered_json;

// Line and column (1-based) of a byte offset, for malformed-JSON messages.
std::string lineColumn(const std::string& text, std::size_t byte) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// The parser's own reason without its "[json.exception...] parse error at ...: " prefix.
std::string parseReason(const std::string& what) {
    const auto colon = what.find(": ");
    return colon == std::string::npos ? what : what.substr(colon + 2);
}

// The first value that the writer cannot represent, as a pointer and the reason.
bool findUnwritable(const Json& v, const std::string& pointer, std::string& where, std::string& why) {
    if (v.is_number_float() && !std::isfinite(v.get<double>())) {
        where = pointer;
        why = "expected a finite number, got " + std::to_string(v.get<double>());
        return true;
    }
    if (v.is_string()) {
        try {
            (void)v.dump();
        } catch (const Json::type_error&) {
            where = pointer;
            why = "expected a UTF-8 string, got invalid bytes";
            return true;
        }
    }
    if (v.is_object()) {
        for (const auto& item : v.items())
            if (findUnwritable(item.value(), pointer + "/" + jsonPointerToken(item.key()), where, why)) return true;
    }
    if (v.is_array()) {
        for (std::size_t i = 0; i < v.size(); ++i)
            if (findUnwritable(v[i], pointer + "/" + std::to_string(i), where, why)) return true;
    }
    return false;
}

[[noreturn]] void failSave(const std::filesystem::path& file, const std::string& what) {
    throw SessionError(file.string(), "", "cannot save: " + what);
}

}  // namespace

LoadedSession loadSession(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw SessionError(file.string(), "", std::string("cannot open: ") + std::strerror(errno));
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    Json document;
    try {
        document = Json::parse(text);
    } catch (const Json::parse_error& e) {
        throw SessionError(file.string(), lineColumn(text, e.byte), "malformed JSON: " + parseReason(e.what()));
    }
    LoadedSession loaded;
    loaded.session = sessionFromJson(document, file, loaded.warnings);
    return loaded;
}

std::string sessionText(const Session& session, const std::filesystem::path& file) {
    const Json document = sessionToJson(session);
    std::string where, why;
    if (findUnwritable(document, "", where, why))
        throw SessionError(file.string(), where, "cannot save: " + why);
    return document.dump(2) + "\n";
}

void saveSession(const Session& session, const std::filesystem::path& file) {
    const std::string text = sessionText(session, file);  // before the disk is touched
    const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
    std::string tmp = (dir / ("." + file.filename().string() + ".tmp-XXXXXX")).string();
    const int fd = ::mkstemp(tmp.data());
    if (fd < 0) failSave(file, "cannot create a temporary file in " + dir.string() + ": " + std::strerror(errno));
    const auto abandon = [&](const std::string& what) {
        const std::string reason = what + ": " + std::strerror(errno);
        ::close(fd);
        ::unlink(tmp.c_str());
        failSave(file, reason);
    };
    for (std::size_t done = 0; done < text.size();) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            abandon("write to " + tmp);
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fchmod(fd, 0644) != 0) abandon("chmod " + tmp);
    if (::fsync(fd) != 0) abandon("fsync " + tmp);
    if (::close(fd) != 0) {
        ::unlink(tmp.c_str());
        failSave(file, "close " + tmp + ": " + std::strerror(errno));
    }
    if (::rename(tmp.c_str(), file.c_str()) != 0) {
        const std::string reason = std::string("rename onto it: ") + std::strerror(errno);
        ::unlink(tmp.c_str());
        failSave(file, reason);
    }
    // The rename itself is durable once the folder is synced.
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
}

}  // namespace sailtank
