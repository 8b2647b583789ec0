#include "hil/dds/topic_names.h"

#include <stdexcept>

namespace moth::hil::dds {
namespace {

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string describe(char c) {
  if (c >= 0x21 && c <= 0x7e) return std::string("'") + c + "'";
  static const char kHex[] = "0123456789abcdef";
  const auto u = static_cast<unsigned char>(c);
  return std::string("byte 0x") + kHex[u >> 4] + kHex[u & 0xf];
}

std::string error_at(std::string_view name, std::size_t index, std::string_view expected,
                     std::string_view got) {
  return "ros topic name \"" + std::string(name) + "\": col " + std::to_string(index + 1) +
         ": expected " + std::string(expected) + ", got " + std::string(got);
}

}  // namespace

std::optional<std::string> ros_topic_name_error(std::string_view name) {
  if (name.empty()) return "ros topic name \"\": expected a name starting with '/', got nothing";
  if (name[0] != '/') {
    return error_at(name, 0, "'/' (a fully qualified name)", describe(name[0]));
  }
  if (name.size() == 1) return error_at(name, 1, "a token after '/'", "end of name");
  bool token_start = true;
  for (std::size_t i = 1; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '/') {
      if (token_start) return error_at(name, i, "a token (letter, digit or '_')", "'/'");
      token_start = true;
      continue;
    }
    if (token_start && is_digit(c)) {
      return error_at(name, i, "a token starting with a letter or '_'", describe(c));
    }
    if (!is_letter(c) && !is_digit(c) && c != '_') {
      return error_at(name, i, "a letter, digit, '_' or '/'", describe(c));
    }
    token_start = false;
  }
  if (token_start) return error_at(name, name.size() - 1, "a token after '/'", "end of name");
  return std::nullopt;
}

std::string dds_topic_name(std::string_view ros_name) {
  if (auto error = ros_topic_name_error(ros_name)) throw std::invalid_argument(*error);
  // The ROS name's leading '/' becomes the separator after the prefix.
  return "rt" + std::string(ros_name);
}

}  // namespace moth::hil::dds
