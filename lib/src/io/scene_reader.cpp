// SPDX-License-Identifier: MIT
// The `.scene` reader: one statement a line, every problem reported at its token.
#include <cspace/scene_io.hpp>

#include "detail/reader.hpp"
#include "detail/text.hpp"
#include "geometry/defects.hpp"

#include <tuple>
#include <unordered_map>

namespace cspace {
namespace {

using detail::fail_at;
using detail::Token;
using detail::TokenLine;

constexpr const char* kStatements =
    "bounds, obstacle, rect, hole, enclosure, robot, start, goal, chain, link, chain-start or chain-goal";

class SceneParser {
 public:
  SceneParser(const std::string& path, const ReadOptions& options) : path_(path), options_(options) {}

  void statement(const TokenLine& line) {
    line_ = &line;
    const std::string_view keyword = line.tokens[0].text;
    if (keyword == "bounds") return bounds();
    if (keyword == "obstacle") return obstacle();
    if (keyword == "rect") return rect();
    if (keyword == "hole") return hole();
    if (keyword == "enclosure") return enclosure();
    if (keyword == "robot") return robot();
    if (keyword == "start") return placement(scene_.start, start_);
    if (keyword == "goal") return placement(scene_.goal, goal_);
    if (keyword == "chain") return chain();
    if (keyword == "link") return link();
    if (keyword == "chain-start") return joints(chain_start_, true);
    if (keyword == "chain-goal") return joints(chain_goal_, false);
    fail(line.tokens[0], "unknown statement " + detail::quoted(keyword) + "; expected " + kStatements);
  }

  Scene finish(std::size_t last_line) {
    if (statements_ == 0) throw ParseError(path_, last_line, 1, "file has no statements");
    check_holes();
    check_chain();
    // Placements are checked once every obstacle is known, wherever the statements stand.
    if (scene_.start && options_.check_start) {
      detail::check_placement_at(path_, start_.line, start_.token, scene_, *scene_.start, "start");
    }
    if (scene_.goal && options_.check_goal) {
      detail::check_placement_at(path_, goal_.line, goal_.token, scene_, *scene_.goal, "goal");
    }
    return std::move(scene_);
  }

 private:
  struct Seen {
    std::size_t line = 0;  // 0: not seen yet
    Token token;
  };

  [[noreturn]] void fail(const Token& token, const std::string& message) const {
    fail_at(path_, line_->number, token, message);
  }
  const Token& keyword() const { return line_->tokens[0]; }
  std::size_t arguments() const { return line_->tokens.size() - 1; }
  Decimal number(std::size_t i) const {
    return detail::parse_number(path_, line_->number, line_->tokens[i]);
  }

  void expect_arguments(std::size_t expected, const char* usage) const {
    if (arguments() != expected) {
      fail(keyword(), "'" + std::string(keyword().text) + "' takes " + std::to_string(expected) +
                          " arguments (" + usage + "), got " + std::to_string(arguments()));
    }
  }

  void once(Seen& seen) {
    if (seen.line != 0) {
      fail(keyword(), "second " + detail::quoted(keyword().text) + " statement; the first is on line " +
                          std::to_string(seen.line));
    }
    seen = {line_->number, keyword()};
    ++statements_;
  }

  std::string name_at(std::size_t i, const char* usage) const {
    if (line_->tokens.size() <= i) {
      fail(keyword(), "'" + std::string(keyword().text) + "' needs a name (" + usage + ")");
    }
    return std::string(line_->tokens[i].text);
  }

  // The checks validate(Scene) makes, at the name's token.
  void check_name(const Token& token, const char* what) const {
    const std::string problem = detail::name_problem(token.text);
    if (!problem.empty()) fail(token, std::string(what) + " name " + detail::quoted(token.text) + " " + problem);
  }

  std::vector<Token> vertex_tokens(std::size_t first) const {
    std::vector<Token> tokens;
    for (std::size_t i = first; i + 1 < line_->tokens.size(); i += 2) {
      tokens.push_back(line_->tokens[i]);
    }
    return tokens;
  }

  void bounds() {
    expect_arguments(4, "xmin ymin xmax ymax");
    once(bounds_);
    ExactBox2 b{{number(1), number(2)}, {number(3), number(4)}};
    if (b.min.x >= b.max.x) {
      fail(line_->tokens[3], "bounds: xmin " + b.min.x.to_string() + " is not less than xmax " +
                                 b.max.x.to_string());
    }
    if (b.min.y >= b.max.y) {
      fail(line_->tokens[4], "bounds: ymin " + b.min.y.to_string() + " is not less than ymax " +
                                 b.max.y.to_string());
    }
    scene_.bounds = b;
  }

  void add_obstacle(std::string name, PolygonWithHoles shape) {
    const Token& name_token = line_->tokens[1];
    auto [it, inserted] = obstacles_.emplace(name, Named{scene_.obstacles.size(), line_->number, {}});
    if (!inserted) {
      fail(name_token, "duplicate obstacle name " + detail::quoted(name) + "; the first is on line " +
                           std::to_string(it->second.line));
    }
    scene_.obstacles.push_back({std::move(name), std::move(shape)});
    ++statements_;
  }

  void obstacle() {
    std::string name = name_at(1, "obstacle NAME x1 y1 x2 y2 ...");
    check_name(line_->tokens[1], "obstacle");
    PolygonWithHoles shape{detail::parse_vertices(path_, *line_, 2, "'obstacle'"), {}};
    detail::check_shape(path_, line_->number, shape, name, {vertex_tokens(2)}, line_->tokens[1]);
    add_obstacle(std::move(name), std::move(shape));
  }

  // A rectangle's corners are coordinates like any other and must lie within ±1e100; its width
  // and height may be up to twice that (from −1e100 to 1e100), so every rectangle the writer
  // puts out reads back.
  void rect() {
    expect_arguments(5, "NAME x y w h");
    std::string name(line_->tokens[1].text);
    check_name(line_->tokens[1], "obstacle");
    const Decimal x = number(2), y = number(3);
    const Decimal w = extent(4), h = extent(5);
    if (w.sign() <= 0) {
      fail(line_->tokens[4], "rectangle " + detail::quoted(name) + ": width must be positive, got " +
                                 w.to_string());
    }
    if (h.sign() <= 0) {
      fail(line_->tokens[5], "rectangle " + detail::quoted(name) + ": height must be positive, got " +
                                 h.to_string());
    }
    for (const auto& [corner, token, axis] : {std::tuple{x + w, 4, "x"}, std::tuple{y + h, 5, "y"}}) {
      if (!within_coordinate_range(corner)) {
        fail(line_->tokens[static_cast<std::size_t>(token)],
             "rectangle " + detail::quoted(name) + " reaches " + axis + " = " + corner.to_string() +
                 ", beyond the coordinate range ±1e100");
      }
    }
    add_obstacle(std::move(name), PolygonWithHoles{make_rectangle(x, y, w, h), {}});
  }

  // A rectangle's width or height: a decimal up to 2e100.
  Decimal extent(std::size_t i) const {
    const Token& token = line_->tokens[i];
    try {
      const Decimal d = Decimal::parse(token.text);
      if (within_coordinate_range(d * Decimal::parse("0.5"))) return d;
      fail(token, detail::quoted(token.text) + " is too large: a rectangle spans at most 2e100");
    } catch (const InvalidArgument& e) {
      fail(token, e.what());
    }
  }

  // A hole is checked on its own at its line; how an obstacle's rings sit together is checked
  // once, when the file is read (one sweep over all its rings, not one per hole line).
  void hole() {
    const std::string name = name_at(1, "hole OBSTACLE x1 y1 x2 y2 ...");
    auto it = obstacles_.find(name);
    if (it == obstacles_.end()) {
      fail(line_->tokens[1], "hole for unknown obstacle " + detail::quoted(name) +
                                 " (a hole follows the obstacle it belongs to)");
    }
    Named& named = it->second;
    PolygonWithHoles& shape = scene_.obstacles[named.index].shape;
    Polygon ring = detail::parse_vertices(path_, *line_, 2, "'hole'");
    const std::vector<Token> tokens = vertex_tokens(2);
    if (auto defect = detail::ring_defect(ring, shape.holes.size() + 1)) {
      detail::fail_at_defect(path_, line_->number, *defect, name, tokens, line_->tokens[1]);
    }
    shape.holes.push_back(std::move(ring));
    named.hole_lines.push_back({line_->number, tokens, line_->tokens[1]});
    ++statements_;
  }

  // How each obstacle's holes sit in it, reported at the offending hole's vertex.
  void check_holes() const {
    for (const Obstacle& o : scene_.obstacles) {  // in file order
      if (o.shape.holes.empty()) continue;
      const auto defect = detail::rings_defect(o.shape);
      if (!defect) continue;
      const HoleLine& at = obstacles_.at(o.name).hole_lines[defect->ring - 1];
      detail::fail_at_defect(path_, at.line, *defect, o.name, at.tokens, at.name);
    }
  }

  void enclosure() {
    PolygonWithHoles shape{detail::parse_vertices(path_, *line_, 1, "'enclosure'"), {}};
    const std::string name = "enclosure " + std::to_string(scene_.enclosures.size() + 1);
    detail::check_shape(path_, line_->number, shape, name, {vertex_tokens(1)}, keyword());
    scene_.enclosures.push_back(std::move(shape.outer));
    ++statements_;
  }

  void robot() {
    std::string name = name_at(1, "robot NAME [x1 y1 x2 y2 ...]");
    check_name(line_->tokens[1], "robot");
    once(robot_);
    Robot r{std::move(name), detail::parse_vertices(path_, *line_, 2, "'robot'")};
    if (!r.is_point()) {
      detail::check_shape(path_, line_->number, PolygonWithHoles{r.shape, {}}, r.name,
                          {vertex_tokens(2)}, line_->tokens[1]);
    }
    scene_.robot = std::move(r);
  }

  // chain NAME X Y THETA: the base pose of the scene's one chain.
  void chain() {
    std::string name = name_at(1, "chain NAME x y theta_degrees");
    check_name(line_->tokens[1], "chain");
    expect_arguments(4, "chain NAME x y theta_degrees");
    once(chain_);
    SceneChain c;
    c.name = std::move(name);
    c.base = {number(2), number(3)};
    c.base_theta_degrees = number(4);
    scene_.chain = std::move(c);
  }

  // link LENGTH WIDTH: the next link of the chain.
  void link() {
    expect_arguments(2, "link length width");
    if (!scene_.chain) fail(keyword(), "'link' before any 'chain' statement");
    const Decimal length = number(1), width = number(2);
    if (length.sign() <= 0) fail(line_->tokens[1], "link length must be positive, got " + length.to_string());
    if (width.sign() < 0) fail(line_->tokens[2], "link width must not be negative, got " + width.to_string());
    scene_.chain->lengths.push_back(length);
    scene_.chain->widths.push_back(width);
    ++statements_;
  }

  // chain-start A1 ... AN / chain-goal A1 ... AN: joint angles in degrees, one per link (the
  // count is checked once every link is known).
  void joints(Seen& seen, bool start) {
    if (!scene_.chain) fail(keyword(), detail::quoted(keyword().text) + " before any 'chain' statement");
    if (arguments() == 0) fail(keyword(), detail::quoted(keyword().text) + " needs one angle per link (degrees)");
    once(seen);
    std::vector<Decimal>& target = start ? scene_.chain->start_degrees : scene_.chain->goal_degrees;
    for (std::size_t i = 1; i <= arguments(); ++i) target.push_back(number(i));
  }

  void check_chain() const {
    if (!scene_.chain) return;
    const SceneChain& c = *scene_.chain;
    if (c.lengths.empty()) fail_at(path_, chain_.line, chain_.token, "chain " + detail::quoted(c.name) + " has no 'link' statements");
    for (const auto& [seen, angles] : {std::pair{&chain_start_, &c.start_degrees}, std::pair{&chain_goal_, &c.goal_degrees}}) {
      if (seen->line != 0 && angles->size() != c.lengths.size()) {
        fail_at(path_, seen->line, seen->token,
                "chain " + detail::quoted(c.name) + " has " + std::to_string(c.lengths.size()) + " links but " +
                    std::string(seen->token.text) + " gives " + std::to_string(angles->size()) + " angles");
      }
    }
  }

  void placement(std::optional<Placement>& target, Seen& seen) {
    const std::string usage = std::string(keyword().text) + " x y [theta_degrees]";
    if (arguments() != 2 && arguments() != 3) {
      fail(keyword(), "'" + std::string(keyword().text) + "' takes 2 or 3 arguments (" + usage +
                          "), got " + std::to_string(arguments()));
    }
    once(seen);
    seen.token = line_->tokens[1];
    target = Placement{{number(1), number(2)}, arguments() == 3 ? number(3) : Decimal(),
                       SourceLocation{path_, line_->number, line_->tokens[1].column}};
  }

  const std::string& path_;
  const ReadOptions options_;
  const TokenLine* line_ = nullptr;
  Scene scene_;
  std::size_t statements_ = 0;
  Seen bounds_, robot_, start_, goal_, chain_, chain_start_, chain_goal_;
  struct HoleLine {
    std::size_t line;
    std::vector<Token> tokens;  // of its vertices
    Token name;
  };
  struct Named {
    std::size_t index;  // into scene_.obstacles
    std::size_t line;   // where it was defined
    std::vector<HoleLine> hole_lines;
  };
  std::unordered_map<std::string, Named> obstacles_;
};

}  // namespace

Scene parse_scene(std::string_view text, const std::string& path, const ReadOptions& options) {
  detail::reject_blank(text, path);
  SceneParser parser(path, options);
  detail::LineLexer lexer(text);
  TokenLine line;
  while (lexer.next(line)) parser.statement(line);
  return parser.finish(lexer.last_line());
}

}  // namespace cspace
