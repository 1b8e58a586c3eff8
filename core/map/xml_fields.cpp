#include "core/map/xml_fields.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "core/base/error.hpp"

namespace e2e::map {
namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() &&
         (s.front() == ' ' || s.front() == '\t' || s.front() == '\n' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() &&
         (s.back() == ' ' || s.back() == '\t' || s.back() == '\n' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// Messages quote what the file said, but never a whole fuzzed megabyte of it.
std::string quoted(std::string_view value) {
  constexpr std::size_t kMax = 40;
  std::string out = "\"";
  out += value.substr(0, kMax);
  if (value.size() > kMax) out += "...";
  out += "\"";
  return out;
}

}  // namespace

std::string element_label(const pugi::xml_node& node) {
  return std::string("<") + node.name() + ">";
}

XmlFields::XmlFields(std::string_view text, std::string source_name)
    : source_name_(std::move(source_name)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_starts_.push_back(static_cast<std::ptrdiff_t>(i + 1));
}

int XmlFields::line_at(std::ptrdiff_t offset) const {
  if (offset < 0) return 0;
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  return static_cast<int>(it - line_starts_.begin());
}

void XmlFields::fail(const pugi::xml_node& node, const std::string& what) const {
  e2e::fail(ErrorCode::kFormat, source_name_ + ":" + std::to_string(line_of(node)) + ": " +
                                    element_label(node) + " " + what);
}

pugi::xml_attribute XmlFields::require(const pugi::xml_node& node, const char* name) const {
  pugi::xml_attribute attr = node.attribute(name);
  if (!attr) fail(node, std::string("is missing attribute '") + name + "'");
  return attr;
}

double XmlFields::parse_number(const pugi::xml_node& node, const pugi::xml_attribute& attr) const {
  std::string_view raw = attr.value();
  std::string_view s = trimmed(raw);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size())
    fail(node, std::string("attribute '") + attr.name() + "' is not a number: " + quoted(raw));
  if (!std::isfinite(value))
    fail(node, std::string("attribute '") + attr.name() + "' is not finite: " + quoted(raw));
  return value;
}

std::string XmlFields::text(const pugi::xml_node& node, const char* name) const {
  return require(node, name).value();
}

std::string XmlFields::text_or(const pugi::xml_node& node, const char* name,
                               const char* fallback) const {
  pugi::xml_attribute attr = node.attribute(name);
  return attr ? attr.value() : fallback;
}

double XmlFields::number(const pugi::xml_node& node, const char* name) const {
  return parse_number(node, require(node, name));
}

double XmlFields::number_or(const pugi::xml_node& node, const char* name, double fallback) const {
  pugi::xml_attribute attr = node.attribute(name);
  return attr ? parse_number(node, attr) : fallback;
}

int XmlFields::integer(const pugi::xml_node& node, const char* name) const {
  pugi::xml_attribute attr = require(node, name);
  std::string_view raw = attr.value();
  std::string_view s = trimmed(raw);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  int value = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size())
    fail(node, std::string("attribute '") + name + "' is not an integer: " + quoted(raw));
  return value;
}

std::uint32_t XmlFields::count_or(const pugi::xml_node& node, const char* name,
                                  std::uint32_t fallback) const {
  pugi::xml_attribute attr = node.attribute(name);
  if (!attr) return fallback;
  std::string_view raw = attr.value();
  std::string_view s = trimmed(raw);
  std::uint32_t value = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size())
    fail(node,
         std::string("attribute '") + name + "' is not a non-negative integer: " + quoted(raw));
  return value;
}

bool XmlFields::flag_or(const pugi::xml_node& node, const char* name, bool fallback) const {
  pugi::xml_attribute attr = node.attribute(name);
  if (!attr) return fallback;
  std::string_view s = trimmed(attr.value());
  if (s == "yes" || s == "true" || s == "1") return true;
  if (s == "no" || s == "false" || s == "0") return false;
  fail(node, std::string("attribute '") + name + "' is not yes/no: " + quoted(attr.value()));
}

}  // namespace e2e::map
