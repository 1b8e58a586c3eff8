// Our own rather than nlohmann-json: about twice its speed on the project's files, reading and
// writing, and a writer whose bytes stay as they are (campaign.json is compared as text); measured
// in docs/BENCHMARKS.md, "JSON: ours against nlohmann-json".
#include "core/data/json_text.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/base/error.hpp"

namespace e2e::data {

std::string json_quote(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          std::array<char, 8> buf{};
          std::snprintf(buf.data(), buf.size(), "\\u%04x", static_cast<unsigned>(c));
          out += buf.data();
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

void JsonObject::key(std::string_view k) {
  if (!body_.empty()) body_ += ", ";
  body_ += json_quote(k) + ": ";
}
JsonObject& JsonObject::add(std::string_view k, std::string_view v) {
  key(k);
  body_ += json_quote(v);
  return *this;
}
JsonObject& JsonObject::add(std::string_view k, double v) {
  key(k);
  body_ += json_number(v);
  return *this;
}
JsonObject& JsonObject::add(std::string_view k, std::int64_t v) {
  key(k);
  body_ += std::to_string(v);
  return *this;
}
JsonObject& JsonObject::add(std::string_view k, std::uint64_t v) {
  key(k);
  body_ += std::to_string(v);
  return *this;
}
JsonObject& JsonObject::add(std::string_view k, bool v) {
  key(k);
  body_ += v ? "true" : "false";
  return *this;
}
JsonObject& JsonObject::add_raw(std::string_view k, std::string_view json) {
  key(k);
  body_ += json;
  return *this;
}

namespace {

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : s_(text), source_(source) {}

  JsonValue document() {
    JsonValue v = value(0);
    skip_space();
    if (pos_ != s_.size()) bad("unexpected text after the JSON value");
    return v;
  }

 private:
  [[noreturn]] void bad(const std::string& what) const {
    std::size_t line = 1;
    for (std::size_t i = 0; i < pos_ && i < s_.size(); ++i) line += s_[i] == '\n' ? 1 : 0;
    fail(ErrorCode::kFormat, source_ + ":" + std::to_string(line) + ": " + what);
  }
  void skip_space() {
    while (pos_ < s_.size() &&
           (s_[pos_] == ' ' || s_[pos_] == '\n' || s_[pos_] == '\t' || s_[pos_] == '\r'))
      ++pos_;
  }
  bool take(char c) {
    skip_space();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!take(c)) bad(std::string("expected '") + c + "'");
  }
  bool literal(std::string_view word) {
    if (s_.substr(pos_, word.size()) != word) return false;
    pos_ += word.size();
    return true;
  }

  std::string string_body() {
    std::string out;
    while (true) {
      if (pos_ >= s_.size()) bad("unterminated string");
      const char c = s_[pos_++];
      if (c == '"') return out;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= s_.size()) bad("unterminated string");
      const char e = s_[pos_++];
      switch (e) {
        case 'n':
          out += '\n';
          break;
        case 't':
          out += '\t';
          break;
        case 'r':
          out += '\r';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'u': {
          unsigned code = hex4();
          // A character beyond the basic plane comes as a surrogate pair (RFC 8259 section 7):
          // one code point, four UTF-8 bytes, not two invalid three-byte sequences.
          if (code >= 0xD800 && code < 0xDC00) {
            if (pos_ + 2 > s_.size() || s_[pos_] != '\\' || s_[pos_ + 1] != 'u')
              bad("a \\u high surrogate without its low half");
            pos_ += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low >= 0xE000) bad("a \\u high surrogate without its low half");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          } else if (code >= 0xDC00 && code < 0xE000) {
            bad("a \\u low surrogate without its high half");
          }
          append_utf8(out, code);
          break;
        }
        default:
          out += e;
      }
    }
  }

  unsigned hex4() {
    if (pos_ + 4 > s_.size()) bad("short \\u escape");
    unsigned code = 0;
    const auto r = std::from_chars(s_.data() + pos_, s_.data() + pos_ + 4, code, 16);
    if (r.ptr != s_.data() + pos_ + 4) bad("bad \\u escape");
    pos_ += 4;
    return code;
  }

  static void append_utf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  JsonValue value(int depth) {
    if (depth > 64) bad("nested too deeply");
    skip_space();
    if (pos_ >= s_.size()) bad("unexpected end of the text");
    JsonValue v;
    const char c = s_[pos_];
    if (c == '{') {
      ++pos_;
      v.kind = JsonValue::Kind::kObject;
      if (take('}')) return v;
      do {
        skip_space();
        if (!take('"')) bad("expected a quoted key");
        std::string k = string_body();
        expect(':');
        v.members[k] = value(depth + 1);
      } while (take(','));
      expect('}');
    } else if (c == '[') {
      ++pos_;
      v.kind = JsonValue::Kind::kArray;
      if (take(']')) return v;
      do v.items.push_back(value(depth + 1));
      while (take(','));
      expect(']');
    } else if (c == '"') {
      ++pos_;
      v.kind = JsonValue::Kind::kString;
      v.text = string_body();
    } else if (literal("true")) {
      v.kind = JsonValue::Kind::kBool;
      v.boolean = true;
    } else if (literal("false")) {
      v.kind = JsonValue::Kind::kBool;
    } else if (literal("null")) {
      v.kind = JsonValue::Kind::kNull;
    } else {
      const std::size_t start = pos_;
      while (pos_ < s_.size() &&
             (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '-' ||
              s_[pos_] == '+' || s_[pos_] == '.' || s_[pos_] == 'e' || s_[pos_] == 'E'))
        ++pos_;
      if (pos_ == start) bad(std::string("unexpected character '") + c + "'");
      v.kind = JsonValue::Kind::kNumber;
      v.text = std::string(s_.substr(start, pos_ - start));
      double d = 0;
      const auto r = std::from_chars(v.text.data(), v.text.data() + v.text.size(), d);
      if (r.ec != std::errc() || r.ptr != v.text.data() + v.text.size())
        bad("bad number '" + v.text + "'");
    }
    return v;
  }

  std::string_view s_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

}  // namespace

const JsonValue& JsonValue::at(std::string_view key, const std::string& source) const {
  if (kind != Kind::kObject) fail(ErrorCode::kFormat, source + ": expected a JSON object");
  const auto it = members.find(key);
  if (it == members.end())
    fail(ErrorCode::kFormat, source + ": missing field '" + std::string(key) + "'");
  return it->second;
}

double JsonValue::as_double(const std::string& source) const {
  if (kind != Kind::kNumber) fail(ErrorCode::kFormat, source + ": expected a number");
  double d = 0;
  std::from_chars(text.data(), text.data() + text.size(), d);
  return d;
}

std::int64_t JsonValue::as_int(const std::string& source) const {
  std::int64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (kind != Kind::kNumber || r.ec != std::errc() || r.ptr != text.data() + text.size())
    fail(ErrorCode::kFormat, source + ": expected an integer, got '" + text + "'");
  return v;
}

int JsonValue::as_int_in(const std::string& source, int lo, int hi) const {
  const std::int64_t v = as_int(source);
  if (v < lo || v > hi)
    fail(ErrorCode::kFormat, source + ": expected an integer from " + std::to_string(lo) + " to " +
                                 std::to_string(hi) + ", got " + text);
  return static_cast<int>(v);
}

std::uint64_t JsonValue::as_uint64(const std::string& source) const {
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (kind != Kind::kNumber || r.ec != std::errc() || r.ptr != text.data() + text.size())
    fail(ErrorCode::kFormat, source + ": expected an unsigned integer, got '" + text + "'");
  return v;
}

const std::string& JsonValue::as_string(const std::string& source) const {
  if (kind != Kind::kString) fail(ErrorCode::kFormat, source + ": expected a string");
  return text;
}

JsonValue parse_json(std::string_view text, const std::string& source) {
  return Parser(text, source).document();
}

}  // namespace e2e::data
