// SPDX-License-Identifier: MIT
// Reader for `.poly` maps of the any-angle benchmarks.
#include <cspace/scene_io.hpp>

#include "detail/reader.hpp"

#include <limits>

namespace cspace {
namespace {

using detail::fail_at;
using detail::Token;
using detail::TokenLine;

std::size_t parse_count(const std::string& path, const TokenLine& line, const Token& token) {
  const Decimal d = detail::parse_number(path, line.number, token);
  // A count is a non-negative integer small enough to index with.
  if (d.sign() < 0 || d.exponent() < 0 || d > Decimal(std::numeric_limits<std::int32_t>::max())) {
    fail_at(path, line.number, token, "expected a count (a non-negative integer), got '" +
                                          std::string(token.text) + "'");
  }
  return static_cast<std::size_t>(d.to_double());
}

}  // namespace

Scene parse_poly(std::string_view text, const std::string& path) {
  detail::reject_blank(text, path);
  detail::LineLexer lexer(text);
  TokenLine line;
  if (!lexer.next(line)) throw ParseError(path, 1, 1, "file has only comments");
  if (line.tokens.size() != 2 || line.tokens[0].text != "polygon" || line.tokens[1].text != "1") {
    fail_at(path, line.number, line.tokens[0], "expected the header 'polygon 1'");
  }
  if (!lexer.next(line)) {
    throw ParseError(path, lexer.last_line(), 1, "expected the counts 'E O' after the header");
  }
  if (line.tokens.size() != 2) {
    fail_at(path, line.number, line.tokens[0],
            "expected two counts 'E O' (enclosures, obstacles), got " +
                std::to_string(line.tokens.size()) + " tokens");
  }
  const std::size_t enclosures = parse_count(path, line, line.tokens[0]);
  const std::size_t obstacles = parse_count(path, line, line.tokens[1]);
  const std::size_t counts_line = line.number;

  Scene scene;
  for (std::size_t k = 0; k < enclosures + obstacles; ++k) {
    if (!lexer.next(line)) {
      throw ParseError(path, lexer.last_line(), 1,
                       "the counts on line " + std::to_string(counts_line) + " announce " +
                           std::to_string(enclosures + obstacles) + " polygons, but the file has " +
                           std::to_string(k));
    }
    const std::size_t n = parse_count(path, line, line.tokens[0]);
    if (line.tokens.size() != 2 * n + 1) {
      fail_at(path, line.number, line.tokens[0],
              "polygon count " + std::to_string(n) + " needs " + std::to_string(2 * n) +
                  " coordinates, the line has " + std::to_string(line.tokens.size() - 1));
    }
    const bool is_enclosure = k < enclosures;
    const std::string name = is_enclosure ? "enclosure " + std::to_string(k + 1)
                                          : "O" + std::to_string(k - enclosures + 1);
    PolygonWithHoles shape{detail::parse_vertices(path, line, 1, "a polygon"), {}};
    std::vector<Token> vertex_tokens;
    for (std::size_t i = 1; i < line.tokens.size(); i += 2) vertex_tokens.push_back(line.tokens[i]);
    detail::check_shape(path, line.number, shape, name, {vertex_tokens}, line.tokens[0]);
    // Enclosures are kept counter-clockwise and obstacles clockwise, as the format defines,
    // whatever the file's own order.
    if (is_counterclockwise(shape.outer) != is_enclosure) shape.outer = reversed(shape.outer);
    if (is_enclosure) {
      scene.enclosures.push_back(std::move(shape.outer));
    } else {
      scene.obstacles.push_back({name, std::move(shape)});
    }
  }
  if (lexer.next(line)) {
    fail_at(path, line.number, line.tokens[0],
            "more polygons than the counts on line " + std::to_string(counts_line) + " announce (" +
                std::to_string(enclosures) + " enclosures, " + std::to_string(obstacles) +
                " obstacles)");
  }
  return scene;
}

}  // namespace cspace
