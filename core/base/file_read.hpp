#pragma once
#include <string>

namespace e2e {

// Reads a whole file; a missing or unreadable file is Error(kIo) naming the path.
std::string read_file(const std::string& path);

}  // namespace e2e
