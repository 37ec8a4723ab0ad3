// SPDX-License-Identifier: MIT
// cspace-check: is a robot at a pose free or colliding (FCL), what does it hit, and how far is
// it from the nearest obstacle; many poses from a file; a C-space slice drawn against the exact
// C-obstacles.
#include <cspace/cspace.hpp>

#include "../common/cli.hpp"
#include "../common/format.hpp"
#include "../common/json.hpp"
#include "../common/robot.hpp"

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
  std::vector<std::string> pose;
  bool json = false, slice = false;
  int slice_cells = 120;
};

std::string hit_text(const CollisionHit& h) { return h.colliding ? "colliding " + h.what : std::string("free"); }

// `X Y THETA` a line (THETA in degrees); blank lines and # comments allowed. ParseError at the
// offending token.
std::vector<Pose2> read_poses(const std::string& path) {
  const std::string text = read_text_file(path);
  std::vector<Pose2> out;
  std::istringstream lines(text);
  std::string line;
  for (std::size_t number = 1; std::getline(lines, line); ++number) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::vector<std::string> tokens;
    for (std::string w; words >> w;) tokens.push_back(w);
    if (tokens.empty()) continue;
    if (tokens.size() != 3) {
      throw ParseError(path, number, 1, "a pose is 'X Y THETA_DEGREES', got " + std::to_string(tokens.size()) + " values");
    }
    double v[3];
    for (int k = 0; k < 3; ++k) {
      try {
        const Decimal d = Decimal::parse(tokens[k]);
        check_coordinate_range(d);
        v[k] = d.to_double();
      } catch (const InvalidArgument& e) {
        throw ParseError(path, number, line.find(tokens[k]) + 1, e.what());
      }
    }
    out.push_back(Pose2{{v[0], v[1]}, v[2] * kDegrees});
  }
  return out;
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
  const SvgStyle free_cell{"#d5f5e3", "none", 0.0, 1.0, ""}, hit_cell{"#f5b7b1", "none", 0.0, 1.0, ""};
  std::size_t colliding = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Point2 c(view.min.x() + (i + 0.5) * w, view.min.y() + (j + 0.5) * h);
      const bool bad = world.collides(robot, Pose2{c, pose.theta}).colliding;
      colliding += bad;
      const Point2 lo = c - Point2(w / 2, h / 2), hi = c + Point2(w / 2, h / 2);
      canvas.polygon(SvgLayer::bounds, {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}, {}, bad ? hit_cell : free_cell);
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
               "clearance (the distance to the nearest obstacle or wall). --poses FILE checks many poses;\n"
               "--slice draws the C-space slice at the pose's heading against the exact C-obstacles.",
               "cspace-check"};
  apps::show_defaults(app);
  Options o;
  app.add_option("SCENE", o.scene, "scene file (.scene, .wkt or .poly)")->required()->check(apps::file_name());
  apps::add_robot_options(app, o.robot);
  app.add_option("--pose", o.pose, "the robot's pose, THETA in degrees (default: the scene's start)")
      ->expected(3)
      ->type_name("X Y THETA")
      ->check(apps::decimal_number());
  app.add_option("--poses", o.poses, "check every pose of FILE ('X Y THETA' a line); one verdict a line")
      ->check(apps::file_name());
  app.add_option("--svg", o.svg, "draw the robot at the pose over the scene (or the slice)")->check(apps::file_name());
  app.add_flag("--slice", o.slice, "with --svg: the C-space slice at the pose's heading instead of the robot");
  app.add_option("--slice-cells", o.slice_cells, "cells per side of the slice's grid")->check(apps::whole_number(1, 2000));
  app.add_flag("--json", o.json, "print JSON");

  return apps::run(app, argc, argv, [&] {
    if (o.slice && o.svg.empty()) throw apps::UsageError("--slice draws a picture: give --svg OUT");
    const Scene scene = read_scene_file(o.scene);
    const apps::ChosenRobot chosen = apps::choose_robot(scene, o.robot);
    if (chosen.robot.is_point()) {
      throw apps::UsageError("cspace-check needs a robot with an outline: --robot FILE, --robot-rect W H, or a scene robot");
    }
    const CollisionWorld world(scene);
    const CollisionRobot robot = CollisionRobot::rigid(chosen.robot);
    if (!o.poses.empty()) {
      const std::vector<Pose2> poses = read_poses(o.poses);
      std::ostringstream out;
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<CollisionHit> hits;
      hits.reserve(poses.size());
      for (const Pose2& p : poses) hits.push_back(world.collides(robot, p));
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      for (const CollisionHit& h : hits) out << hit_text(h) << '\n';
      std::cout << out.str();
      std::cerr << "cspace-check: " << apps::count(poses.size(), "pose", "poses") << " in " << apps::milliseconds(seconds)
                << ": " << shortest(std::round(seconds > 0 ? static_cast<double>(poses.size()) / seconds : 0.0))
                << " checks per second\n";
      return 0;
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
