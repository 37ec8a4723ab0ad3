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

}  // namespace cspace::detail
