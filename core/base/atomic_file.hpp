#pragma once
// Writes a file so that readers see either the old file or the whole new one: the bytes go to a
// temporary name in the same folder, are flushed, and the temporary is renamed over the target.
#include <string>
#include <string_view>

namespace e2e {

// Writing also removes the temporaries of earlier writers of `path` that were killed before
// their rename (PATH.tmp.PID whose process no longer runs).
void write_file_atomic(const std::string& path, std::string_view bytes);

// Deletes PATH.tmp.<pid> files whose process is gone; a live process's, and anything else, stay.
// Returns how many were removed.
int remove_stale_temporaries(const std::string& path);

}  // namespace e2e
