#pragma once
// The small JSON the data layer writes and reads back (meta.json, campaign.json, set.json,
// statistics): a writer that builds text, and a parser into a tree that keeps each number's text so
// 64-bit seeds survive exactly.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace e2e::data {

// `s` as a JSON string literal, quotes included.
std::string json_quote(std::string_view s);
// A finite double as the shortest text that reads back the same; non-finite values become null.
std::string json_number(double v);

// Builds one JSON object: add() in order, then str().
class JsonObject {
 public:
  JsonObject& add(std::string_view key, std::string_view text_value);  // a string
  JsonObject& add(std::string_view key, const char* text_value) {
    return add(key, std::string_view(text_value));
  }
  JsonObject& add(std::string_view key, double v);
  JsonObject& add(std::string_view key, std::int64_t v);
  JsonObject& add(std::string_view key, std::uint64_t v);
  JsonObject& add(std::string_view key, int v) { return add(key, std::int64_t{v}); }
  JsonObject& add(std::string_view key, bool v);
  JsonObject& add_raw(std::string_view key, std::string_view json);  // already JSON
  std::string str() const { return "{" + body_ + "}"; }

 private:
  void key(std::string_view k);
  std::string body_;
};

struct JsonValue {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  bool boolean = false;
  std::string text;  // a string's value, or a number's literal
  std::vector<JsonValue> items;
  std::map<std::string, JsonValue, std::less<>> members;

  // Member access; Error(kFormat) "<source>: missing field 'key'" or of the wrong kind.
  const JsonValue& at(std::string_view key, const std::string& source) const;
  bool has(std::string_view key) const { return members.find(key) != members.end(); }
  double as_double(const std::string& source) const;
  std::int64_t as_int(const std::string& source) const;
  // An integer in [lo, hi]: a field read into an int must not wrap around.
  int as_int_in(const std::string& source, int lo, int hi) const;
  std::uint64_t as_uint64(const std::string& source) const;
  const std::string& as_string(const std::string& source) const;
};

// Error(kFormat) "<source>:<line>: ..." for text that is not JSON.
JsonValue parse_json(std::string_view text, const std::string& source);

}  // namespace e2e::data
