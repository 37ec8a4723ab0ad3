// SPDX-License-Identifier: MIT
// cspace-check: is a robot at a pose free or colliding (FCL), what does it hit, and how far is
// it from the nearest obstacle; many poses from a file; a C-space slice drawn against the exact
// C-obstacles.
#include <cspace/cspace.hpp>

#include "../common/chain.hpp"
#include "../common/cli.hpp"
#include "../common/format.hpp"
#include "../common/json.hpp"
#include "../common/robot.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

namespace {

using namespace cspace;
using apps::shortest;

constexpr double kDegrees = M_PI / 180.0;

struct Options {
  std::string scene, svg, poses;
  apps::RobotOptions robot;
  apps::ChainOptions chain;
  std::vector<std::string> pose, joints;
  bool json = false, slice = false;
  int slice_cells = 120;
};

std::string hit_text(const CollisionHit& h) { return h.colliding ? "colliding " + h.what : std::string("free"); }

// Rows of `count` numbers (`X Y THETA` for a rigid robot, N joint angles for a chain; degrees),
// blank lines and # comments allowed. ParseError at the offending token.
std::vector<std::vector<double>> read_rows(const std::string& path, std::size_t count, const std::string& what) {
  const std::string text = read_text_file(path);
  std::vector<std::vector<double>> out;
  std::istringstream lines(text);
  std::string line;
  for (std::size_t number = 1; std::getline(lines, line); ++number) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::vector<std::string> tokens;
    for (std::string w; words >> w;) tokens.push_back(w);
    if (tokens.empty()) continue;
    if (tokens.size() != count) {
      throw ParseError(path, number, 1, "a pose is " + what + ", got " + apps::count(tokens.size(), "value", "values"));
    }
    std::vector<double> row;
    std::size_t from = 0;
    for (const std::string& t : tokens) {
      const std::size_t column = line.find(t, from);
      from = column + t.size();
      try {
        const Decimal d = Decimal::parse(t);
        check_coordinate_range(d);
        row.push_back(d.to_double());
      } catch (const InvalidArgument& e) {
        throw ParseError(path, number, column + 1, e.what());
      }
    }
    out.push_back(std::move(row));
  }
  return out;
}

// Checks every pose of o.poses; one verdict a line on stdout, the rate on stderr.
template <class Check>
int check_many(std::size_t poses, Check check) {
  std::ostringstream out;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<CollisionHit> hits;
  hits.reserve(poses);
  for (std::size_t i = 0; i < poses; ++i) hits.push_back(check(i));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const CollisionHit& h : hits) out << hit_text(h) << '\n';
  std::cout << out.str();
  std::cerr << "cspace-check: " << apps::count(poses, "pose", "poses") << " in " << apps::milliseconds(seconds) << ": "
            << shortest(std::round(seconds > 0 ? static_cast<double>(poses) / seconds : 0.0)) << " checks per second\n";
  return 0;
}

std::string degrees_text(const std::vector<double>& degrees) {
  std::string out;
  for (double a : degrees) out += (out.empty() ? "" : " ") + shortest(a);
  return out;
}

// The chain at its pose over the scene: each link a segment (or its rectangle), the joints as
// dots, red when the chain collides.
std::string chain_picture(const Options& o, const Scene& scene, const apps::ChosenChain& chosen, const ChainPose& pose,
                          const CollisionHit& hit) {
  const SvgPalette palette;
  Scene shown = scene;
  shown.start.reset();
  shown.goal.reset();
  shown.robot.reset();
  shown.chain.reset();
  SvgCanvas canvas = draw_scene(shown, palette);
  canvas.title("cspace-check: " + o.scene + ", chain " + chosen.name + " (" + apps::count(chosen.links.size(), "link", "links") +
               ") at base (" + shortest(pose.base.position.x()) + ", " + shortest(pose.base.position.y()) + ") " +
               shortest(chosen.base_degrees) + " degrees: " + hit_text(hit));
  const std::string colour = hit.colliding ? "#c0392b" : "#1f618d";
  const SvgStyle line{"none", colour, 2.5, 1.0, ""}, body{colour, colour, 1.0, 0.35, ""}, joint{colour, "white", 1.0, 1.0, ""};
  const auto ends = chain_link_ends(chosen.links, pose);
  const auto rings = apps::link_outlines(chosen.links, pose);
  for (std::size_t i = 0; i < rings.size(); ++i) {
    if (rings[i].size() > 2) {
      canvas.polygon(SvgLayer::robots, rings[i], {}, body, "link " + std::to_string(i + 1));
    } else {
      canvas.segment(SvgLayer::robots, rings[i][0], rings[i][1], line);
    }
  }
  for (const auto& e : ends) canvas.marker(SvgLayer::markers, e.first, 3.0, joint);
  canvas.marker(SvgLayer::markers, ends.back().second, 3.0, joint);
  canvas.legend(SvgSwatch::line, line, std::string("chain ") + (hit.colliding ? "colliding with " + hit.what : "free"));
  return canvas.str();
}

// cspace-check for a chain: one pose (--joints, else the scene chain's start, else straight),
// or every row of --poses.
int check_chain(const Options& o, const Scene& scene) {
  if (o.pose.size() == 3) throw apps::UsageError("--pose places a rigid robot; a chain takes --base X Y THETA and --joints A1 ... AN");
  if (o.slice) throw apps::UsageError("--slice draws a rigid robot's C-space slice; it is not drawn for a chain");
  const apps::ChosenChain chosen = apps::choose_chain(scene, o.chain);
  const std::size_t n = chosen.links.size();
  const CollisionWorld world(scene);
  const CollisionRobot robot = CollisionRobot::chain(chosen.links);
  if (!o.poses.empty()) {
    const auto rows = read_rows(o.poses, n, std::to_string(n) + " joint angles in degrees (one per link)");
    return check_many(rows.size(), [&](std::size_t i) {
      std::vector<double> joints;
      for (double d : rows[i]) joints.push_back(d * kDegrees);
      return world.collides(robot, ChainPose{chosen.base, joints});
    });
  }
  std::vector<double> degrees(n, 0.0);  // as given, for printing
  if (!o.joints.empty()) {
    degrees = apps::joint_degrees("--joints", o.joints, n);
  } else if (chosen.scene && !chosen.scene->start_degrees.empty()) {
    degrees.clear();
    for (const Decimal& d : chosen.scene->start_degrees) degrees.push_back(d.to_double());
  }
  std::vector<double> joints;
  for (double d : degrees) joints.push_back(d * kDegrees);
  const ChainPose pose{chosen.base, joints};
  const CollisionHit hit = world.collides(robot, pose);
  const Clearance clear = world.clearance(robot, pose);
  std::string report;
  if (o.json) {
    std::vector<nlohmann::json> links;
    for (const ChainLink& l : chosen.links) links.push_back({{"length", l.length}, {"width", l.width}});
    report = apps::json_text({{"scene", o.scene},
                              {"robot", {{"name", chosen.name}, {"source", chosen.source}, {"kind", "chain"}}},
                              {"chain", {{"links", links},
                                         {"base", {pose.base.position.x(), pose.base.position.y(), chosen.base_degrees}},
                                         {"joints", degrees}}},
                              {"colliding", hit.colliding},
                              {"hit", hit.colliding ? nlohmann::json(hit.what) : nlohmann::json(nullptr)},
                              {"clearance", clear.distance},
                              {"nearest", clear.what.empty() ? nlohmann::json(nullptr) : nlohmann::json(clear.what)}});
  } else {
    const bool same = std::all_of(chosen.links.begin(), chosen.links.end(), [&](const ChainLink& l) {
      return l.length == chosen.links[0].length && l.width == chosen.links[0].width;
    });
    report = "scene: " + o.scene + "\nrobot: chain " + chosen.name + " (" + chosen.source + ", " +
             apps::count(n, "link", "links") +
             (same ? " " + shortest(chosen.links[0].length) + " long and " + shortest(chosen.links[0].width) + " wide" : std::string()) +
             ")\nbase: (" + shortest(pose.base.position.x()) + ", " + shortest(pose.base.position.y()) + ") at " +
             shortest(chosen.base_degrees) + " degrees\njoints: " + degrees_text(degrees) + " degrees\n" + hit_text(hit) +
             "\nclearance: " + shortest(clear.distance) + (clear.what.empty() ? std::string() : " (nearest: " + clear.what + ")") +
             "\n";
  }
  if (!o.svg.empty()) write_file_atomically(o.svg, chain_picture(o, scene, chosen, pose, hit));
  std::cout << report;
  return 0;
}

// The robot at the pose over the scene; or a slice: reference positions coloured by FCL, with
// the exact C-obstacle boundaries over them.
std::string picture(const Options& o, const Scene& scene, const apps::ChosenRobot& chosen, const Pose2& pose,
                    double degrees, const CollisionWorld& world, const CollisionRobot& robot, const CollisionHit& hit) {
  const SvgPalette palette;
  Scene shown = scene;
  shown.start.reset();
  shown.goal.reset();
  shown.robot.reset();
  SvgCanvas canvas = draw_scene(shown, palette);
  if (!o.slice) {
    canvas.title("cspace-check: " + o.scene + ", robot " + chosen.robot.name + " (" + chosen.source + ") at (" +
                 shortest(pose.position.x()) + ", " + shortest(pose.position.y()) + ") " + shortest(degrees) + " degrees: " +
                 hit_text(hit));
    const SvgStyle style = hit.colliding ? SvgStyle{"#c0392b", "#922b21", 1.5, 0.45, ""} : palette.robot;
    canvas.robot(chosen.robot.shape, pose, style);
    canvas.legend(SvgSwatch::area, style, std::string("robot ") + (hit.colliding ? "colliding with " + hit.what : "free"));
    return canvas.str();
  }
  canvas.title("cspace-check --slice: " + o.scene + ", robot " + chosen.robot.name + " at " + shortest(degrees) +
               " degrees: reference positions free or colliding (FCL), exact C-obstacle boundaries over them");
  const Box2 view = extent(scene);
  const int n = o.slice_cells;
  const double w = (view.max.x() - view.min.x()) / n, h = (view.max.y() - view.min.y()) / n;
  const SvgStyle free_cell{"#d5f5e3", "none", 0.0, 1.0, ""}, hit_cell{"#f5b7b1", "#f5b7b1", 0.6, 1.0, ""};
  // The view in the free colour, then each row's runs of colliding cells as one rectangle (a
  // cell per element would make a 120 x 120 slice several megabytes).
  canvas.polygon(SvgLayer::bounds, {view.min, {view.max.x(), view.min.y()}, view.max, {view.min.x(), view.max.y()}}, {},
                 free_cell);
  std::size_t colliding = 0;
  for (int j = 0; j < n; ++j) {
    int run = -1;  // first cell of the current colliding run
    for (int i = 0; i <= n; ++i) {
      const bool bad = i < n && world.collides(robot, Pose2{{view.min.x() + (i + 0.5) * w, view.min.y() + (j + 0.5) * h}, pose.theta}).colliding;
      colliding += bad;
      if (bad && run < 0) run = i;
      if (!bad && run >= 0) {
        const Point2 lo(view.min.x() + run * w, view.min.y() + j * h), hi(view.min.x() + i * w, view.min.y() + (j + 1) * h);
        canvas.polygon(SvgLayer::bounds, {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}, {}, hit_cell);
        run = -1;
      }
    }
  }
  canvas.legend(SvgSwatch::area, free_cell, "reference point free (FCL)");
  canvas.legend(SvgSwatch::area, hit_cell, "reference point colliding (FCL): " + std::to_string(colliding) + " of " +
                                               std::to_string(n * n));
  const SvgStyle boundary{"none", "#1a5276", 1.2, 1.0, ""};
  for (const Obstacle& ob : scene.obstacles) {
    for (const ApproxPolygon& p : cobstacle(ob.shape, chosen.robot.shape, degrees).polygons()) {
      canvas.polygon(SvgLayer::cobstacles, p.outer, p.holes, boundary, "C-obstacle of " + ob.name);
    }
  }
  canvas.legend(SvgSwatch::line, boundary, "exact C-obstacle boundaries (Minkowski sums)");
  return canvas.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Checks a robot at a pose against a scene with FCL: free or colliding, what it hits, and its\n"
               "clearance (the distance to the nearest obstacle or wall). The robot is rigid (--robot FILE,\n"
               "--robot-rect W H, the scene's) or a planar chain (--chain N, or the scene's chain) placed by\n"
               "--base and --joints. --poses FILE checks many poses;\n"
               "--slice draws the C-space slice at the pose's heading against the exact C-obstacles.",
               "cspace-check"};
  apps::show_defaults(app);
  Options o;
  app.add_option("SCENE", o.scene, "scene file (.scene, .wkt or .poly)")->required()->check(apps::file_name());
  apps::add_robot_options(app, o.robot);
  apps::add_chain_options(app, o.chain);
  app.add_option("--joints", o.joints, "the chain's joint angles in degrees, one per link (default: the scene chain's start)")
      ->expected(-1)
      ->type_name("A1 ... AN");
  app.add_option("--pose", o.pose, "the robot's pose, THETA in degrees (default: the scene's start)")
      ->expected(3)
      ->type_name("X Y THETA")
      ->check(apps::decimal_number());
  app.add_option("--poses", o.poses,
                 "check every pose of FILE ('X Y THETA' a line; a chain's N joint angles a line); one verdict a line")
      ->check(apps::file_name());
  app.add_option("--svg", o.svg, "draw the robot at the pose over the scene (or the slice)")->check(apps::file_name());
  app.add_flag("--slice", o.slice, "with --svg: the C-space slice at the pose's heading instead of the robot");
  app.add_option("--slice-cells", o.slice_cells, "cells per side of the slice's grid")->check(apps::whole_number(1, 2000));
  app.add_flag("--json", o.json, "print JSON");

  return apps::run(app, argc, argv, [&] {
    if (o.slice && o.svg.empty()) throw apps::UsageError("--slice draws a picture: give --svg OUT");
    if (!o.poses.empty() && (!o.svg.empty() || !o.joints.empty() || o.pose.size() == 3 || o.json)) {
      throw apps::UsageError("--poses checks every pose of a file; --pose, --joints, --svg and --json are for one pose");
    }
    const Scene scene = read_scene_file(o.scene);
    const bool rigid_asked = !o.robot.file.empty() || !o.robot.rect.empty();
    if (apps::wants_chain(scene, o.chain, rigid_asked)) {
      if (rigid_asked) throw apps::UsageError("--chain and --robot/--robot-rect name two robots: give one");
      return check_chain(o, scene);
    }
    if (!o.joints.empty() || !o.chain.base.empty() || !o.chain.length.empty() || !o.chain.width.empty()) {
      throw apps::UsageError("--joints, --base, --link-length and --link-width are for a chain: give --chain N");
    }
    const apps::ChosenRobot chosen = apps::choose_robot(scene, o.robot);
    if (chosen.robot.is_point()) {
      throw apps::UsageError("cspace-check needs a robot with an outline: --robot FILE, --robot-rect W H, --chain N, or a scene robot");
    }
    const CollisionWorld world(scene);
    const CollisionRobot robot = CollisionRobot::rigid(chosen.robot);
    if (!o.poses.empty()) {
      const auto rows = read_rows(o.poses, 3, "'X Y THETA_DEGREES'");
      return check_many(rows.size(), [&](std::size_t i) {
        return world.collides(robot, Pose2{{rows[i][0], rows[i][1]}, rows[i][2] * kDegrees});
      });
    }
    Pose2 pose;
    double degrees = 0;  // as given, for printing (radians and back would print 29.999999999999996)
    if (o.pose.size() == 3) {
      degrees = Decimal::parse(o.pose[2]).to_double();
      pose = Pose2{{Decimal::parse(o.pose[0]).to_double(), Decimal::parse(o.pose[1]).to_double()}, degrees * kDegrees};
    } else if (scene.start) {
      degrees = scene.start->theta_degrees.to_double();
      pose = scene.start->to_pose();
    } else {
      throw apps::UsageError(o.scene + " has no start: give --pose X Y THETA");
    }
    const CollisionHit hit = world.collides(robot, pose);
    const Clearance clear = world.clearance(robot, pose);
    std::string report;
    if (o.json) {
      report = apps::json_text({{"scene", o.scene},
                                {"robot", {{"name", chosen.robot.name}, {"source", chosen.source}}},
                                {"pose", {pose.position.x(), pose.position.y(), degrees}},
                                {"colliding", hit.colliding},
                                {"hit", hit.colliding ? nlohmann::json(hit.what) : nlohmann::json(nullptr)},
                                {"clearance", clear.distance},
                                {"nearest", clear.what.empty() ? nlohmann::json(nullptr) : nlohmann::json(clear.what)}});
    } else {
      report = "scene: " + o.scene + "\nrobot: " + chosen.robot.name + " (" + chosen.source + ", " +
               apps::count(robot.pieces(), "convex piece", "convex pieces") + ")\npose: (" + shortest(pose.position.x()) +
               ", " + shortest(pose.position.y()) + ") at " + shortest(degrees) + " degrees\n" +
               hit_text(hit) + "\nclearance: " + shortest(clear.distance) +
               (clear.what.empty() ? std::string() : " (nearest: " + clear.what + ")") + "\n";
    }
    if (!o.svg.empty()) write_file_atomically(o.svg, picture(o, scene, chosen, pose, degrees, world, robot, hit));
    std::cout << report;
    return 0;
  });
}
