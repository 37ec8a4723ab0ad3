// SPDX-License-Identifier: MIT
// WKT reader: the text is cut into geometries here (for positions), and each geometry is read by
// Boost.Geometry into points whose coordinates are exact Decimals.
#include <cspace/scene_io.hpp>

#include "detail/reader.hpp"
#include "detail/text.hpp"

#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/register/point.hpp>
#include <boost/geometry/io/wkt/read.hpp>

#include <cctype>

BOOST_GEOMETRY_REGISTER_POINT_2D(cspace::ExactPoint2, cspace::Decimal, cs::cartesian, x, y)

namespace boost::geometry::detail {
// Boost.Geometry converts coordinate text through this hook; parsing into Decimal keeps the
// exact value instead of rounding through double.
template <>
struct coordinate_cast<cspace::Decimal> {
  static cspace::Decimal apply(const std::string& source) { return cspace::detail::parse_number_text(source); }
};
}  // namespace boost::geometry::detail

namespace cspace {
namespace {

namespace bg = boost::geometry;
using WktPolygon = bg::model::polygon<ExactPoint2, /*ClockWise=*/false, /*Closed=*/true>;
using WktMultiPolygon = bg::model::multi_polygon<WktPolygon>;

// Positions of byte offsets in the original text, for messages.
class Positions {
 public:
  explicit Positions(std::string_view text) : text_(text) {}
  std::pair<std::size_t, std::size_t> at(std::size_t offset) const {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    return {line, column};
  }

 private:
  std::string_view text_;
};

struct Geometry {
  std::string_view text;  // keyword through the closing parenthesis
  std::size_t offset;     // of the keyword in the text
  std::string keyword;    // upper case
};

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

Polygon to_polygon(const bg::model::ring<ExactPoint2, false, true>& ring) {
  Polygon p{std::vector<ExactPoint2>(ring.begin(), ring.end())};
  if (p.vertices.size() > 1 && p.vertices.front() == p.vertices.back()) p.vertices.pop_back();
  return p;
}

PolygonWithHoles to_shape(const WktPolygon& wkt) {
  PolygonWithHoles shape{to_polygon(wkt.outer()), {}};
  for (const auto& inner : wkt.inners()) shape.holes.push_back(to_polygon(inner));
  return shape;
}

class WktParser {
 public:
  WktParser(std::string_view text, const std::string& path)
      : text_(text), path_(path), positions_(text) {}

  Scene run() {
    std::size_t i = text_.size() - detail::strip_bom(text_).size();
    while (true) {
      while (i < text_.size() && is_space(text_[i])) ++i;
      if (i >= text_.size()) break;
      read_geometry(next_geometry(i));
    }
    if (scene_.obstacles.empty()) fail(0, "no POLYGON or MULTIPOLYGON in the file");
    return std::move(scene_);
  }

 private:
  [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
    const auto [line, column] = positions_.at(offset);
    throw ParseError(path_, line, column, message);
  }

  // Cuts the geometry starting at `i` (keyword, then EMPTY or a balanced parenthesis group).
  Geometry next_geometry(std::size_t& i) const {
    const std::size_t start = i;
    std::string keyword;
    while (i < text_.size() && std::isalpha(static_cast<unsigned char>(text_[i]))) {
      keyword.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(text_[i++]))));
    }
    if (keyword.empty()) {
      fail(start, "expected a WKT geometry keyword, got " + detail::quoted(text_.substr(start, 1)));
    }
    if (keyword != "POLYGON" && keyword != "MULTIPOLYGON") {
      fail(start, "unsupported WKT geometry " + detail::quoted(keyword) +
                      "; expected POLYGON or MULTIPOLYGON");
    }
    while (i < text_.size() && is_space(text_[i])) ++i;
    if (text_.substr(i, 5) == "EMPTY" || text_.substr(i, 5) == "empty") {
      i += 5;
      return {text_.substr(start, i - start), start, keyword};
    }
    if (i >= text_.size() || text_[i] != '(') fail(i, "expected '(' after " + keyword);
    int depth = 0;
    for (; i < text_.size(); ++i) {
      if (text_[i] == '(') ++depth;
      if (text_[i] == ')' && --depth == 0) {
        ++i;
        return {text_.substr(start, i - start), start, keyword};
      }
    }
    fail(start, keyword + " has unbalanced parentheses");
  }

  // Boost's messages read "MESSAGE at 'TOKEN' in 'WKT'": keep MESSAGE, locate TOKEN.
  [[noreturn]] void fail_from_boost(const Geometry& g, const std::string& what) const {
    std::string message = what.substr(0, what.rfind(" in '"));
    std::size_t offset = g.offset;
    const std::size_t at = message.rfind(" at '");
    if (at != std::string::npos) {
      const std::string token = message.substr(at + 5, message.size() - at - 6);
      const std::size_t found = g.text.find(token);
      if (found != std::string_view::npos) offset = g.offset + found;
      message = message.substr(0, at);
    }
    if (message.empty()) message = "invalid WKT";
    fail(offset, message);
  }

  void read_geometry(const Geometry& g) {
    std::vector<PolygonWithHoles> shapes;
    try {
      // Boost's tokenizer separates on spaces only: turn other whitespace into spaces, which
      // keeps offsets for error positions.
      std::string wkt(g.text);
      for (char& c : wkt) {
        if (is_space(c)) c = ' ';
      }
      if (g.keyword == "POLYGON") {
        WktPolygon polygon;
        bg::read_wkt(wkt, polygon);
        if (!polygon.outer().empty()) shapes.push_back(to_shape(polygon));
      } else {
        WktMultiPolygon multi;
        bg::read_wkt(wkt, multi);
        for (const WktPolygon& p : multi) shapes.push_back(to_shape(p));
      }
    } catch (const bg::read_wkt_exception& e) {
      fail_from_boost(g, e.what());
    }
    for (PolygonWithHoles& shape : shapes) {
      const std::string name = "P" + std::to_string(scene_.obstacles.size() + 1);
      if (auto defect = find_defect(shape)) {
        fail(g.offset, "polygon " + name + " " + defect->message);
      }
      scene_.obstacles.push_back({name, std::move(shape)});
    }
  }

  std::string_view text_;
  const std::string& path_;
  Positions positions_;
  Scene scene_;
};

}  // namespace

Scene parse_wkt(std::string_view text, const std::string& path) {
  detail::reject_blank(text, path);
  return WktParser(text, path).run();
}

}  // namespace cspace
