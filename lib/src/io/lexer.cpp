// SPDX-License-Identifier: MIT
// Line and token splitting for the text readers.
#include "detail/lexer.hpp"

#include <algorithm>

namespace cspace::detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

}  // namespace

std::string_view strip_bom(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  return text;
}

bool is_blank(std::string_view text) {
  for (char c : strip_bom(text)) {
    if (!is_space(c) && c != '\n') return false;
  }
  return true;
}

LineLexer::LineLexer(std::string_view text, bool hash_comments)
    : text_(strip_bom(text)), hash_comments_(hash_comments) {}

bool LineLexer::next(TokenLine& line) {
  while (pos_ < text_.size()) {
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    std::string_view content = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_number_;
    if (hash_comments_) content = content.substr(0, content.find('#'));
    line.number = line_number_;
    line.tokens.clear();
    std::size_t i = 0;
    while (i < content.size()) {
      while (i < content.size() && is_space(content[i])) ++i;
      const std::size_t start = i;
      while (i < content.size() && !is_space(content[i])) ++i;
      if (i > start) line.tokens.push_back({content.substr(start, i - start), start + 1});
    }
    if (!line.tokens.empty()) return true;
  }
  return false;
}

}  // namespace cspace::detail
