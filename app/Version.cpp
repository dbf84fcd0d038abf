#include "app/Version.hpp"

namespace sailtank {
std::string versionString() {
    return std::string("sailtank ") + SAILTANK_VERSION;
}
}  // namespace sailtank
