// SPDX-License-Identifier: MIT
// visgraph: visibility graph and shortest path of a scene, for a point or a translating robot.
#include <cspace/cspace.hpp>

#include "../common/cli.hpp"
#include "../common/json.hpp"
#include "../common/format.hpp"
#include "../common/robot.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <variant>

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

// What the picture draws of the engine: its free region and (--show-graph) its edges.
struct Drawn {
  const Region* free = nullptr;
  std::vector<std::pair<Point2, Point2>> segments;
  std::string segments_legend;
  std::string engine_title;  // e.g. "sweep graph, A*" or "navigation mesh"
};

std::string picture(const Scene& scene, const std::string& scene_path, const Drawn& drawn,
                    const cspace::apps::ChosenRobot& chosen, double theta, const ShortestPath& path, bool show_graph) {
  const Robot& robot = chosen.robot;
  const SvgPalette palette;
  Box2 view = extent(scene);
  const Region& free = *drawn.free;
  const Box2 free_box = free.bounding_box();
  if (!free.empty()) {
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
               ", " + drawn.engine_title);
  if (!robot.is_point()) {
    // The free space's boundary is the boundary of the C-obstacles (and shrunk bounds).
    const SvgStyle boundary{"none", "#b9770e", 1.0, 1.0, "4 3"};
    for (const ApproxPolygon& p : free.polygons()) {
      canvas.polygon(SvgLayer::cobstacles, p.outer, p.holes, boundary, "free space of the reference point");
    }
    canvas.legend(SvgSwatch::line, boundary, "free-space boundary (C-obstacles) of the reference point");
  }
  if (show_graph) {
    for (const auto& [a, b] : drawn.segments) canvas.segment(SvgLayer::graph_edges, a, b, palette.edge);
    canvas.legend(SvgSwatch::line, palette.edge, drawn.segments_legend);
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

// Resident memory of this process, bytes: now (statm) and at its peak (VmHWM); 0 when unknown.
std::size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0;
  return resident * 4096;
}
std::size_t peak_resident_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return static_cast<std::size_t>(std::stoull(line.substr(6))) * 1024;
  }
  return 0;
}

// The chosen engine, built once.
class Engine {
 public:
  Engine(const Scene& scene, bool mesh, const VisibilityOptions& graph_options, const NavigationMeshOptions& mesh_options,
         SearchAlgorithm search)
      : search_(search) {
    if (mesh) engine_.emplace<NavigationMesh>(scene, mesh_options);
    else engine_.emplace<VisibilityGraph>(scene, graph_options);
  }
  bool mesh() const { return std::holds_alternative<NavigationMesh>(engine_); }
  const VisibilityGraph& graph() const { return std::get<VisibilityGraph>(engine_); }
  const NavigationMesh& navmesh() const { return std::get<NavigationMesh>(engine_); }
  double build_seconds() const { return mesh() ? navmesh().build_seconds() : graph().build_seconds(); }
  const Region& free_region() const { return mesh() ? navmesh().free_region() : graph().free_region(); }
  ShortestPath shortest_path(const ExactPoint2& a, const ExactPoint2& b, SearchAlgorithm search) const {
    return mesh() ? navmesh().shortest_path(a, b) : graph().shortest_path(a, b, search);
  }
  ShortestPath shortest_path(const ExactPoint2& a, const ExactPoint2& b) const { return shortest_path(a, b, search_); }

 private:
  std::variant<std::monostate, VisibilityGraph, NavigationMesh> engine_;
  SearchAlgorithm search_;
};

std::string microseconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", seconds * 1e6);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Finds shortest paths in a scene's free region (obstacles merged by exact union), on a\n"
      "navigation mesh (--engine mesh: Polyanya's interval search on the constrained Delaunay\n"
      "triangulation) or on the visibility graph (--engine graph, searched with Boost.Graph). For\n"
      "a robot (the scene's own, --robot or --robot-rect) it plans for the robot's reference point\n"
      "among the C-obstacles at one heading (--theta, else the scene's start heading), so the path\n"
      "is shortest for the translating robot; --point plans for a point. --pinches closed forbids\n"
      "passing between obstacles that touch at a point. --queries FILE answers many queries (one\n"
      "'sx sy gx gy' a line) on one build. Reads .scene, .poly and .wkt files.",
      "visgraph"};
  cspace::apps::show_defaults(app);
  std::string scene_path, svg_path, method_text = "sweep", search_text = "astar", engine_text = "mesh", pinches_text = "open",
                                    queries_path;
  std::vector<std::string> start_xy, goal_xy;
  cspace::apps::RobotOptions robot_options;
  std::optional<double> theta;
  unsigned threads = 0;
  bool json = false, show_graph = false, no_line_of_sight = false;
  app.add_option("SCENE", scene_path, "scene file (.scene, .wkt or .poly)")->required()->check(cspace::apps::file_name());
  app.add_option("--start", start_xy, "start point (default: the scene's start)")
      ->expected(2)->type_name("X Y")->check(cspace::apps::decimal_number());
  app.add_option("--goal", goal_xy, "goal point (default: the scene's goal)")
      ->expected(2)->type_name("X Y")->check(cspace::apps::decimal_number());
  app.add_option("--queries", queries_path, "answer every query of this file (one 'sx sy gx gy' a line, # comments) on one build")
      ->check(cspace::apps::file_name());
  app.add_option("--engine", engine_text, "mesh (Polyanya on a navigation mesh) or graph (visibility graph)")
      ->check(cspace::apps::one_of({"mesh", "graph"}));
  app.add_option("--pinches", pinches_text, "where obstacles touch at a point: open (paths pass through) or closed")
      ->check(cspace::apps::one_of({"open", "closed"}));
  cspace::apps::add_robot_options(app, robot_options);
  app.add_option("--theta", theta, "robot heading in degrees (default: the scene's start heading, else 0)")
      ->check(cspace::apps::real_number());
  app.add_option("--method", method_text, "graph construction: naive (O(n^3) oracle), sweep (Lee, O(n^2 log n)), reduced")
      ->check(cspace::apps::one_of({"naive", "sweep", "reduced"}));
  app.add_option("--search", search_text, "graph search: dijkstra or astar")
      ->check(cspace::apps::one_of({"dijkstra", "astar"}));
  app.add_option("--threads", threads, "threads that build the graph: 0 = one per core, 1 = no extra threads")
      ->check(cspace::apps::whole_number(0, 256));
  app.add_option("--svg", svg_path, "draw obstacles, the path (and the robot along it) to this SVG file")->check(cspace::apps::file_name());
  app.add_flag("--no-line-of-sight", no_line_of_sight, "mesh engine: search every query (no straight-segment walk first)");
  app.add_flag("--show-graph", show_graph, "draw the graph's edges (or the mesh's triangles) in the SVG");
  app.add_flag("--json", json, "print JSON instead of text");

  return cspace::apps::run(app, argc, argv, [&] {
    const bool many = !queries_path.empty();
    if (many && (!start_xy.empty() || !goal_xy.empty())) throw cspace::apps::UsageError("--queries takes the queries from its file: drop --start and --goal");
    if (many && !svg_path.empty()) throw cspace::apps::UsageError("--svg draws one query: drop it with --queries");
    const bool mesh = engine_text == "mesh";
    if (mesh && (method_text != "sweep" || search_text != "astar" || threads != 0)) {
      throw cspace::apps::UsageError("--method, --search and --threads are the graph engine's: give --engine graph");
    }
    if (!mesh && no_line_of_sight) throw cspace::apps::UsageError("--no-line-of-sight is the mesh engine's: drop --engine graph");
    // The file's start or goal is checked only when it is the one used.
    Scene scene = read_scene_file(scene_path, std::nullopt, ReadOptions{!many && start_xy.empty(), !many && goal_xy.empty()});
    std::vector<PointQuery> queries;
    if (many) {
      queries = read_point_queries(queries_path);  // bad lines are refused before any work
    } else {
      // Robot placements at start and goal are judged in C-space by the engine, not here.
      if (!start_xy.empty()) scene.start = Placement{cspace::apps::point_option(start_xy), scene.start ? scene.start->theta_degrees : Decimal()};
      if (!goal_xy.empty()) scene.goal = Placement{cspace::apps::point_option(goal_xy), scene.goal ? scene.goal->theta_degrees : Decimal()};
      if (!scene.start || !scene.goal) {
        throw cspace::apps::UsageError(scene_path + " has no start or goal: give --start X Y and --goal X Y, or --queries FILE");
      }
    }
    const cspace::apps::ChosenRobot chosen = cspace::apps::choose_robot(scene, robot_options);
    const Robot& robot = chosen.robot;
    const double heading = robot.is_point() ? 0.0 : cspace::apps::one_heading(scene, theta);
    const VisibilityMethod method = method_text == "naive"   ? VisibilityMethod::naive
                                    : method_text == "reduced" ? VisibilityMethod::reduced
                                                               : VisibilityMethod::sweep;
    const Pinches pinches = *pinches_from_string(pinches_text);  // CLI checked the name
    const SearchAlgorithm search = search_text == "dijkstra" ? SearchAlgorithm::dijkstra : SearchAlgorithm::astar;
    VisibilityOptions graph_options{method, std::nullopt, heading, threads, pinches};
    NavigationMeshOptions mesh_options{std::nullopt, heading, pinches, !no_line_of_sight};
    if (!robot.is_point()) graph_options.robot = mesh_options.robot = robot.shape;
    const std::size_t resident_before = resident_bytes();
    const Engine engine(scene, mesh, graph_options, mesh_options, search);
    const std::size_t peak_after_build = peak_resident_bytes();
    auto engine_json = [&](nlohmann::json& j) {
      j["scene"] = scene_path;
      j["engine"] = engine_text;
      j["pinches"] = pinches_text;
      j["robot"] = {{"name", robot.name}, {"point", robot.is_point()}, {"source", chosen.source}, {"theta_degrees", heading}};
      if (mesh) {
        j["mesh"] = {{"vertices", engine.navmesh().vertex_count()}, {"triangles", engine.navmesh().triangle_count()},
                     {"build_seconds", engine.navmesh().build_seconds()}, {"mesh_seconds", engine.navmesh().mesh_seconds()}};
      } else {
        j["method"] = method_name(method);
        j["search"] = search_text;
        j["graph"] = {{"vertices", engine.graph().vertex_count()}, {"edges", engine.graph().edge_count()},
                      {"build_seconds", engine.graph().build_seconds()}, {"visibility_seconds", engine.graph().visibility_seconds()}};
      }
    };
    auto engine_line = [&] {
      if (mesh) {
        return "mesh: " + apps::count(engine.navmesh().vertex_count(), "vertex", "vertices") + ", " +
               apps::count(engine.navmesh().triangle_count(), "triangle", "triangles") + ", pinches " + pinches_text + ", built in " +
               apps::milliseconds(engine.navmesh().build_seconds()) + " (triangulation " + apps::milliseconds(engine.navmesh().mesh_seconds()) + ")";
      }
      return "graph: " + std::string(method_name(method)) + ", " + apps::count(engine.graph().vertex_count(), "vertex", "vertices") + ", " +
             apps::count(engine.graph().edge_count(), "edge", "edges") + (pinches == Pinches::closed ? ", pinches closed" : "") +
             ", built in " + apps::milliseconds(engine.graph().build_seconds()) + " (visibility " +
             apps::milliseconds(engine.graph().visibility_seconds()) + ")";
    };

    if (many) {
      std::vector<double> seconds;
      std::vector<ShortestPath> answers;
      seconds.reserve(queries.size());
      answers.reserve(queries.size());
      for (const PointQuery& q : queries) {
        const auto t0 = std::chrono::steady_clock::now();
        ShortestPath path = engine.shortest_path(q.start, q.goal);
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        path.points.clear();
        path.points.shrink_to_fit();
        answers.push_back(std::move(path));
      }
      std::ostringstream out;
      if (json) {
        nlohmann::json j;
        engine_json(j);
        j["build_seconds"] = engine.build_seconds();
        j["memory_bytes"] = peak_after_build;
        j["queries"] = nlohmann::json::array();
        for (std::size_t i = 0; i < answers.size(); ++i) {
          const ShortestPath& p = answers[i];
          j["queries"].push_back({{"length", p.status == PathStatus::found ? nlohmann::json(p.length) : nlohmann::json(nullptr)},
                                  {"seconds", seconds[i]},
                                  {"status", to_string(p.status)}});
        }
        out << cspace::apps::json_text(j);
      } else {
        for (std::size_t i = 0; i < answers.size(); ++i) {
          const ShortestPath& p = answers[i];
          out << (p.status == PathStatus::found ? apps::shortest(p.length) : std::string("none")) << ' ' << microseconds(seconds[i])
              << '\n';
        }
      }
      std::cout << out.str();
      std::vector<double> sorted = seconds;
      std::sort(sorted.begin(), sorted.end());
      double total = 0;
      for (double t : sorted) total += t;
      const bool none = sorted.empty();
      std::cerr << "visgraph: " << apps::count(queries.size(), "query", "queries") << ", median "
                << microseconds(none ? 0.0 : apps::quantile(sorted, 0.5)) << " us, mean "
                << microseconds(none ? 0.0 : total / static_cast<double>(sorted.size())) << " us, max "
                << microseconds(none ? 0.0 : sorted.back()) << " us; " << engine_line() << "; memory " << apps::shortest(static_cast<double>(peak_after_build) / 1e6)
                << " MB peak resident (" << apps::shortest(static_cast<double>(peak_after_build > resident_before ? peak_after_build - resident_before : 0) / 1e6)
                << " MB over the process before the build)\n";
      return 0;
    }

    const ExactPoint2 start = scene.start->position, goal = scene.goal->position;
    const ShortestPath dijkstra = mesh ? ShortestPath{} : engine.shortest_path(start, goal, SearchAlgorithm::dijkstra);
    const ShortestPath astar = mesh ? ShortestPath{} : engine.shortest_path(start, goal, SearchAlgorithm::astar);
    const ShortestPath path = mesh ? engine.shortest_path(start, goal) : (search == SearchAlgorithm::dijkstra ? dijkstra : astar);
    // A start or goal the user gave in an obstacle or beyond the bounds is bad input here.
    if (path.status != PathStatus::found && path.status != PathStatus::no_path) {
      cspace::apps::placement_refused(path.status, path.reason, scene);
    }

    std::ostringstream out;
    if (json) {
      nlohmann::json j;
      engine_json(j);
      j["status"] = to_string(path.status);
      j["reason"] = path.reason;
      j["length"] = path.status == PathStatus::found ? nlohmann::json(path.length) : nlohmann::json(nullptr);
      j["path"] = nlohmann::json::array();
      for (const Point2& p : path.points) j["path"].push_back({p.x(), p.y()});
      if (mesh) {
        j["query"] = {{"expanded", path.settled}, {"generated", path.query_edges}, {"connect_seconds", path.connect_seconds},
                      {"search_seconds", path.search_seconds}};
      } else {
        j["settled"] = {{"dijkstra", dijkstra.settled}, {"astar", astar.settled}};
        j["query"] = {{"edges_added", path.query_edges}, {"connect_seconds", path.connect_seconds},
                      {"search_seconds", path.search_seconds}};
      }
      out << cspace::apps::json_text(j);
    } else {
      out << "scene: " << scene_path << "\n";
      out << "robot: "
          << (robot.is_point() ? std::string("point")
                               : robot.name + " (" + chosen.source + ", C-space mode at " + apps::shortest(heading) + " degrees)")
          << "\n";
      out << engine_line() << "\n";
      if (path.status == PathStatus::found) {
        out << "length: " << apps::shortest(path.length) << "\npath:";
        for (const Point2& p : path.points) out << ' ' << point_text(p);
        out << '\n';
      } else {
        out << "no path: " << path.reason << "\n";
      }
      if (mesh) {
        // No node expanded: the line-of-sight walk found the path, or no search was needed (the
        // start is the goal, or the two lie in different parts of the free region).
        if (path.settled == 0) {
          out << (path.query_edges > 0                  ? "search: line of sight; " + apps::count(path.query_edges, "triangle", "triangles") + " crossed"
                  : path.status == PathStatus::found ? std::string("search: none (the start is the goal)")
                                                     : std::string("search: none"));
        } else {
          out << "search: polyanya; expanded " << path.settled << ", generated " << path.query_edges;
        }
        out << "\nquery: placed in " << apps::milliseconds(path.connect_seconds) << ", search " << apps::milliseconds(path.search_seconds) << "\n";
      } else {
        out << "search: " << search_text << "; settled vertices: dijkstra " << dijkstra.settled << ", astar "
            << astar.settled << "\nquery: " << apps::count(path.query_edges, "edge", "edges") << " added, connect "
            << apps::milliseconds(path.connect_seconds) << ", search " << apps::milliseconds(path.search_seconds) << "\n";
      }
    }
    std::string svg;
    if (!svg_path.empty()) {
      Drawn drawn;
      drawn.free = &engine.free_region();
      if (mesh) {
        drawn.engine_title = "navigation mesh (Polyanya), pinches " + pinches_text;
        const auto tris = engine.navmesh().triangles();
        for (const auto& t : tris) {
          for (int k = 0; k < 3; ++k) drawn.segments.emplace_back(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]);
        }
        drawn.segments_legend = "navigation mesh (" + apps::count(tris.size(), "triangle", "triangles") + ")";
      } else {
        drawn.engine_title = std::string(method_name(method)) + " graph, " + (search_text == "astar" ? "A*" : "Dijkstra");
        const VisibilityGraph& graph = engine.graph();
        for (const auto& [u, v] : graph.edges()) drawn.segments.emplace_back(graph.vertices()[u], graph.vertices()[v]);
        drawn.segments_legend = "visibility graph edges (" + apps::count(graph.edge_count(), "edge", "edges") + ")";
      }
      svg = picture(scene, scene_path, drawn, chosen, heading, path, show_graph);
      write_file_atomically(svg_path, svg);
    }
    std::cout << out.str();
    return 0;
  });
}
