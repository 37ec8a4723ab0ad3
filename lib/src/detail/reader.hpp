// SPDX-License-Identifier: MIT
// Private: helpers shared by the scene, WKT and poly readers.
#pragma once

#include <cspace/error.hpp>
#include <cspace/polygon.hpp>
#include <cspace/scene.hpp>

#include "detail/lexer.hpp"

#include <string>
#include <vector>

namespace cspace::detail {

/// Throws ParseError at `token`.
[[noreturn]] void fail_at(const std::string& path, std::size_t line, const Token& token,
                          const std::string& message);
/// The number in `text`: a finite decimal within ±1e100 (within_coordinate_range()), or
/// InvalidArgument naming the text.
Decimal parse_number_text(std::string_view text);
/// The number in `token`; ParseError at the token when parse_number_text() refuses it.
Decimal parse_number(const std::string& path, std::size_t line, const Token& token);
/// Throws ParseError at 1:1 "file is empty" when `text` holds nothing but whitespace.
void reject_blank(std::string_view text, const std::string& path);

/// The vertices of `tokens` (x y pairs); a closing vertex equal to the first is dropped.
/// ParseError on an odd count or a bad number.
Polygon parse_vertices(const std::string& path, const TokenLine& line, std::size_t first,
                       const std::string& what);
/// Throws ParseError for the first defect of `shape`, at the token of the offending vertex
/// (`vertex_tokens[ring][vertex]` when known, else `fallback`).
void check_shape(const std::string& path, std::size_t line, const PolygonWithHoles& shape,
                 const std::string& name, const std::vector<std::vector<Token>>& vertex_tokens,
                 const Token& fallback);

/// Throws ParseError for `defect` of the polygon `name` at the token of its vertex among
/// `ring_tokens` (the offending ring's vertex tokens), or at `fallback`.
[[noreturn]] void fail_at_defect(const std::string& path, std::size_t line, const PolygonDefect& defect,
                                 const std::string& name, const std::vector<Token>& ring_tokens,
                                 const Token& fallback);

/// Throws ParseError at `token` when the placement is not in the scene's free region.
void check_placement_at(const std::string& path, std::size_t line, const Token& token,
                        const Scene& scene, const Placement& placement, const char* what);

}  // namespace cspace::detail
