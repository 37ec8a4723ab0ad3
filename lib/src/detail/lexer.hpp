// SPDX-License-Identifier: MIT
// Private: splitting text files into lines of whitespace-separated tokens with positions.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace cspace::detail {

/// A token and its 1-based byte column on its line.
struct Token {
  std::string_view text;
  std::size_t column = 1;
};

/// One line with at least one token.
struct TokenLine {
  std::size_t number = 0;  // 1-based line number
  std::vector<Token> tokens;
};

/// The text without a leading UTF-8 byte-order mark.
std::string_view strip_bom(std::string_view text);
/// True when the text (after a byte-order mark) holds only whitespace.
bool is_blank(std::string_view text);

/// Reads lines of tokens. Lines end at '\n' (a '\r' before it is whitespace, so CRLF files
/// read the same); spaces, tabs, '\r', '\v' and '\f' separate tokens; with `hash_comments`
/// a '#' starts a comment to the end of the line. Lines without tokens are skipped.
class LineLexer {
 public:
  explicit LineLexer(std::string_view text, bool hash_comments = true);
  /// The next line with tokens, or false at the end of the text.
  bool next(TokenLine& line);
  /// Number of the last line read (or 1 before the first), e.g. for "unexpected end" errors.
  std::size_t last_line() const noexcept { return line_number_ == 0 ? 1 : line_number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_number_ = 0;
  bool hash_comments_;
};

}  // namespace cspace::detail
