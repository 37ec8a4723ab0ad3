// SPDX-License-Identifier: MIT
// Shared by the apps that take a robot: --robot FILE, --robot-rect W H, or the scene's own.
#pragma once

#include <cspace/cspace.hpp>

#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace cspace::apps {

/// A CLI11 validator: the text is a positive decimal (read exactly later).
inline CLI::Validator positive_decimal() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          const Decimal d = Decimal::parse(text);
          check_coordinate_range(d);
          if (d.sign() > 0) return {};
          return "must be positive, got " + text;
        } catch (const InvalidArgument& e) {
          return e.what();
        }
      },
      "POSITIVE");
}

/// A CLI11 validator: the text is a decimal number (read exactly later).
inline CLI::Validator decimal_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          check_coordinate_range(Decimal::parse(text));
          return {};
        } catch (const InvalidArgument& e) {
          return e.what();
        }
      },
      "DECIMAL");
}

/// The point of a two-value option such as --start X Y (validated by decimal_number()).
inline ExactPoint2 point_option(const std::vector<std::string>& xy) {
  return {Decimal::parse(xy.at(0)), Decimal::parse(xy.at(1))};
}

/// The robot options of an app: --robot FILE, --robot-rect W H, --point (mutually exclusive).
struct RobotOptions {
  std::string file;
  std::vector<std::string> rect;
  bool point = false;
};

/// Adds --robot FILE, --robot-rect W H and --point (mutually exclusive) to `app`.
inline void add_robot_options(CLI::App& app, RobotOptions& o) {
  auto* file = app.add_option("--robot", o.file,
                              "robot file: any scene file with a 'robot' statement (e.g. data/robots/box.scene); "
                              "default: the scene's own robot, else a point")
                   ->check(file_name());
  auto* rect = app.add_option("--robot-rect", o.rect, "a W x H box robot centred on its reference point")
                   ->expected(2)
                   ->type_name("W H")
                   ->check(positive_decimal());
  auto* point = app.add_flag("--point", o.point, "plan for a point even when the scene names a robot");
  file->excludes(rect)->excludes(point);
  rect->excludes(point);
}

/// The robot chosen, and where it came from (for the report).
struct ChosenRobot {
  Robot robot;
  std::string source;  ///< "--robot FILE", "--robot-rect", "the scene's", "point"
};

/// The robot the options name: `--robot FILE` (any scene file with a `robot` statement),
/// `--robot-rect W H` (a W x H box centred on its reference point; W and H read exactly),
/// `--point`, or else the scene's own robot, or else a point robot.
inline ChosenRobot choose_robot(const Scene& scene, const RobotOptions& o) {
  if (!o.file.empty()) {
    const Scene holder = read_scene_file(o.file);
    if (!holder.robot) throw ParseError(o.file, 1, 1, "the file has no 'robot' statement");
    return {*holder.robot, "--robot " + o.file};
  }
  if (o.rect.size() == 2) {
    // Checked by positive_decimal() at parse time.
    const Decimal w = Decimal::parse(o.rect[0]);
    const Decimal h = Decimal::parse(o.rect[1]);
    const Decimal half = Decimal::parse("0.5");
    return {Robot{"rect", make_rectangle(-(w * half), -(h * half), w, h)}, "--robot-rect"};
  }
  if (!o.point && scene.robot && !scene.robot->is_point()) return {*scene.robot, "the scene's"};
  return {Robot{"point", {}}, "point"};
}

/// The heading (degrees) an app that plans at one fixed heading uses: `--theta` when given,
/// else the scene's start heading (which the goal's must equal: a translating robot cannot
/// turn on the way; an error at the goal's line otherwise), else 0.
inline double one_heading(const Scene& scene, const std::optional<double>& theta) {
  if (theta) return *theta;
  if (scene.start && scene.goal && scene.start->theta_degrees != scene.goal->theta_degrees) {
    const std::string message = "the scene's start heading (" + scene.start->theta_degrees.to_string() +
                                ") and goal heading (" + scene.goal->theta_degrees.to_string() +
                                ") differ, and the robot only translates: give --theta DEG";
    const SourceLocation& at = scene.goal->source;
    if (at.known()) throw ParseError(at.path, at.line, at.column, message);
    throw Error(message);
  }
  if (scene.start) return scene.start->theta_degrees.to_double();
  if (scene.goal) return scene.goal->theta_degrees.to_double();
  return 0.0;
}

/// Tells on stderr that an app which plans for a point does not use the scene's robot.
inline void note_point_only(const Scene& scene, const char* app) {
  if (scene.robot && !scene.robot->is_point()) {
    std::cerr << app << ": note: plans for a point robot; the scene's robot '" << scene.robot->name << "' is not used\n";
  }
}

}  // namespace cspace::apps
