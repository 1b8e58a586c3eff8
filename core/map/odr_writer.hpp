#pragma once
// OpenDRIVE 1.4 text from the plain model: every field of odr::Document is written, numbers in
// their shortest form that reads back to the same double, so a document written and parsed again
// is the same document (source lines aside).
#include <string>

#include "core/map/odr_model.hpp"

namespace e2e::map {

std::string write_opendrive(const odr::Document& document);

// Writes atomically (readers see the old file or the whole new one); Error(kIo) naming the path.
void write_opendrive_file(const odr::Document& document, const std::string& path);

}  // namespace e2e::map
