#pragma once
// Writes a file so that readers see either the old file or the whole new one: the bytes go to a
// temporary name in the same folder, are flushed, and the temporary is renamed over the target.
#include <string>
#include <string_view>

namespace e2e {

void write_file_atomic(const std::string& path, std::string_view bytes);

}  // namespace e2e
