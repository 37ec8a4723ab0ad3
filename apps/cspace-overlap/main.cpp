// SPDX-License-Identifier: MIT
// cspace-overlap: which obstacles and which C-obstacles overlap, and which passages are closed.
#include <cspace/cspace.hpp>

#include "../common/cli.hpp"
#include "../common/json.hpp"
#include "../common/format.hpp"
#include "../common/robot.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace {

using namespace cspace;

constexpr std::size_t kListAllPairsUpTo = 6;  // obstacles; above this only meeting pairs are listed

using apps::shortest;

std::string degrees(double d) { return shortest(d); }

std::string relation_text(const Relation& r) {
  if (r.contact != Contact::overlapping) return to_string(r.contact);
  return "overlapping (area " + shortest(r.overlap_area) + ")";
}

// Every pair to show: the analysis's meeting pairs, plus the disjoint ones for small scenes.
std::vector<PairOverlap> pairs_to_show(const OverlapAnalysis& a) {
  if (a.obstacle_count > kListAllPairsUpTo) return a.pairs;
  std::vector<PairOverlap> all;
  std::size_t next = 0;
  for (std::size_t i = 0; i < a.obstacle_count; ++i) {
    for (std::size_t j = i + 1; j < a.obstacle_count; ++j) {
      if (next < a.pairs.size() && a.pairs[next].a == i && a.pairs[next].b == j) {
        all.push_back(a.pairs[next++]);
      } else {
        all.push_back(PairOverlap{i, j, {}, std::vector<Relation>(a.thetas_degrees.size())});
      }
    }
  }
  return all;
}

std::string table(const Scene& scene, const std::string& path, const Robot& robot, const std::string& robot_source,
                  const OverlapAnalysis& a, double seconds) {
  std::ostringstream out;
  const std::size_t n = scene.obstacles.size();
  out << "scene: " << path << " (" << apps::count(n, "obstacle", "obstacles") << ", "
      << apps::count(n < 2 ? 0 : n * (n - 1) / 2, "pair", "pairs") << ")\n";
  out << "robot: " << robot.name;
  if (robot.is_point()) out << " (point robot: C-obstacles are the obstacles)";
  else out << " (" << robot_source << ", " << apps::count(robot.shape.vertices.size(), "vertex", "vertices") << ")";
  out << "\nheadings (degrees):";
  for (double t : a.thetas_degrees) out << ' ' << degrees(t);
  out << "\n\n";
  const bool one = a.thetas_degrees.size() == 1;
  std::size_t width = 4;
  for (const Obstacle& o : scene.obstacles) width = std::max(width, o.name.size());
  char line[512];
  std::snprintf(line, sizeof line, "%-*s  %-*s  %-28s  %s\n", static_cast<int>(width), "A",
                static_cast<int>(width), "B", "workspace", one ? "C-space" : "C-space by heading");
  out << line;
  std::size_t closed = 0, opening = 0;
  for (const PairOverlap& p : pairs_to_show(a)) {
    std::string cspace;
    if (one) {
      cspace = relation_text(p.cspace[0]);
      if (p.closed_passage(0)) cspace += p.cspace[0].contact == Contact::touching ? "  closed passage (zero clearance)" : "  closed passage";
    } else {
      std::string open_at;
      for (std::size_t k = 0; k < p.cspace.size(); ++k) {
        cspace += (k ? " " : "") + degrees(a.thetas_degrees[k]) + ":" + to_string(p.cspace[k].contact);
        if (p.cspace[k].contact == Contact::disjoint) open_at += (open_at.empty() ? "" : ", ") + degrees(a.thetas_degrees[k]);
      }
      if (p.workspace.contact == Contact::disjoint) {
        cspace += open_at.empty() ? "  closed at every heading" : "  open at " + open_at;
      }
    }
    bool any_closed = false;
    for (std::size_t k = 0; k < p.cspace.size(); ++k) any_closed = any_closed || p.closed_passage(k);
    closed += any_closed;
    opening += p.opens_at_some_heading();
    std::snprintf(line, sizeof line, "%-*s  %-*s  %-28s  ", static_cast<int>(width), scene.obstacles[p.a].name.c_str(),
                  static_cast<int>(width), scene.obstacles[p.b].name.c_str(), relation_text(p.workspace).c_str());
    out << line << cspace << '\n';
  }
  if (n > kListAllPairsUpTo) {
    const std::size_t others = n * (n - 1) / 2 - a.pairs.size();
    out << "(" << apps::count(others, "other pair", "other pairs") << ": disjoint in the workspace and in C-space)\n";
  }
  out << "\nclosed passages: " << closed;
  if (!one) out << " (" << opening << " open at some heading)";
  out << "\nbroad phase: " << apps::count(a.candidate_pairs, "candidate pair", "candidate pairs") << "; analysis took "
      << apps::milliseconds(seconds) << "\n";
  return out.str();
}

nlohmann::json relation_json(const Relation& r) {
  return {{"contact", to_string(r.contact)}, {"overlap_area", r.overlap_area}};
}

nlohmann::json to_json(const Scene& scene, const std::string& path, const Robot& robot, const OverlapAnalysis& a,
                       double seconds) {
  nlohmann::json j;
  j["scene"] = path;
  j["robot"] = {{"name", robot.name}, {"point", robot.is_point()}, {"vertices", robot.shape.vertices.size()}};
  j["headings"] = nlohmann::json::array();
  for (const ExactRotation& r : a.rotations) {
    j["headings"].push_back({{"requested_degrees", r.requested_degrees},
                             {"actual_degrees", r.actual_degrees},
                             {"error_bound_radians", r.error_bound},
                             {"quarter_turns", r.quarter_turns},
                             {"half_tangent", {r.half_tangent, kHalfTangentDenominator}}});
  }
  j["obstacles"] = nlohmann::json::array();
  for (const Obstacle& o : scene.obstacles) j["obstacles"].push_back(o.name);
  j["pairs"] = nlohmann::json::array();
  std::size_t closed = 0;
  for (const PairOverlap& p : a.pairs) {
    nlohmann::json pj{{"a", scene.obstacles[p.a].name}, {"b", scene.obstacles[p.b].name},
                      {"workspace", relation_json(p.workspace)}};
    pj["cspace"] = nlohmann::json::array();
    pj["closed_at_degrees"] = nlohmann::json::array();
    pj["open_at_degrees"] = nlohmann::json::array();
    bool any_closed = false;
    for (std::size_t k = 0; k < p.cspace.size(); ++k) {
      nlohmann::json c = relation_json(p.cspace[k]);
      c["heading_degrees"] = a.thetas_degrees[k];
      pj["cspace"].push_back(c);
      if (p.closed_passage(k)) {
        pj["closed_at_degrees"].push_back(a.thetas_degrees[k]);
        any_closed = true;
      } else if (p.workspace.contact == Contact::disjoint) {
        pj["open_at_degrees"].push_back(a.thetas_degrees[k]);
      }
    }
    pj["closed_passage"] = any_closed;
    closed += any_closed;
    j["pairs"].push_back(pj);
  }
  j["pairs_note"] = "pairs not listed are disjoint in the workspace and at every heading";
  j["closed_passages"] = closed;
  j["obstacle_pairs"] = scene.obstacles.size() * (scene.obstacles.size() - (scene.obstacles.empty() ? 0 : 1)) / 2;
  j["candidate_pairs"] = a.candidate_pairs;
  j["seconds"] = seconds;
  return j;
}

void draw_region(SvgCanvas& canvas, SvgLayer layer, const Region& region, const SvgStyle& style,
                 std::string_view title) {
  for (const ApproxPolygon& p : region.polygons()) canvas.polygon(layer, p.outer, p.holes, style, title);
}

// One panel: the obstacles, the C-obstacles at heading k, their overlaps and the closed passages,
// with the analysed robot drawn at start and goal at that heading.
SvgCanvas panel(const Scene& scene, const Robot& robot, const OverlapAnalysis& a, std::size_t k, const Box2& view,
                double width_px, const std::string& title) {
  SvgPalette palette;
  Scene shown = scene;
  if (robot.is_point()) {
    shown.robot.reset();
  } else {
    shown.robot = robot;
  }
  const Decimal heading = Decimal::from_double(a.thetas_degrees[k]);
  for (auto* p : {&shown.start, &shown.goal}) {
    if (*p) (*p)->theta_degrees = heading;
  }
  SvgCanvas canvas = draw_scene(shown, palette, view, width_px);
  canvas.title(title);
  bool any_cobstacle = false;
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    draw_region(canvas, SvgLayer::cobstacles, a.cobstacles[k][i], palette.cobstacle, "Q " + scene.obstacles[i].name);
    any_cobstacle = any_cobstacle || !a.cobstacles[k][i].empty();
  }
  if (any_cobstacle && !robot.is_point()) canvas.legend(SvgSwatch::area, palette.cobstacle, "C-obstacle Q = A + (-R)");
  SvgStyle passage{"none", "#c0392b", 2.0, 1.0, "6 4"};
  bool any_overlap = false, any_closed = false;
  for (const PairOverlap& p : a.pairs) {
    const Relation& c = p.cspace[k];
    if (c.contact == Contact::overlapping) {
      draw_region(canvas, SvgLayer::overlaps, a.cobstacles[k][p.a].intersected(a.cobstacles[k][p.b]), palette.overlap,
                  "Q " + scene.obstacles[p.a].name + " and Q " + scene.obstacles[p.b].name + " overlap");
      any_overlap = true;
    }
    if (p.closed_passage(k)) {
      auto inside = [&](std::size_t i) {
        const Obstacle& o = scene.obstacles[i];
        std::vector<std::vector<Point2>> holes;
        for (const Polygon& h : o.shape.holes) holes.push_back(to_points(h));
        return label_point(to_points(o.shape.outer), holes);
      };
      const Point2 ca = inside(p.a), cb = inside(p.b);
      canvas.segment(SvgLayer::overlaps, ca, cb, passage);
      canvas.label((ca + cb) / 2, "closed", 11.0);
      any_closed = true;
    }
  }
  if (any_overlap) canvas.legend(SvgSwatch::area, palette.overlap, "overlap of two C-obstacles");
  if (any_closed) canvas.legend(SvgSwatch::line, passage, "closed passage (obstacles apart, C-obstacles meet)");
  return canvas;
}

// Every heading: one picture, or one panel per heading (two to a row) in one document.
std::string picture(const Scene& scene, const std::string& path, const cspace::apps::ChosenRobot& chosen,
                    const OverlapAnalysis& a) {
  const Robot& robot = chosen.robot;
  const std::string who = robot.is_point() ? std::string("point robot") : "robot " + robot.name + " (" + chosen.source + ")";
  const std::size_t n = a.thetas_degrees.size();
  // Grow the view so C-obstacles that reach past the bounds still show: one view for every
  // heading, so panels compare.
  Box2 view = extent(scene);
  for (const auto& heading : a.cobstacles) {
    for (const Region& q : heading) {
      if (q.empty()) continue;
      const Box2 b = q.bounding_box();
      view.min = view.min.cwiseMin(b.min);
      view.max = view.max.cwiseMax(b.max);
    }
  }
  if (n == 1) {
    return panel(scene, robot, a, 0, view, 800.0,
                 "cspace-overlap: " + path + ", " + who + " at " + degrees(a.thetas_degrees[0]) + " degrees").str();
  }
  std::vector<SvgCanvas> panels;
  for (std::size_t k = 0; k < n; ++k) {
    panels.push_back(panel(scene, robot, a, k, view, n > 4 ? 360.0 : 480.0, "heading " + degrees(a.thetas_degrees[k]) + " degrees"));
  }
  return svg_panels(panels, n > 4 ? 3 : 2, "cspace-overlap: " + path + ", " + who + ", " + apps::count(n, "heading", "headings"));
}

std::string wkt(const Scene& scene, const OverlapAnalysis& a) {
  std::string out;
  for (std::size_t k = 0; k < a.cobstacles.size(); ++k) {
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i) out += to_wkt(a.cobstacles[k][i]) + "\n";
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "For every pair of obstacles of a scene: do they meet in the workspace, and do their\n"
      "C-space obstacles Q = A + (-R) for the robot R? Pairs disjoint in the workspace whose\n"
      "C-obstacles meet are closed passages: the robot cannot pass between them. All decisions\n"
      "are exact for the decimal numbers as written. The robot is the scene's own unless --robot,\n"
      "--robot-rect or --point says otherwise; the headings are --theta or --thetas, else the\n"
      "scene's start and goal headings, else 0.",
      "cspace-overlap"};
  cspace::apps::show_defaults(app);
  std::string scene_path, svg_path, wkt_path;
  cspace::apps::RobotOptions robot_options;
  std::optional<double> theta;
  std::optional<int> thetas;
  bool json = false;
  app.add_option("SCENE", scene_path, "scene file (.scene, .wkt or .poly)")->required()->check(cspace::apps::file_name());
  cspace::apps::add_robot_options(app, robot_options);
  auto* theta_option = app.add_option("--theta", theta, "robot heading in degrees")->check(cspace::apps::real_number());
  auto* thetas_option = app.add_option("--thetas", thetas, "analyse N headings 0, 360/N, ... degrees (default: --theta, else the scene's)")
                            ->check(cspace::apps::whole_number(1, 3600));
  theta_option->excludes(thetas_option);
  app.add_flag("--json", json, "print JSON instead of the table");
  app.add_option("--svg", svg_path, "draw obstacles, C-obstacles, overlaps and closed passages (one panel per heading)")->check(cspace::apps::file_name());
  app.add_option("--wkt", wkt_path, "write the C-obstacles as WKT, one MULTIPOLYGON per obstacle and heading")->check(cspace::apps::file_name());

  return cspace::apps::run(app, argc, argv, [&] {
    const Scene scene = read_scene_file(scene_path);
    const cspace::apps::ChosenRobot chosen = cspace::apps::choose_robot(scene, robot_options);
    const Robot& robot = chosen.robot;
    OverlapOptions options;
    options.thetas_degrees.clear();
    if (thetas) {
      for (int k = 0; k < *thetas; ++k) options.thetas_degrees.push_back(360.0 * k / *thetas);
    } else if (theta) {
      options.thetas_degrees = {*theta};
    } else {
      // The scene's own headings: at the start and (when it differs) at the goal.
      for (const auto* p : {&scene.start, &scene.goal}) {
        if (!*p) continue;
        const double t = (*p)->theta_degrees.to_double();
        // One heading for start and goal headings that are the same turn (0 and 360).
        const bool seen = std::any_of(options.thetas_degrees.begin(), options.thetas_degrees.end(),
                                      [t](double u) { return std::fmod(t - u, 360.0) == 0.0; });
        if (!seen) {
          options.thetas_degrees.push_back(t);
        }
      }
      if (options.thetas_degrees.empty()) options.thetas_degrees = {0.0};
    }
    const auto t0 = std::chrono::steady_clock::now();
    const OverlapAnalysis analysis = analyse_overlaps(scene, robot.shape, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // Everything is produced before anything is written.
    const std::string report = json ? cspace::apps::json_text(to_json(scene, scene_path, robot, analysis, seconds))
                                    : table(scene, scene_path, robot, chosen.source, analysis, seconds);
    const std::string svg = svg_path.empty() ? std::string() : picture(scene, scene_path, chosen, analysis);
    const std::string cobstacles = wkt_path.empty() ? std::string() : wkt(scene, analysis);
    std::vector<std::pair<std::string, std::string_view>> files;
    if (!svg_path.empty()) files.emplace_back(svg_path, svg);
    if (!wkt_path.empty()) files.emplace_back(wkt_path, cobstacles);
    write_files_atomically(files);  // all or none
    std::cout << report;
    return 0;
  });
}
