// SPDX-License-Identifier: MIT
// Private text helpers shared by the readers and error messages.
#pragma once

#include <string>
#include <string_view>

namespace cspace::detail {

/// Decodes the UTF-8 sequence at text[i]: its code point and length, or length 0 when the bytes
/// there are not a valid, shortest encoding of a Unicode scalar value (no surrogates, at most
/// U+10FFFF).
struct CodePoint {
  char32_t value = 0;
  std::size_t length = 0;
};
CodePoint decode_utf8(std::string_view text, std::size_t i);

/// What is wrong with a name (of an obstacle or a robot), or "" when it is fine: it must be
/// non-empty valid UTF-8 without whitespace, '#' or control characters (C0, DEL, C1). The
/// readers and validate(Scene) both use it, so files and code-built scenes take the same names.
std::string name_problem(std::string_view name);

/// `'text'` for an error message: control and non-ASCII bytes as \xNN, long text cut to its
/// first 40 bytes with the full length noted.
std::string quoted(std::string_view text);

}  // namespace cspace::detail
