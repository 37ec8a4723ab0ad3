// SPDX-License-Identifier: MIT
// cspace-plan: sampling-based planning with OMPL for a point, a rigid robot or a planar chain,
// validity from the FCL collision world, every path re-checked with the certified check.
#include <cspace/cspace.hpp>
#include <cspace/planning/plan.hpp>

#include "../common/chain.hpp"
#include "../common/cli.hpp"
#include "../common/format.hpp"
#include "../common/json.hpp"
#include "../common/robot.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

namespace {

using namespace cspace;
using apps::shortest;
namespace pl = cspace::planning;

constexpr double kDegrees = M_PI / 180.0;

struct Options {
  std::string scene, svg, planner = "RRTConnect", motion = "certified";
  apps::RobotOptions robot;
  apps::ChainOptions chain;
  std::vector<std::string> start, goal, params;
  double time = 1.0;
  std::optional<std::uint64_t> seed;
  bool simplify = false, json = false, show_graph = false, animate = false, list = false, verbose = false;
};

// What the problem is made of, for the report and the pictures.
struct Setup {
  pl::RobotKind kind = pl::RobotKind::point;
  std::optional<apps::ChosenRobot> rigid;
  std::optional<apps::ChosenChain> chain;
  std::optional<pl::Problem> problem;
};

double number(const std::string& option, const std::string& text) { return apps::detail::option_number(option, text); }

// A state from an option's values: X Y (point), X Y THETA_DEGREES (rigid), N joint angles in
// degrees (chain).
pl::State state_option(const std::string& option, const std::vector<std::string>& values, pl::RobotKind kind, std::size_t links) {
  const std::size_t want = kind == pl::RobotKind::point ? 2 : kind == pl::RobotKind::rigid ? 3 : links;
  if (values.size() != want) {
    const std::string form = kind == pl::RobotKind::point ? "X Y" : kind == pl::RobotKind::rigid ? "X Y THETA (degrees)" : std::to_string(links) + " joint angles (degrees)";
    throw InvalidArgument(option + ": this problem's states are " + form + ", got " + apps::count(values.size(), "value", "values"));
  }
  pl::State s;
  for (const std::string& v : values) s.push_back(number(option, v));
  if (kind == pl::RobotKind::rigid) s[2] *= kDegrees;
  if (kind == pl::RobotKind::chain) {
    for (double& a : s) a *= kDegrees;
  }
  return s;
}

Setup make_setup(const Options& o, const Scene& scene) {
  Setup out;
  const bool rigid_asked = !o.robot.rect.empty() || (!o.robot.file.empty() && o.robot.file != "point");
  const bool point_asked = o.robot.point || o.robot.file == "point";
  if (apps::wants_chain(scene, o.chain, rigid_asked || point_asked)) {
    if (rigid_asked || point_asked) throw apps::UsageError("--chain and --robot/--robot-rect/--point name two robots: give one");
    out.kind = pl::RobotKind::chain;
    out.chain = apps::choose_chain(scene, o.chain);
    const std::size_t n = out.chain->links.size();
    pl::State start, goal;
    auto from_scene = [&](const std::vector<Decimal>& degrees, const char* what) {
      if (!out.chain->scene || degrees.empty()) {
        throw apps::UsageError(std::string("the chain needs a ") + what + ": give --" + what + " A1 ... AN (degrees)");
      }
      pl::State s;
      for (const Decimal& d : degrees) s.push_back(d.to_double() * kDegrees);
      return s;
    };
    start = o.start.empty() ? from_scene(out.chain->scene ? out.chain->scene->start_degrees : std::vector<Decimal>{}, "start")
                            : state_option("--start", o.start, out.kind, n);
    goal = o.goal.empty() ? from_scene(out.chain->scene ? out.chain->scene->goal_degrees : std::vector<Decimal>{}, "goal")
                          : state_option("--goal", o.goal, out.kind, n);
    out.problem = pl::Problem::chain(scene, CollisionRobot::chain(out.chain->links), out.chain->base, start, goal);
    return out;
  }
  if (!o.chain.base.empty() || !o.chain.length.empty() || !o.chain.width.empty()) {
    throw apps::UsageError("--base, --link-length and --link-width are for a chain: give --chain N");
  }
  apps::RobotOptions robot = o.robot;
  if (robot.file == "point") {
    robot.file.clear();
    robot.point = true;
  }
  const apps::ChosenRobot chosen = apps::choose_robot(scene, robot);
  out.kind = chosen.robot.is_point() ? pl::RobotKind::point : pl::RobotKind::rigid;
  out.rigid = chosen;
  auto end = [&](const std::vector<std::string>& values, const std::optional<Placement>& placement, const char* what) {
    if (!values.empty()) return state_option(std::string("--") + what, values, out.kind, 0);
    if (!placement) throw apps::UsageError(o.scene + " has no " + what + ": give --" + what);
    const Pose2 p = placement->to_pose();
    return out.kind == pl::RobotKind::point ? pl::State{p.position.x(), p.position.y()}
                                            : pl::State{p.position.x(), p.position.y(), p.theta};
  };
  const pl::State start = end(o.start, scene.start, "start"), goal = end(o.goal, scene.goal, "goal");
  if (out.kind == pl::RobotKind::point) {
    out.problem = pl::Problem::point(scene, {start[0], start[1]}, {goal[0], goal[1]});
  } else {
    out.problem = pl::Problem::rigid(scene, CollisionRobot::rigid(chosen.robot), Pose2{{start[0], start[1]}, start[2]},
                                     Pose2{{goal[0], goal[1]}, goal[2]});
  }
  return out;
}

// The state as printed and in --json: [x, y], [x, y, theta_degrees] or joint angles in degrees.
std::vector<double> shown(const pl::State& s, pl::RobotKind kind) {
  std::vector<double> out = s;
  if (kind == pl::RobotKind::rigid) out[2] /= kDegrees;
  if (kind == pl::RobotKind::chain) {
    for (double& a : out) a /= kDegrees;
  }
  return out;
}

// The exact shortest length the plan can be compared with: for the point, the visibility
// graph's; for a rigid robot whose start and goal headings are equal, the C-space visibility
// graph's at that heading (the shortest path that never turns: a turning path may be shorter).
std::optional<double> shortest_length(const Scene& scene, const Setup& setup) {
  const pl::Problem& p = *setup.problem;
  VisibilityOptions options;
  if (setup.kind == pl::RobotKind::rigid) {
    if (p.start()[2] != p.goal()[2]) return std::nullopt;
    options.robot = setup.rigid->robot.shape;
    options.theta_degrees = p.start()[2] / kDegrees;
  } else if (setup.kind != pl::RobotKind::point) {
    return std::nullopt;
  }
  const VisibilityGraph graph(scene, options);
  auto exact = [](double x, double y) { return ExactPoint2{Decimal::from_double(x), Decimal::from_double(y)}; };
  const ShortestPath sp = graph.shortest_path(exact(p.start()[0], p.start()[1]), exact(p.goal()[0], p.goal()[1]));
  if (sp.status != PathStatus::found) return std::nullopt;
  return sp.length;
}

// The length of the path's positions alone (the optimality ratio compares positions).
double position_length(const std::vector<pl::State>& path) {
  double sum = 0;
  for (std::size_t i = 1; i < path.size(); ++i) sum += std::hypot(path[i][0] - path[i - 1][0], path[i][1] - path[i - 1][1]);
  return sum;
}

// The robot's outline (world frame) at a state: the rigid robot's polygon, or each chain link
// (two ends, or four corners for a wide link).
std::vector<std::vector<Point2>> outlines(const Setup& setup, const pl::State& s) {
  std::vector<std::vector<Point2>> out;
  if (setup.kind == pl::RobotKind::rigid) {
    const Eigen::Rotation2Dd turn(s[2]);
    std::vector<Point2> ring;
    for (const ExactPoint2& v : setup.rigid->robot.shape.vertices) ring.push_back(turn * v.approx() + Point2(s[0], s[1]));
    out.push_back(ring);
  } else if (setup.kind == pl::RobotKind::chain) {
    out = apps::link_outlines(setup.chain->links, ChainPose{setup.chain->base, s});
  }
  return out;
}

// A point in the plane that stands for a state in pictures: the position, or the chain's tip.
Point2 plane_point(const Setup& setup, const pl::State& s) {
  if (setup.kind != pl::RobotKind::chain) return {s[0], s[1]};
  return chain_link_ends(setup.chain->links, ChainPose{setup.chain->base, s}).back().second;
}

std::string picture(const Options& o, const Scene& scene, const Setup& setup, const pl::PlanResult& r) {
  const SvgPalette palette;
  Scene shown_scene = scene;
  shown_scene.robot.reset();
  shown_scene.chain.reset();
  SvgCanvas canvas = draw_scene(shown_scene, palette);
  canvas.title("cspace-plan: " + o.scene + ", " + r.planner + ", " + pl::to_string(r.status) +
               (r.path.empty() ? std::string() : ", length " + shortest(r.length)));
  if (o.show_graph) {
    const SvgStyle edge{"none", "#b3b6b7", 0.6, 1.0, ""};
    for (const auto& [a, b] : r.graph) canvas.segment(SvgLayer::graph_edges, plane_point(setup, a), plane_point(setup, b), edge);
    canvas.legend(SvgSwatch::line, edge,
                  std::string("planner graph") + (setup.kind == pl::RobotKind::point ? "" : setup.kind == pl::RobotKind::rigid ? " (positions)" : " (chain tips)"));
  }
  if (r.path.empty()) return canvas.str();
  // The robot at poses along the path: every path state, and states between them so that no
  // two drawn poses are far apart.
  std::vector<pl::State> poses;
  const pl::Problem& p = *setup.problem;
  double total = 0;
  for (std::size_t i = 1; i < r.path.size(); ++i) total += p.distance(r.path[i - 1], r.path[i]);
  const double spacing = total > 0 ? total / 24 : 1;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    const double d = p.distance(r.path[i], r.path[i + 1]);
    const int n = std::max(1, static_cast<int>(std::ceil(d / spacing)));
    for (int k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / n;
      pl::State s = r.path[i];
      for (std::size_t j = 0; j < s.size(); ++j) {
        const bool angle = setup.kind == pl::RobotKind::chain || (setup.kind == pl::RobotKind::rigid && j == 2);
        double delta = r.path[i + 1][j] - s[j];
        if (angle) {
          delta = std::remainder(delta, 2 * M_PI);
        }
        s[j] += t * delta;
      }
      poses.push_back(s);
    }
  }
  poses.push_back(r.path.back());
  const SvgStyle ghost{"none", "#5d6d7e", 0.8, 1.0, ""};
  if (setup.kind != pl::RobotKind::point) {
    for (const pl::State& s : poses) {
      for (const auto& ring : outlines(setup, s)) {
        if (ring.size() == 2) canvas.segment(SvgLayer::robots, ring[0], ring[1], ghost);
        else canvas.polygon(SvgLayer::robots, ring, {}, ghost);
      }
    }
    canvas.legend(SvgSwatch::line, ghost, setup.kind == pl::RobotKind::rigid ? "robot along the path" : "chain along the path");
  }
  std::vector<Point2> line;
  for (const pl::State& s : (setup.kind == pl::RobotKind::chain ? poses : r.path)) line.push_back(plane_point(setup, s));
  const SvgStyle path_style{"none", "#c0392b", 2.0, 1.0, ""};
  canvas.polyline(SvgLayer::paths, line, path_style);
  canvas.legend(SvgSwatch::line, path_style, setup.kind == pl::RobotKind::chain ? "path of the chain's tip" : "path");
  if (o.animate && setup.kind != pl::RobotKind::point) {
    // One frame per drawn pose, each shown for an equal share of a 6-second loop.
    const SvgStyle moving{"#aed6f1", "#1b4f72", 2.5, 0.6, ""};
    for (std::size_t f = 0; f < poses.size(); ++f) {
      for (const auto& ring : outlines(setup, poses[f])) canvas.frame(SvgLayer::robots, ring, ring.size() > 2, moving, f, poses.size(), 6.0);
    }
    canvas.legend(SvgSwatch::area, moving, "moving along the path (animated)");
  }
  return canvas.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Plans a path with OMPL for a point, a rigid robot (box or polygon, in SE(2)) or a planar chain\n"
               "on a fixed base, with validity from the FCL collision world; every path is re-checked with\n"
               "the certified motion check before it is reported.",
               "cspace-plan"};
  apps::show_defaults(app);
  Options o;
  app.add_option("SCENE", o.scene, "scene file (.scene, .wkt or .poly)")->check(apps::file_name());
  apps::add_robot_options(app, o.robot);
  apps::add_chain_options(app, o.chain);
  app.add_option("--start", o.start, "start: X Y (point), X Y THETA (degrees), or the chain's joint angles (degrees); default: the scene's")
      ->expected(-1);
  app.add_option("--goal", o.goal, "goal, as --start; default: the scene's")->expected(-1);
  app.add_option("--planner", o.planner, "planner name (--list-planners)");
  app.add_option("--time", o.time, "seconds the planner may run")->check(apps::real_number(0));
  app.add_option("--seed", o.seed, "seed of OMPL's random generators, 1 to 4294967295 (same seed, same path)")
      ->check(apps::whole_number(1, 4294967295L));
  app.add_option("--param", o.params, "planner parameter NAME=VALUE (e.g. goal_bias=0.1 for RTP); repeatable");
  app.add_option("--motion", o.motion, "motion check while planning: certified, or discrete (OMPL's resolution check)")
      ->check(apps::one_of({"certified", "discrete"}));
  app.add_flag("--simplify", o.simplify, "shorten the path with OMPL's PathSimplifier");
  app.add_option("--svg", o.svg, "draw the scene, the path and the robot along it")->check(apps::file_name());
  app.add_flag("--show-graph", o.show_graph, "with --svg: the planner's graph too (positions; a chain's tips)");
  app.add_flag("--animate", o.animate, "with --svg: the robot moves along the path in a browser");
  app.add_flag("--json", o.json, "print JSON");
  app.add_flag("--list-planners", o.list, "print the planner names and exit");
  app.add_flag("--verbose", o.verbose, "let OMPL print its progress messages on stderr");

  return apps::run(app, argc, argv, [&] {
    pl::quiet_ompl(!o.verbose);
    if (o.list) {
      for (const std::string& name : pl::planner_names()) std::cout << name << '\n';
      return 0;
    }
    if (o.scene.empty()) throw apps::UsageError("give a SCENE file (or --list-planners)");
    if ((o.show_graph || o.animate) && o.svg.empty()) throw apps::UsageError("--show-graph and --animate draw: give --svg OUT");
    // OMPL takes a seed only before its first random generator exists: set it first of all.
    bool seeded = false;
    if (o.seed) seeded = pl::seed_ompl(*o.seed);
    const Scene scene = read_scene_file(o.scene);
    const Setup setup = make_setup(o, scene);
    pl::PlanRequest request;
    request.planner = o.planner;
    request.time = o.time;
    request.simplify = o.simplify;
    request.motion = o.motion == "discrete" ? MotionCheck::discrete : MotionCheck::certified;
    request.keep_graph = o.show_graph;
    for (const std::string& kv : o.params) {
      const std::size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) throw apps::UsageError("--param takes NAME=VALUE, got '" + kv + "'");
      request.parameters[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    const std::vector<std::string> names = pl::planner_names();
    if (std::find(names.begin(), names.end(), o.planner) == names.end()) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      throw InvalidArgument("unknown planner '" + o.planner + "'; known planners: " + list);
    }
    pl::PlanResult r = pl::plan(*setup.problem, request);
    r.seeded = seeded;  // r.seed is the seed OMPL used
    std::optional<double> best;
    // The ratio compares paths that reach the goal, in a bounded scene (the visibility graph of an
    // unbounded one may go around what the planner's bounds cut off).
    if (r.status == pl::PlanStatus::exact && scene.bounds) best = shortest_length(scene, setup);
    const double moved = position_length(r.path), moved_before = position_length(r.unsimplified_path);
    const std::string ratio_meaning = setup.kind == pl::RobotKind::point
                                          ? "path length / the exact shortest length (visibility graph)"
                                          : "path's position length / the exact shortest length at the start's heading without turning (C-space visibility graph)";
    std::string report;
    if (o.json) {
      nlohmann::json path = nlohmann::json::array();
      for (const pl::State& s : r.path) path.push_back(shown(s, setup.kind));
      nlohmann::json j{{"scene", o.scene},
                       {"robot", setup.kind == pl::RobotKind::point ? "point" : setup.kind == pl::RobotKind::rigid ? setup.rigid->robot.name : setup.chain->name},
                       {"kind", setup.kind == pl::RobotKind::point ? "point" : setup.kind == pl::RobotKind::rigid ? "rigid" : "chain"},
                       {"planner", r.planner},
                       {"status", pl::to_string(r.status)},
                       {"seconds", r.seconds},
                       {"length", r.status == pl::PlanStatus::none ? nlohmann::json(nullptr) : nlohmann::json(r.length)},
                       {"unsimplified_length", r.status == pl::PlanStatus::none ? nlohmann::json(nullptr) : nlohmann::json(r.unsimplified_length)},
                       {"simplified", o.simplify},
                       {"certified", r.certified},
                       {"path", path},
                       {"graph_states", r.graph_states},
                       {"graph_edges", r.graph_edges},
                       {"state_checks", r.state_checks},
                       {"motion_checks", r.motion_checks},
                       {"motion_states", r.motion_states},
                       {"motion", o.motion},
                       {"seed", r.seed},
                       {"requested_seed", o.seed ? nlohmann::json(*o.seed) : nlohmann::json(nullptr)},
                       {"goal_distance", r.status == pl::PlanStatus::none ? nlohmann::json(nullptr) : nlohmann::json(r.goal_distance)},
                       {"rejected_by_certified_check", !r.rejected_path.empty()},
                       {"seeded", o.seed ? nlohmann::json(seeded) : nlohmann::json(nullptr)}};
      if (best) {
        j["shortest_length"] = *best;
        j["optimality_ratio"] = (setup.kind == pl::RobotKind::point ? r.length : moved) / *best;
        if (o.simplify) j["unsimplified_optimality_ratio"] = (setup.kind == pl::RobotKind::point ? r.unsimplified_length : moved_before) / *best;
        j["optimality_ratio_meaning"] = ratio_meaning;
      }
      report = apps::json_text(j);
    } else {
      std::ostringstream out;
      out << "scene: " << o.scene << "\nrobot: "
          << (setup.kind == pl::RobotKind::point ? std::string("point")
              : setup.kind == pl::RobotKind::rigid ? setup.rigid->robot.name + " (" + setup.rigid->source + ", SE(2))"
                                                   : "chain " + setup.chain->name + " (" + apps::count(setup.chain->links.size(), "link", "links") + ")")
          << "\nplanner: " << r.planner << " (" << shortest(o.time) << " s limit, " << o.motion << " motions"
          << ", seed " << r.seed << (o.seed && !seeded ? " (the requested seed came too late for OMPL)" : "") << ")\nstatus: "
          << pl::to_string(r.status) << "\nsolve time: " << apps::milliseconds(r.seconds) << '\n';
      if (!r.rejected_path.empty()) {
        out << "the planner's path (" << apps::count(r.rejected_path.size(), "state", "states")
            << ") failed the certified re-check: a motion of it collides (a discrete check stepped through an obstacle), so no path is reported\n";
      }
      if (r.status == pl::PlanStatus::approximate) out << "distance left to the goal: " << shortest(r.goal_distance) << '\n';
      if (r.status != pl::PlanStatus::none) {
        out << "path: " << apps::count(r.path.size(), "state", "states") << ", length " << shortest(r.length);
        if (o.simplify) out << " (" << shortest(r.unsimplified_length) << " before simplification)";
        out << "\ncertified re-check: " << (r.certified ? "every motion free" : "FAILED: a motion of the path collides") << '\n';
        if (best) {
          out << "optimality ratio: " << shortest((setup.kind == pl::RobotKind::point ? r.length : moved) / *best);
          if (o.simplify) out << " (" << shortest((setup.kind == pl::RobotKind::point ? r.unsimplified_length : moved_before) / *best) << " before simplification)";
          out << "; " << ratio_meaning << " = " << shortest(*best) << '\n';
        }
      }
      out << "graph: " << apps::count(r.graph_states, "state", "states") << ", " << apps::count(r.graph_edges, "edge", "edges")
          << "\ncollision checks: " << r.state_checks << " states, " << r.motion_checks << " motions (" << r.motion_states
          << " states along them)\n";
      report = out.str();
    }
    if (!o.svg.empty()) write_file_atomically(o.svg, picture(o, scene, setup, r));
    std::cout << report;
    return 0;
  });
}
