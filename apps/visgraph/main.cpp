// SPDX-License-Identifier: MIT
// visgraph: visibility graph and shortest path of a scene, for a point or a translating robot.
#include <cspace/cspace.hpp>

#include "../common/cli.hpp"
#include "../common/json.hpp"
#include "../common/format.hpp"
#include "../common/robot.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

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

std::string picture(const Scene& scene, const std::string& scene_path, const VisibilityGraph& graph,
                    const cspace::apps::ChosenRobot& chosen, double theta, const std::string& method,
                    const std::string& search, const ShortestPath& path, bool show_graph) {
  const Robot& robot = chosen.robot;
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
  shown.robot.reset();  // the robot analysed is drawn below, along the path
  SvgCanvas canvas = draw_scene(shown, palette, view);
  canvas.title("visgraph: " + scene_path + ", " +
               (robot.is_point() ? std::string("point robot")
                                 : "robot " + robot.name + " (" + chosen.source + ") at " + apps::shortest(theta) + " degrees") +
               ", " + method + " graph, " + (search == "astar" ? "A*" : "Dijkstra"));
  if (!robot.is_point()) {
    // The free space's boundary is the boundary of the C-obstacles (and shrunk bounds).
    const SvgStyle boundary{"none", "#b9770e", 1.0, 1.0, "4 3"};
    for (const ApproxPolygon& p : graph.free_region().polygons()) {
      canvas.polygon(SvgLayer::cobstacles, p.outer, p.holes, boundary, "free space of the reference point");
    }
    canvas.legend(SvgSwatch::line, boundary, "free-space boundary (C-obstacles) of the reference point");
  }
  if (show_graph) {
    for (const auto& [u, v] : graph.edges()) {
      canvas.segment(SvgLayer::graph_edges, graph.vertices()[u], graph.vertices()[v], palette.edge);
    }
    canvas.legend(SvgSwatch::line, palette.edge, "visibility graph edges (" + apps::count(graph.edge_count(), "edge", "edges") + ")");
  }
  if (path.status == PathStatus::found) {
    canvas.polyline(SvgLayer::paths, path.points, palette.path);
    canvas.legend(SvgSwatch::line, palette.path, "shortest path, length " + apps::shortest(path.length));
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
      canvas.legend(SvgSwatch::area, SvgStyle{"#8e44ad", "#5b2c6f", 0.5, 0.12, ""},
                    "robot " + robot.name + " along the path (at the goal: darker)");
    }
  }
  if (path.status != PathStatus::found) canvas.legend(SvgSwatch::line, palette.path, "no path: " + path.reason);
  const Point2 start = scene.start->position.approx(), goal = scene.goal->position.approx();
  canvas.marker(SvgLayer::markers, start, 5.0, palette.start, "start");
  canvas.label(start, "start");
  canvas.marker(SvgLayer::markers, goal, 5.0, palette.goal, "goal");
  canvas.label(goal, "goal");
  canvas.legend(SvgSwatch::marker, palette.start, "start");
  canvas.legend(SvgSwatch::marker, palette.goal, "goal");
  return canvas.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Builds the visibility graph of a scene's free region (obstacles merged by exact union) and\n"
      "finds the shortest path from start to goal with Boost.Graph. For a robot (the scene's own,\n"
      "--robot or --robot-rect) it plans for the robot's reference point among the C-obstacles at\n"
      "one heading (--theta, else the scene's start heading), so the path is shortest for the\n"
      "translating robot; --point plans for a point. Reads .scene, .poly and .wkt files.",
      "visgraph"};
  cspace::apps::show_defaults(app);
  std::string scene_path, svg_path, method_text = "sweep", search_text = "astar";
  std::vector<std::string> start_xy, goal_xy;
  cspace::apps::RobotOptions robot_options;
  std::optional<double> theta;
  unsigned threads = 0;
  bool json = false, show_graph = false;
  app.add_option("SCENE", scene_path, "scene file (.scene, .wkt or .poly)")->required()->check(cspace::apps::file_name());
  app.add_option("--start", start_xy, "start point (default: the scene's start)")
      ->expected(2)->type_name("X Y")->check(cspace::apps::decimal_number());
  app.add_option("--goal", goal_xy, "goal point (default: the scene's goal)")
      ->expected(2)->type_name("X Y")->check(cspace::apps::decimal_number());
  cspace::apps::add_robot_options(app, robot_options);
  app.add_option("--theta", theta, "robot heading in degrees (default: the scene's start heading, else 0)")
      ->check(cspace::apps::real_number());
  app.add_option("--method", method_text, "graph construction: naive (O(n^3) oracle), sweep (Lee, O(n^2 log n)), reduced")
      ->check(cspace::apps::one_of({"naive", "sweep", "reduced"}));
  app.add_option("--search", search_text, "shortest-path search: dijkstra or astar")
      ->check(cspace::apps::one_of({"dijkstra", "astar"}));
  app.add_option("--threads", threads, "threads that build the graph: 0 = one per core, 1 = no extra threads")
      ->check(cspace::apps::whole_number(0, 256));
  app.add_option("--svg", svg_path, "draw obstacles, the path (and the robot along it) to this SVG file")->check(cspace::apps::file_name());
  app.add_flag("--show-graph", show_graph, "draw the graph's edges in the SVG");
  app.add_flag("--json", json, "print JSON instead of text");

  return cspace::apps::run(app, argc, argv, [&] {
    // The file's start or goal is checked only when it is the one used.
    Scene scene = read_scene_file(scene_path, std::nullopt, ReadOptions{start_xy.empty(), goal_xy.empty()});
    // Robot placements at start and goal are judged in C-space by the graph, not here.
    if (!start_xy.empty()) scene.start = Placement{cspace::apps::point_option(start_xy), scene.start ? scene.start->theta_degrees : Decimal()};
    if (!goal_xy.empty()) scene.goal = Placement{cspace::apps::point_option(goal_xy), scene.goal ? scene.goal->theta_degrees : Decimal()};
    if (!scene.start || !scene.goal) {
      throw cspace::apps::UsageError(scene_path + " has no start or goal: give --start X Y and --goal X Y");
    }
    const cspace::apps::ChosenRobot chosen = cspace::apps::choose_robot(scene, robot_options);
    const Robot& robot = chosen.robot;
    const double heading = robot.is_point() ? 0.0 : cspace::apps::one_heading(scene, theta);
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
    if (path.status != PathStatus::found && path.status != PathStatus::no_path) {
      cspace::apps::placement_refused(path.status, path.reason, scene);
    }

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
      out << cspace::apps::json_text(j);
    } else {
      out << "scene: " << scene_path << "\n";
      out << "robot: "
          << (robot.is_point() ? std::string("point")
                               : robot.name + " (" + chosen.source + ", C-space mode at " + apps::shortest(heading) + " degrees)")
          << "\n";
      out << "graph: " << method_name(method) << ", " << apps::count(graph.vertex_count(), "vertex", "vertices") << ", "
          << apps::count(graph.edge_count(), "edge", "edges") << ", built in " << apps::milliseconds(graph.build_seconds())
          << " (visibility " << apps::milliseconds(graph.visibility_seconds()) << ")\n";
      if (path.status == PathStatus::found) {
        out << "length: " << apps::shortest(path.length) << "\npath:";
        for (const Point2& p : path.points) out << ' ' << point_text(p);
        out << '\n';
      } else {
        out << "no path: " << path.reason << "\n";
      }
      out << "search: " << search_text << "; settled vertices: dijkstra " << dijkstra.settled << ", astar "
          << astar.settled << "\nquery: " << apps::count(path.query_edges, "edge", "edges") << " added, connect "
          << apps::milliseconds(path.connect_seconds) << ", search " << apps::milliseconds(path.search_seconds) << "\n";
    }
    const std::string svg = svg_path.empty() ? std::string() : picture(scene, scene_path, graph, chosen, heading, method_name(method), search_text, path, show_graph);
    if (!svg_path.empty()) write_file_atomically(svg_path, svg);
    std::cout << out.str();
    return 0;
  });
}
