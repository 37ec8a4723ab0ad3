// SPDX-License-Identifier: MIT
// Shared by the apps that take a robot: --robot FILE, --robot-rect W H, or the scene's own.
#pragma once

#include <cspace/cspace.hpp>

#include <CLI/CLI.hpp>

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

/// Adds --robot FILE and --robot-rect W H (mutually exclusive) to `app`.
inline void add_robot_options(CLI::App& app, std::string& robot_file, std::vector<std::string>& robot_rect) {
  auto* file = app.add_option("--robot", robot_file,
                              "robot file: any scene file with a 'robot' statement (e.g. data/robots/box.scene)");
  auto* rect = app.add_option("--robot-rect", robot_rect, "a W x H box robot centred on its reference point")
                   ->expected(2)
                   ->type_name("W H")
                   ->check(positive_decimal());
  file->excludes(rect);
}

/// The robot the options name: `--robot FILE` (any scene file with a `robot` statement),
/// `--robot-rect W H` (a W x H box centred on its reference point; W and H read exactly), or
/// else the scene's own robot, or else a point robot.
inline Robot choose_robot(const Scene& scene, const std::string& robot_file,
                          const std::vector<std::string>& robot_rect) {
  if (!robot_file.empty()) {
    const Scene holder = read_scene_file(robot_file);
    if (!holder.robot) throw ParseError(robot_file, 1, 1, "the file has no 'robot' statement");
    return *holder.robot;
  }
  if (robot_rect.size() == 2) {
    // Checked by positive_decimal() at parse time.
    const Decimal w = Decimal::parse(robot_rect[0]);
    const Decimal h = Decimal::parse(robot_rect[1]);
    const Decimal half = Decimal::parse("0.5");
    return Robot{"rect", make_rectangle(-(w * half), -(h * half), w, h)};
  }
  if (scene.robot) return *scene.robot;
  return Robot{"point", {}};
}

}  // namespace cspace::apps
