// SPDX-License-Identifier: MIT
// Text helpers for messages.
#include "detail/text.hpp"

#include <cstdio>

namespace cspace::detail {

std::string quoted(std::string_view text) {
  constexpr std::size_t kShown = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c >= 0x7f || c == '\\') {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > kShown) out += "...' (" + std::to_string(text.size()) + " bytes)";
  else out += "'";
  return out;
}

CodePoint decode_utf8(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return {b0, 1};
  std::size_t length = 0;
  char32_t value = 0, minimum = 0;
  if ((b0 & 0xE0) == 0xC0) length = 2, value = b0 & 0x1F, minimum = 0x80;
  else if ((b0 & 0xF0) == 0xE0) length = 3, value = b0 & 0x0F, minimum = 0x800;
  else if ((b0 & 0xF8) == 0xF0) length = 4, value = b0 & 0x07, minimum = 0x10000;
  else return {};
  if (i + length > text.size()) return {};
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return {};
    value = (value << 6) | (byte(i + k) & 0x3F);
  }
  if (value < minimum || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) return {};
  return {value, length};
}

std::string name_problem(std::string_view name) {
  if (name.empty()) return "must not be empty";
  for (std::size_t i = 0; i < name.size();) {
    const CodePoint c = decode_utf8(name, i);
    const std::string at = " at byte " + std::to_string(i + 1);
    if (c.length == 0) return "is not valid UTF-8" + at;
    // Control characters (C0, DEL, C1), Unicode's White_Space, and the invisible format
    // characters that look like nothing (zero-width space and joiners, word joiner, BOM).
    const char32_t v = c.value;
    const bool control = v < 0x20 || v == 0x7F || (v >= 0x80 && v <= 0x9F);
    const bool space = v == 0x20 || v == 0xA0 || v == 0x1680 || (v >= 0x2000 && v <= 0x200A) || v == 0x2028 ||
                       v == 0x2029 || v == 0x202F || v == 0x205F || v == 0x3000;
    const bool invisible = (v >= 0x200B && v <= 0x200D) || v == 0x2060 || v == 0xFEFF;
    if (v == ' ' || v == '\t') return "must not contain whitespace";
    if (control || space || invisible) return "has a control, space or invisible character" + at;
    if (c.value == '#') return "must not contain '#' (it starts a comment)";
    i += c.length;
  }
  return {};
}

}  // namespace cspace::detail
