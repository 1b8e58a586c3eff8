// libFuzzer target: any byte string through the data layer's JSON parser (meta.json, set.json,
// campaign.json), then every number of the tree through the typed accessors the readers use.
// The only acceptable failure is e2e::Error; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/base/error.hpp"
#include "core/data/json_text.hpp"

namespace {

void walk(const e2e::data::JsonValue& v) {
  using Kind = e2e::data::JsonValue::Kind;
  // The accessors each throw on their own; one failing must not hide the others.
  const auto quietly = [](auto&& f) {
    try {
      f();
    } catch (const e2e::Error&) {
    }
  };
  if (v.kind == Kind::kNumber) {
    quietly([&] { v.as_double("fuzz"); });
    quietly([&] { v.as_int("fuzz"); });
    quietly([&] { v.as_uint64("fuzz"); });
  }
  if (v.kind == Kind::kString) quietly([&] { v.as_string("fuzz"); });
  for (const auto& item : v.items) walk(item);
  // Not a structured binding: clang 14 cannot capture one in a lambda.
  for (const auto& member : v.members) {
    quietly([&] { v.at(member.first, "fuzz"); });
    walk(member.second);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const e2e::data::JsonValue v = e2e::data::parse_json(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    walk(v);
  } catch (const e2e::Error&) {
  }
  return 0;
}
