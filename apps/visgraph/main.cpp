// SPDX-License-Identifier: MIT
// visgraph: visibility graph and shortest path of a scene, for a point or a translating robot.
#include <cspace/cspace.hpp>

#include "../common/cli.hpp"
#include "../common/format.hpp"
#include "../common/robot.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <cstdio>
#include <iostream>
#include <sstream>

namespace {

using namespace cspace;
using apps::point_text;

const char* method_name(VisibilityMethod m) {
  switch (m) {
    case VisibilityMethod::naive: return "naive";
    case VisibilityMethod::sweep: return "sweep";
    case VisibilityMethod::reduced: return "reduced";
  }
  return "sweep";
}

std::string picture(const Scene& scene, const VisibilityGraph& graph, const Robot& robot, double theta,
                    const ShortestPath& path, bool show_graph) {
  const SvgPalette palette;
  Box2 view = extent(scene);
  const Box2 free_box = graph.free_region().bounding_box();
  if (!graph.free_region().empty()) {
    view.min = view.min.cwiseMin(free_box.min);
    view.max = view.max.cwiseMax(free_box.max);
  }
  Scene shown = scene;
  shown.start.reset();  // drawn below at the query's points
  shown.goal.reset();
  SvgCanvas canvas = draw_scene(shown, palette, view);
  if (!robot.is_point()) {
    // The free space's boundary is the boundary of the C-obstacles (and shrunk bounds).
    for (const ApproxPolygon& p : graph.free_region().polygons()) {
      canvas.polygon(SvgLayer::cobstacles, p.outer, p.holes, SvgStyle{"none", "#b9770e", 1.0, 1.0, "4 3"},
                     "free space of the reference point");
    }
  }
  if (show_graph) {
    for (const auto& [u, v] : graph.edges()) {
      canvas.segment(SvgLayer::graph_edges, graph.vertices()[u], graph.vertices()[v], palette.edge);
    }
  }
  if (path.status == PathStatus::found) {
    canvas.polyline(SvgLayer::paths, path.points, palette.path);
    if (!robot.is_point()) {
      // The robot's footprint at every vertex of the path and along its segments.
      const double step = 0.5;
      for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
        const Point2 a = path.points[i], b = path.points[i + 1];
        const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
        for (int k = 0; k < pieces; ++k) {
          canvas.robot(robot.shape, Pose2{a + (b - a) * (static_cast<double>(k) / pieces), theta * M_PI / 180.0},
                       SvgStyle{"#8e44ad", "#5b2c6f", 0.5, 0.12, ""});
        }
      }
      canvas.robot(robot.shape, Pose2{path.points.back(), theta * M_PI / 180.0}, palette.robot);
    }
  }
  if (!path.points.empty()) {
    canvas.marker(SvgLayer::markers, path.points.front(), 5.0, palette.start, "start");
    canvas.label(path.points.front(), "start");
    canvas.marker(SvgLayer::markers, path.points.back(), 5.0, palette.goal, "goal");
    canvas.label(path.points.back(), "goal");
  }
  return canvas.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Builds the visibility graph of a scene's free region (obstacles merged by exact union) and\n"
      "finds the shortest path from start to goal with Boost.Graph. For a robot (the scene's own,\n"
      "--robot or --robot-rect) it plans for the robot's reference point among the C-obstacles at\n"
      "one heading (--theta, else the scene's start heading), so the path is shortest for the\n"
      "translating robot; --point plans for a point. Reads .scene, .poly and .wkt files."};
  cspace::apps::show_defaults(app);
  std::string scene_path, svg_path, method_text = "sweep", search_text = "astar";
  std::vector<std::string> start_xy, goal_xy;
  cspace::apps::RobotOptions robot_options;
  std::optional<double> theta;
  unsigned threads = 0;
  bool json = false, show_graph = false;
  app.add_option("SCENE", scene_path, "scene file (.scene, .wkt or .poly)")->required();
  app.add_option("--start", start_xy, "start point (default: the scene's start)")
      ->expected(2)->type_name("X Y")->check(cspace::apps::decimal_number());
  app.add_option("--goal", goal_xy, "goal point (default: the scene's goal)")
      ->expected(2)->type_name("X Y")->check(cspace::apps::decimal_number());
  cspace::apps::add_robot_options(app, robot_options);
  app.add_option("--theta", theta, "robot heading in degrees (default: the scene's start heading, else 0)");
  app.add_option("--method", method_text, "graph construction: naive (O(n^3) oracle), sweep (Lee, O(n^2 log n)), reduced")
      ->check(CLI::IsMember({"naive", "sweep", "reduced"}));
  app.add_option("--search", search_text, "shortest-path search: dijkstra or astar")
      ->check(CLI::IsMember({"dijkstra", "astar"}));
  app.add_option("--threads", threads, "threads that build the graph: 0 = one per core, 1 = no extra threads")
      ->check(CLI::Range(0u, 256u));
  app.add_option("--svg", svg_path, "draw obstacles, the path (and the robot along it) to this SVG file");
  app.add_flag("--show-graph", show_graph, "draw the graph's edges in the SVG");
  app.add_flag("--json", json, "print JSON instead of text");

  return cspace::apps::run(app, argc, argv, [&] {
    Scene scene = read_scene_file(scene_path);
    // Robot placements at start and goal are judged in C-space by the graph, not here.
    if (!start_xy.empty()) scene.start = Placement{cspace::apps::point_option(start_xy), scene.start ? scene.start->theta_degrees : Decimal()};
    if (!goal_xy.empty()) scene.goal = Placement{cspace::apps::point_option(goal_xy), scene.goal ? scene.goal->theta_degrees : Decimal()};
    if (!scene.start || !scene.goal) {
      std::cerr << "visgraph: " << scene_path << " has no start or goal: give --start X Y and --goal X Y\n";
      return cspace::apps::kExitBadUsage;
    }
    const cspace::apps::ChosenRobot chosen = cspace::apps::choose_robot(scene, robot_options);
    const Robot& robot = chosen.robot;
    const double heading = robot.is_point() ? 0.0 : cspace::apps::one_heading(scene, theta, "visgraph");
    const VisibilityMethod method = method_text == "naive"   ? VisibilityMethod::naive
                                    : method_text == "reduced" ? VisibilityMethod::reduced
                                                               : VisibilityMethod::sweep;
    VisibilityOptions options{method, std::nullopt, heading, threads};
    if (!robot.is_point()) options.robot = robot.shape;
    const VisibilityGraph graph(scene, options);
    const ExactPoint2 start = scene.start->position, goal = scene.goal->position;
    const ShortestPath dijkstra = graph.shortest_path(start, goal, SearchAlgorithm::dijkstra);
    const ShortestPath astar = graph.shortest_path(start, goal, SearchAlgorithm::astar);
    const ShortestPath& path = search_text == "dijkstra" ? dijkstra : astar;
    // A start or goal the user gave in an obstacle or beyond the bounds is bad input here.
    if (path.status != PathStatus::found && path.status != PathStatus::no_path) throw Error(path.reason);

    std::ostringstream out;
    if (json) {
      nlohmann::json j;
      j["scene"] = scene_path;
      j["method"] = method_name(method);
      j["search"] = search_text;
      j["robot"] = {{"name", robot.name}, {"point", robot.is_point()}, {"source", chosen.source},
                    {"theta_degrees", heading}};
      j["graph"] = {{"vertices", graph.vertex_count()}, {"edges", graph.edge_count()},
                    {"build_seconds", graph.build_seconds()}, {"visibility_seconds", graph.visibility_seconds()}};
      j["status"] = to_string(path.status);
      j["reason"] = path.reason;
      j["length"] = path.status == PathStatus::found ? nlohmann::json(path.length) : nlohmann::json(nullptr);
      j["path"] = nlohmann::json::array();
      for (const Point2& p : path.points) j["path"].push_back({p.x(), p.y()});
      j["settled"] = {{"dijkstra", dijkstra.settled}, {"astar", astar.settled}};
      j["query"] = {{"edges_added", path.query_edges}, {"connect_seconds", path.connect_seconds},
                    {"search_seconds", path.search_seconds}};
      out << j.dump(2) << '\n';
    } else {
      char line[256];
      out << "scene: " << scene_path << "\n";
      out << "robot: "
          << (robot.is_point() ? std::string("point")
                               : robot.name + " (" + chosen.source + ", C-space mode at " + apps::shortest(heading) + " degrees)")
          << "\n";
      std::snprintf(line, sizeof line, "graph: %s, %zu vertices, %zu edges, built in %.3f ms (visibility %.3f ms)\n",
                    method_name(method), graph.vertex_count(), graph.edge_count(), graph.build_seconds() * 1e3,
                    graph.visibility_seconds() * 1e3);
      out << line;
      if (path.status == PathStatus::found) {
        std::snprintf(line, sizeof line, "length: %.12g\n", path.length);
        out << line << "path:";
        for (const Point2& p : path.points) out << ' ' << point_text(p);
        out << '\n';
      } else {
        out << "no path: " << path.reason << "\n";
      }
      std::snprintf(line, sizeof line,
                    "search: %s; settled vertices: dijkstra %zu, astar %zu\n"
                    "query: %zu edges added, connect %.3f ms, search %.3f ms\n",
                    search_text.c_str(), dijkstra.settled, astar.settled, path.query_edges,
                    path.connect_seconds * 1e3, path.search_seconds * 1e3);
      out << line;
    }
    const std::string svg = svg_path.empty() ? std::string() : picture(scene, graph, robot, heading, path, show_graph);
    if (!svg_path.empty()) write_file_atomically(svg_path, svg);
    std::cout << out.str();
    return 0;
  });
}
