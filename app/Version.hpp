#pragma once
#include <string>

namespace sailtank {
std::string versionString();
}
