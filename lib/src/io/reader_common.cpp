// SPDX-License-Identifier: MIT
// Shared pieces of the readers: numbers, vertex lists, located polygon errors.
#include "detail/reader.hpp"
#include "detail/scene_checks.hpp"
#include "detail/text.hpp"

namespace cspace::detail {

void fail_at(const std::string& path, std::size_t line, const Token& token,
             const std::string& message) {
  throw ParseError(path, line, token.column, message);
}

Decimal parse_number_text(std::string_view text) {
  Decimal d = Decimal::parse(text);
  if (!within_coordinate_range(d)) throw InvalidArgument(quoted(text) + " is too large: cspace takes numbers up to ±1e100");
  return d;
}

Decimal parse_number(const std::string& path, std::size_t line, const Token& token) {
  try {
    return parse_number_text(token.text);
  } catch (const InvalidArgument& e) {
    fail_at(path, line, token, e.what());
  }
}

void reject_blank(std::string_view text, const std::string& path) {
  if (is_blank(text)) throw ParseError(path, 1, 1, "file is empty");
}

Polygon parse_vertices(const std::string& path, const TokenLine& line, std::size_t first,
                       const std::string& what) {
  const std::size_t count = line.tokens.size() - std::min(first, line.tokens.size());
  if (count % 2 != 0) {
    fail_at(path, line.number, line.tokens.back(),
            what + " needs x y pairs, got an odd number (" + std::to_string(count) +
                ") of coordinates");
  }
  Polygon polygon;
  polygon.vertices.reserve(count / 2);
  for (std::size_t i = first; i + 1 < line.tokens.size(); i += 2) {
    polygon.vertices.push_back({parse_number(path, line.number, line.tokens[i]),
                                parse_number(path, line.number, line.tokens[i + 1])});
  }
  auto& v = polygon.vertices;
  if (v.size() > 1 && v.front() == v.back()) v.pop_back();
  return polygon;
}

void check_shape(const std::string& path, std::size_t line, const PolygonWithHoles& shape,
                 const std::string& name, const std::vector<std::vector<Token>>& vertex_tokens,
                 const Token& fallback) {
  const auto defect = find_defect(shape);
  if (!defect) return;
  const bool known = defect->ring < vertex_tokens.size();
  fail_at_defect(path, line, *defect, name, known ? vertex_tokens[defect->ring] : std::vector<Token>{}, fallback);
}

void fail_at_defect(const std::string& path, std::size_t line, const PolygonDefect& defect, const std::string& name,
                    const std::vector<Token>& ring_tokens, const Token& fallback) {
  // Point at the offending vertex; defects of the whole polygon point at its name.
  const bool whole = defect.kind == PolygonDefect::Kind::too_few_vertices ||
                     defect.kind == PolygonDefect::Kind::zero_area;
  const Token* at = &fallback;
  if (!whole && defect.vertex < ring_tokens.size()) at = &ring_tokens[defect.vertex];
  fail_at(path, line, *at, "polygon " + quoted(name) + " " + defect.message);
}

void check_placement_at(const std::string& path, std::size_t line, const Token& token,
                        const Scene& scene, const Placement& placement, const char* what) {
  if (auto message = placement_error(scene, placement, what)) fail_at(path, line, token, *message);
}

}  // namespace cspace::detail
