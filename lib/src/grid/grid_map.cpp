// SPDX-License-Identifier: MIT
// GridMap: construction, MovingAI and ASCII readers and writers.
#include <cspace/error.hpp>
#include <cspace/grid.hpp>
#include <cspace/scene_io.hpp>

#include "detail/lexer.hpp"
#include "detail/text.hpp"

#include <cctype>

namespace cspace {
namespace {

constexpr std::int64_t kMaxCells = std::int64_t{1} << 28;

// One character: 0 free, 1 blocked, -1 unknown.
int cell_kind(char c, bool ascii) {
  if (c == '.' || c == 'G') return 0;
  if (c == '@' || c == 'O' || c == 'T' || (ascii && c == '#')) return 1;
  return -1;
}

// Lines of the text with their numbers; a CR before the LF is dropped and a BOM skipped.
std::vector<std::pair<std::size_t, std::string_view>> raw_lines(std::string_view text) {
  text = detail::strip_bom(text);
  std::vector<std::pair<std::size_t, std::string_view>> lines;
  std::size_t pos = 0, number = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.emplace_back(++number, line);
    pos = end + 1;
  }
  return lines;
}

// Fills `map` from rows of characters; every row must hold exactly `width` known characters.
void fill_rows(GridMap& map, const std::vector<std::pair<std::size_t, std::string_view>>& rows, const std::string& path,
               bool ascii) {
  for (int y = 0; y < map.height(); ++y) {
    const auto& [number, row] = rows[static_cast<std::size_t>(y)];
    if (row.size() != static_cast<std::size_t>(map.width())) {
      throw ParseError(path, number, std::min(row.size(), static_cast<std::size_t>(map.width())) + 1,
                       "row " + std::to_string(y) + " has " + std::to_string(row.size()) + " cells; the map is " +
                           std::to_string(map.width()) + " wide");
    }
    for (int x = 0; x < map.width(); ++x) {
      const int kind = cell_kind(row[static_cast<std::size_t>(x)], ascii);
      if (kind < 0) {
        throw ParseError(path, number, static_cast<std::size_t>(x) + 1,
                         "unknown cell character " + detail::quoted(row.substr(static_cast<std::size_t>(x), 1)) +
                             (ascii ? " (expected . G free, # @ O T blocked)" : " (expected . G free, @ O T blocked)"));
      }
      if (kind == 1) map.set_blocked(x, y, true);
    }
  }
}

int header_number(const std::string& path, std::size_t line, std::string_view text, std::string_view key) {
  std::size_t i = 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  if (text.substr(i, key.size()) != key) {
    throw ParseError(path, line, i + 1, "expected '" + std::string(key) + " N'");
  }
  i += key.size();
  const std::size_t start = i;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  std::size_t digits = i;
  long value = 0;
  while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits])) && value <= kMaxCells) {
    value = value * 10 + (text[digits++] - '0');
  }
  std::size_t rest = digits;
  while (rest < text.size() && std::isspace(static_cast<unsigned char>(text[rest]))) ++rest;
  if (i == start || digits == i || rest != text.size() || value <= 0 || value > 1000000) {
    throw ParseError(path, line, start + 1, "'" + std::string(key) + "' needs a positive whole number (at most 1000000)");
  }
  return static_cast<int>(value);
}

}  // namespace

GridMap::GridMap(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || static_cast<std::int64_t>(width) * height > kMaxCells) {
    throw InvalidArgument("a grid needs a positive width and height and at most 2^28 cells, got " +
                          std::to_string(width) + " x " + std::to_string(height));
  }
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
}

void GridMap::set_blocked(int x, int y, bool blocked) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) {
    throw InvalidArgument("cell (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the grid");
  }
  cells_[static_cast<std::size_t>(y) * width_ + x] = blocked ? 1 : 0;
}

GridMap GridMap::parse_movingai(std::string_view text, const std::string& path) {
  if (detail::is_blank(text)) throw ParseError(path, 1, 1, "file is empty");
  const auto lines = raw_lines(text);
  auto line = [&](std::size_t i) -> const std::pair<std::size_t, std::string_view>& {
    if (i >= lines.size()) throw ParseError(path, lines.size(), 1, "the MovingAI header is cut short");
    return lines[i];
  };
  {
    std::string_view type = line(0).second;
    while (!type.empty() && std::isspace(static_cast<unsigned char>(type.back()))) type.remove_suffix(1);
    if (type != "type octile") throw ParseError(path, 1, 1, "expected the MovingAI header 'type octile'");
  }
  const int height = header_number(path, line(1).first, line(1).second, "height");
  const int width = header_number(path, line(2).first, line(2).second, "width");
  {
    std::string_view map = line(3).second;
    while (!map.empty() && std::isspace(static_cast<unsigned char>(map.back()))) map.remove_suffix(1);
    if (map != "map") throw ParseError(path, line(3).first, 1, "expected 'map' after the height and width");
  }
  std::vector<std::pair<std::size_t, std::string_view>> rows(lines.begin() + 4, lines.end());
  // Trailing empty lines are allowed; missing rows are not.
  while (rows.size() > static_cast<std::size_t>(height) && rows.back().second.empty()) rows.pop_back();
  if (rows.size() < static_cast<std::size_t>(height)) {
    throw ParseError(path, lines.back().first, 1,
                     "the map has " + std::to_string(rows.size()) + " rows; its header says " + std::to_string(height));
  }
  if (rows.size() > static_cast<std::size_t>(height)) {
    throw ParseError(path, rows[static_cast<std::size_t>(height)].first, 1,
                     "more rows than the header's height " + std::to_string(height));
  }
  if (static_cast<std::int64_t>(width) * height > kMaxCells) {
    throw ParseError(path, 2, 1, "the map is too large (more than 2^28 cells)");
  }
  GridMap map(width, height);
  fill_rows(map, rows, path, false);
  return map;
}

GridMap GridMap::parse_ascii(std::string_view text, const std::string& path) {
  if (detail::is_blank(text)) throw ParseError(path, 1, 1, "file is empty");
  auto rows = raw_lines(text);
  while (!rows.empty() && rows.back().second.empty()) rows.pop_back();
  const std::size_t width = rows.front().second.size();
  if (width == 0) throw ParseError(path, 1, 1, "the first row is empty");
  if (static_cast<std::int64_t>(width) * static_cast<std::int64_t>(rows.size()) > kMaxCells) {
    throw ParseError(path, 1, 1, "the map is too large (more than 2^28 cells)");
  }
  GridMap map(static_cast<int>(width), static_cast<int>(rows.size()));
  fill_rows(map, rows, path, true);
  return map;
}

GridMap GridMap::read(const std::string& path) {
  const std::string text = read_text_file(path);
  const bool movingai = path.size() >= 4 && path.compare(path.size() - 4, 4, ".map") == 0;
  return movingai ? parse_movingai(text, path) : parse_ascii(text, path);
}

std::string GridMap::to_ascii() const {
  std::string out;
  out.reserve(static_cast<std::size_t>(width_ + 1) * static_cast<std::size_t>(height_));
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) out += free(x, y) ? '.' : '@';
    out += '\n';
  }
  return out;
}

std::string GridMap::to_movingai() const {
  return "type octile\nheight " + std::to_string(height_) + "\nwidth " + std::to_string(width_) + "\nmap\n" +
         to_ascii();
}

}  // namespace cspace
