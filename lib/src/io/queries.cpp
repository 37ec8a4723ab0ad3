// SPDX-License-Identifier: MIT
// Query files: one `sx sy gx gy` a line.
#include <cspace/scene_io.hpp>

#include "detail/lexer.hpp"
#include "detail/reader.hpp"

namespace cspace {

std::vector<PointQuery> parse_point_queries(std::string_view text, const std::string& path) {
  std::vector<PointQuery> queries;
  detail::LineLexer lexer(detail::strip_bom(text));
  detail::TokenLine line;
  while (lexer.next(line)) {
    if (line.tokens.size() != 4) {
      const detail::Token& at = line.tokens.size() > 4 ? line.tokens[4] : line.tokens.back();
      detail::fail_at(path, line.number, at,
                      "expected four numbers 'sx sy gx gy', got " + std::to_string(line.tokens.size()));
    }
    PointQuery q;
    q.start = {detail::parse_number(path, line.number, line.tokens[0]), detail::parse_number(path, line.number, line.tokens[1])};
    q.goal = {detail::parse_number(path, line.number, line.tokens[2]), detail::parse_number(path, line.number, line.tokens[3])};
    q.source = {path, line.number, line.tokens[0].column};
    queries.push_back(std::move(q));
  }
  return queries;
}

std::vector<PointQuery> read_point_queries(const std::string& path) { return parse_point_queries(read_text_file(path), path); }

}  // namespace cspace
