// SPDX-License-Identifier: MIT
// MovingAI scenario files.
#include <cspace/error.hpp>
#include <cspace/grid.hpp>

#include "detail/reader.hpp"

#include <cmath>

namespace cspace {
namespace {

int whole(const std::string& path, const detail::TokenLine& line, std::size_t i, const char* what) {
  const Decimal d = detail::parse_number(path, line.number, line.tokens[i]);
  if (d.sign() < 0 || d.exponent() < 0 || d > Decimal(1000000)) {
    detail::fail_at(path, line.number, line.tokens[i],
                    std::string(what) + " must be a whole number from 0 to 1000000, got '" +
                        std::string(line.tokens[i].text) + "'");
  }
  return static_cast<int>(d.to_double());
}

}  // namespace

std::vector<Scenario> parse_scenarios(std::string_view text, const std::string& path) {
  detail::reject_blank(text, path);
  detail::LineLexer lexer(text, /*hash_comments=*/false);
  detail::TokenLine line;
  lexer.next(line);
  if (line.tokens.size() != 2 || line.tokens[0].text != "version") {
    detail::fail_at(path, line.number, line.tokens[0], "expected the header 'version 1'");
  }
  std::vector<Scenario> out;
  while (lexer.next(line)) {
    if (line.tokens.size() != 9) {
      detail::fail_at(path, line.number, line.tokens[0],
                      "a scenario has 9 fields (bucket map width height sx sy gx gy optimal), got " +
                          std::to_string(line.tokens.size()));
    }
    Scenario s;
    s.line = line.number;
    s.bucket = whole(path, line, 0, "the bucket");
    s.map = std::string(line.tokens[1].text);
    s.width = whole(path, line, 2, "the map width");
    s.height = whole(path, line, 3, "the map height");
    s.start = {whole(path, line, 4, "start x"), whole(path, line, 5, "start y")};
    s.goal = {whole(path, line, 6, "goal x"), whole(path, line, 7, "goal y")};
    const Decimal optimal = detail::parse_number(path, line.number, line.tokens[8]);
    if (optimal.sign() < 0) detail::fail_at(path, line.number, line.tokens[8], "the optimal length cannot be negative");
    s.optimal = optimal.to_double();
    for (const auto& [cell, i, what] : {std::tuple{s.start, 4u, "start"}, std::tuple{s.goal, 6u, "goal"}}) {
      if (cell.x >= s.width || cell.y >= s.height) {
        detail::fail_at(path, line.number, line.tokens[i],
                        std::string(what) + " (" + std::to_string(cell.x) + ", " + std::to_string(cell.y) +
                            ") is outside the " + std::to_string(s.width) + " x " + std::to_string(s.height) + " map");
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

void check_scenarios(const std::vector<Scenario>& scenarios, const GridMap& map, const std::string& scen_path,
                     const std::string& map_path) {
  for (const Scenario& s : scenarios) {
    if (s.width != map.width() || s.height != map.height()) {
      throw ParseError(scen_path, s.line, 1,
                       "the scenario names a " + std::to_string(s.width) + " x " + std::to_string(s.height) +
                           " map, but " + map_path + " is " + std::to_string(map.width()) + " x " +
                           std::to_string(map.height()));
    }
  }
}

}  // namespace cspace
