#pragma once
// Typed, checked access to the attributes of an XML element, with error messages that name the
// source, the line, the element and the attribute ("Town01.xodr:12: <geometry> attribute 'length'
// is not a number: \"abc\""). Line numbers come from pugixml's node offsets.
#include <pugixml.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace e2e::map {

class XmlFields {
 public:
  XmlFields(std::string_view text, std::string source_name);

  const std::string& source_name() const { return source_name_; }
  // The 1-based line of a byte offset into the text.
  int line_at(std::ptrdiff_t offset) const;
  int line_of(const pugi::xml_node& node) const { return line_at(node.offset_debug()); }

  // Error(kFormat) "<source>:<line>: <element> <what>".
  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const;

  // Required attributes fail when missing; optional ones return the fallback when missing but
  // still fail when present and malformed.
  std::string text(const pugi::xml_node& node, const char* name) const;
  std::string text_or(const pugi::xml_node& node, const char* name, const char* fallback) const;
  double number(const pugi::xml_node& node, const char* name) const;
  double number_or(const pugi::xml_node& node, const char* name, double fallback) const;
  int integer(const pugi::xml_node& node, const char* name) const;
  std::uint32_t count_or(const pugi::xml_node& node, const char* name,
                         std::uint32_t fallback) const;
  bool flag_or(const pugi::xml_node& node, const char* name, bool fallback) const;

 private:
  pugi::xml_attribute require(const pugi::xml_node& node, const char* name) const;
  double parse_number(const pugi::xml_node& node, const pugi::xml_attribute& attr) const;

  std::string source_name_;
  std::vector<std::ptrdiff_t> line_starts_;
};

// "<name>" of an element, for messages.
std::string element_label(const pugi::xml_node& node);

}  // namespace e2e::map
