#include "core/map/town_catalog.hpp"

#include <charconv>
#include <filesystem>

#include "core/base/error.hpp"
#include "core/map/opendrive_loader.hpp"
#include "core/map/town_generator.hpp"
#include "core/map/town_spec.hpp"

namespace e2e::map {
namespace {

constexpr const char* kValidNames =
    "valid towns are town1, town2, gen:<seed> (an unsigned integer) or a path to an .xodr file";

std::uint64_t parse_seed(const std::string& name) {
  const std::string digits = name.substr(4);
  std::uint64_t seed = 0;
  const char* end = digits.data() + digits.size();
  const auto result = std::from_chars(digits.data(), end, seed);
  if (digits.empty() || result.ec != std::errc() || result.ptr != end) {
    fail(ErrorCode::kInvalidArg, "town '" + name + "': the seed '" + digits +
                                     "' after gen: is not an unsigned 64-bit integer");
  }
  return seed;
}

bool looks_like_path(const std::string& name) {
  return name.find('/') != std::string::npos ||
         std::filesystem::path(name).extension() == ".xodr" || std::filesystem::exists(name);
}

}  // namespace

odr::Document town_document(const std::string& name, const LoadOptions& options,
                            std::vector<std::string>* warnings) {
  if (const auto builtin = builtin_town(name)) return generate_town(builtin->spec, builtin->seed);
  if (name.rfind("gen:", 0) == 0) {
    const std::uint64_t seed = parse_seed(name);
    return generate_town(generated_town_spec(seed), seed);
  }
  if (looks_like_path(name)) {
    if (!std::filesystem::is_regular_file(name)) {
      fail(ErrorCode::kIo, "town file '" + name + "' does not exist or is not a file");
    }
    return load_opendrive_file(name, options, warnings);
  }
  fail(ErrorCode::kInvalidArg, "unknown town '" + name + "': " + kValidNames);
}

RoadNetwork open_town(const std::string& name, const LoadOptions& options) {
  // A file is named by its base name, as the loader's messages name it.
  const bool file = !builtin_town(name) && name.rfind("gen:", 0) != 0;
  std::vector<std::string> warnings;
  odr::Document doc = town_document(name, options, &warnings);
  return RoadNetwork(std::move(doc), file ? std::filesystem::path(name).filename().string() : name,
                     std::move(warnings));
}

}  // namespace e2e::map
