// SPDX-License-Identifier: MIT
// cspace-bug: Bug 1 and Bug 2 for a point robot with a tactile sensor.
#include <cspace/cspace.hpp>

#include "../common/cli.hpp"
#include "../common/json.hpp"
#include "../common/format.hpp"
#include "../common/robot.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>

namespace {

using namespace cspace;
using apps::point_text;
using apps::shortest;

struct Options {
  std::string scene, algorithm = "bug2", svg;
  std::vector<std::string> start, goal;
  bool right = false, json = false;
};

void add_common(CLI::App& app, Options& o) {
  app.add_option("SCENE", o.scene, "scene file (.scene, .wkt or .poly)")->required()->check(cspace::apps::file_name());
  app.add_option("--start", o.start, "start point (default: the scene's)")->expected(2)->allow_extra_args(false)->type_name("X Y")
      ->check(cspace::apps::decimal_number());
  app.add_option("--goal", o.goal, "goal point (default: the scene's)")->expected(2)->allow_extra_args(false)->type_name("X Y")
      ->check(cspace::apps::decimal_number());
  app.add_flag("--right", o.right, "follow boundaries with the obstacle on the right (default: on the left)");
  app.add_flag("--json", o.json, "print JSON");
}

// A start or goal the user put in an obstacle or beyond the bounds is bad input for the app
// (at the --start/--goal option; the scene file's own were checked when it was read).
const BugResult& checked(const BugResult& r, const Scene& scene) {
  if (r.status != PathStatus::found && r.status != PathStatus::no_path) cspace::apps::placement_refused(r.status, r.reason, scene);
  return r;
}

nlohmann::json to_json(const BugResult& r, const char* name) {
  auto points = [](const std::vector<Point2>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const Point2& p : v) a.push_back({p.x(), p.y()});
    return a;
  };
  // "length" is the path's (null when the goal was not reached); "trace_length" is how far the
  // robot went either way.
  return {{"algorithm", name}, {"status", to_string(r.status)}, {"reason", r.reason},
          {"length", r.status == PathStatus::found ? nlohmann::json(r.length) : nlohmann::json(nullptr)},
          {"trace_length", r.length}, {"trace", points(r.trace)}, {"hits", points(r.hits)},
          {"leaves", points(r.leaves)}, {"distance", r.distance}, {"perimeters", r.perimeters},
          {"crossings", r.crossings}, {"bound", r.bound}, {"bound_holds", r.bound_holds}};
}

std::string text(const BugResult& r, const char* name, bool bug1, const Options& o) {
  std::ostringstream out;
  out << "scene: " << o.scene << " (following with the obstacle on the " << (o.right ? "right" : "left") << ")\n";
  out << name << ": " << (r.status == PathStatus::found ? "reached the goal" : "no path: " + r.reason) << "\n";
  out << "  length " << shortest(r.length) << ", D = " << shortest(r.distance) << ", "
      << cspace::apps::count(r.hits.size(), "hit", "hits") << ", " << cspace::apps::count(r.leaves.size(), "leave", "leaves")
      << "\n";
  for (std::size_t i = 0; i < r.hits.size(); ++i) {
    out << "  H" << i + 1 << " " << point_text(r.hits[i]);
    if (i < r.leaves.size()) out << "  L" << i + 1 << " " << point_text(r.leaves[i]);
    out << "\n";
  }
  out << "  bound " << (bug1 ? "D + 1.5 sum P_i" : "D + 0.5 sum n_i P_i") << " = " << shortest(r.bound) << ": "
      << (r.bound_holds ? "holds" : "VIOLATED") << "\n";
  return out.str();
}

// A trace drawn over a white halo, so it stays visible where it runs along an obstacle's
// outline (which has the same position and a dark stroke).
void trace(SvgCanvas& canvas, const std::vector<Point2>& points, const SvgStyle& style) {
  canvas.polyline(SvgLayer::halos, points, SvgStyle{"none", "white", style.stroke_width + 2.5, 1.0, ""});
  canvas.polyline(SvgLayer::paths, points, style);
}

// The trace of `r` (and, when comparing, of `second` in another colour) over the scene.
std::string picture(const Options& o, const Scene& scene, const ExactPoint2& start, const ExactPoint2& goal,
                    const BugResult& r, const BugResult* second) {
  SvgPalette palette;
  Scene shown = scene;
  shown.start.reset();
  shown.goal.reset();
  shown.robot.reset();  // Bug moves a point
  Box2 view = extent(scene);
  for (const Point2& p : {start.approx(), goal.approx()}) {
    view.min = view.min.cwiseMin(p);
    view.max = view.max.cwiseMax(p);
  }
  SvgCanvas canvas = draw_scene(shown, palette, view);
  const bool bug1 = o.algorithm == "bug1";
  const std::string side = o.right ? "right" : "left";
  canvas.title(second ? "cspace-bug compare: " + o.scene + ", Bug 1 and Bug 2, obstacle on the " + side
                      : "cspace-bug: " + o.scene + ", " + (bug1 ? "Bug 1" : "Bug 2") + ", point robot, obstacle on the " + side);
  const SvgStyle mline{"none", "#7f8c8d", 1.2, 1.0, "6 4"};
  canvas.segment(SvgLayer::graph_edges, start.approx(), goal.approx(), mline);
  canvas.legend(SvgSwatch::line, mline, "m-line (start to goal)");
  auto outcome = [](const BugResult& b) {
    return b.status == PathStatus::found ? "length " + shortest(b.length) : "no path, went " + shortest(b.length);
  };
  const SvgStyle second_style{"none", "#8e44ad", 2.0, 0.9, "5 3"};
  trace(canvas, r.trace, palette.path);
  canvas.legend(SvgSwatch::line, palette.path, std::string(second ? "Bug 1" : (bug1 ? "Bug 1" : "Bug 2")) + " trace, " + outcome(r));
  if (second) {
    trace(canvas, second->trace, second_style);
    canvas.legend(SvgSwatch::line, second_style, "Bug 2 trace, " + outcome(*second));
  }
  const SvgStyle hit{"#c0392b", "white", 1.0, 1.0, ""}, leave{"#2980b9", "white", 1.0, 1.0, ""};
  for (std::size_t i = 0; i < r.hits.size(); ++i) {
    canvas.marker(SvgLayer::markers, r.hits[i], 4.0, hit, "H" + std::to_string(i + 1));
    canvas.label(r.hits[i], "H" + std::to_string(i + 1), 11.0);
  }
  for (std::size_t i = 0; i < r.leaves.size(); ++i) {
    canvas.marker(SvgLayer::markers, r.leaves[i], 4.0, leave, "L" + std::to_string(i + 1));
    canvas.label(r.leaves[i], "L" + std::to_string(i + 1), 11.0);
  }
  if (!r.hits.empty()) canvas.legend(SvgSwatch::marker, hit, std::string(second ? "Bug 1 " : "") + "hit points H1, H2, ...");
  if (!r.leaves.empty()) canvas.legend(SvgSwatch::marker, leave, std::string(second ? "Bug 1 " : "") + "leave points L1, L2, ...");
  if (second) {
    // Bug 2's contacts in its trace's colour, labelled H1', L1', ...
    const SvgStyle hit2{"#8e44ad", "white", 1.0, 1.0, ""}, leave2{"white", "#8e44ad", 1.5, 1.0, ""};
    for (std::size_t i = 0; i < second->hits.size(); ++i) {
      canvas.marker(SvgLayer::markers, second->hits[i], 3.5, hit2, "Bug 2 H" + std::to_string(i + 1));
      canvas.label(second->hits[i], "H" + std::to_string(i + 1) + "'", 11.0);
    }
    for (std::size_t i = 0; i < second->leaves.size(); ++i) {
      canvas.marker(SvgLayer::markers, second->leaves[i], 3.5, leave2, "Bug 2 L" + std::to_string(i + 1));
      canvas.label(second->leaves[i], "L" + std::to_string(i + 1) + "'", 11.0);
    }
    if (!second->hits.empty()) canvas.legend(SvgSwatch::marker, hit2, "Bug 2 hit points H1', H2', ...");
    if (!second->leaves.empty()) canvas.legend(SvgSwatch::marker, leave2, "Bug 2 leave points L1', L2', ...");
  }
  canvas.marker(SvgLayer::markers, start.approx(), 5.0, palette.start, "start");
  canvas.label(start.approx(), "start");
  canvas.marker(SvgLayer::markers, goal.approx(), 5.0, palette.goal, "goal");
  canvas.label(goal.approx(), "goal");
  canvas.legend(SvgSwatch::marker, palette.start, "start");
  canvas.legend(SvgSwatch::marker, palette.goal, "goal");
  return canvas.str();
}

// Start and goal from the options (replacing the scene's, so errors name the option) or the
// scene; false when either is missing.
bool endpoints(const Options& o, Scene& scene, ExactPoint2& start, ExactPoint2& goal) {
  if (!o.start.empty()) scene.start = Placement{cspace::apps::point_option(o.start), Decimal()};
  if (!o.goal.empty()) scene.goal = Placement{cspace::apps::point_option(o.goal), Decimal()};
  if (!scene.start || !scene.goal) return false;
  start = scene.start->position;
  goal = scene.goal->position;
  return true;
}

std::string comparison(const Options& o, const BugResult& b1, const BugResult& b2) {
  char line[256];
  std::ostringstream out;
  out << "scene: " << o.scene << " (following with the obstacle on the " << (o.right ? "right" : "left") << ")\n";
  std::snprintf(line, sizeof line, "%-22s %-20s %s\n", "", "Bug 1", "Bug 2");
  out << line;
  auto row = [&](const char* what, const std::string& a, const std::string& b) {
    std::snprintf(line, sizeof line, "%-22s %-20s %s\n", what, a.c_str(), b.c_str());
    out << line;
  };
  auto num = [](double v) { return shortest(v); };
  row("result", b1.status == PathStatus::found ? "reached" : "no path", b2.status == PathStatus::found ? "reached" : "no path");
  row("length", num(b1.length), num(b2.length));
  row("hits", std::to_string(b1.hits.size()), std::to_string(b2.hits.size()));
  row("bound", num(b1.bound), num(b2.bound));
  row("bound holds", b1.bound_holds ? "yes" : "NO", b2.bound_holds ? "yes" : "NO");
  row("start-goal distance", num(b1.distance), num(b2.distance));
  const bool r1 = b1.status == PathStatus::found, r2 = b2.status == PathStatus::found;
  if (r1 && r2) {
    out << "shorter: " << (b1.length < b2.length ? "Bug 1" : (b2.length < b1.length ? "Bug 2" : "neither (equal lengths)")) << "\n";
  } else {
    out << "shorter: " << (r1 ? "Bug 1 (only it reached the goal)" : r2 ? "Bug 2 (only it reached the goal)" : "neither reached the goal")
        << "\n";
  }
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Bug 1 and Bug 2 for a point robot with a tactile sensor among polygonal obstacles\n"
               "(merged by exact union): move toward the goal, follow boundaries on contact, leave by the\n"
               "algorithm's rule. Prints the trace, hit and leave points and the length bound.\n"
               "`cspace-bug compare SCENE` runs both algorithms side by side.",
               "cspace-bug"};
  cspace::apps::show_defaults(app);
  Options o, c;  // the main command's and compare's (options may stand before or after `compare`)
  add_common(app, o);
  app.get_option("SCENE")->required(false);
  app.add_option("--algorithm", o.algorithm, "bug1 or bug2")->check(cspace::apps::one_of({"bug1", "bug2"}));
  app.add_option("--svg", o.svg, "draw obstacles, the m-line, the trace and the hit and leave points")->check(cspace::apps::file_name());
  auto* compare = app.add_subcommand("compare", "run Bug 1 and Bug 2 on the same problem and print them side by side");
  compare->add_option("SCENE", c.scene, "scene file (.scene, .wkt or .poly); may also stand before 'compare'")->check(cspace::apps::file_name());
  compare->add_option("--svg", c.svg, "draw both traces (Bug 1, then Bug 2) to this SVG file")->check(cspace::apps::file_name());
  compare->fallthrough();  // --json, --right, --start, --goal after `compare` belong to the main command
  app.require_subcommand(0, 1);

  return cspace::apps::run(app, argc, argv, [&] {
    const bool comparing = compare->parsed();
    if (comparing) {
      using cspace::apps::UsageError;
      if (app.count("--algorithm") > 0) throw UsageError("compare runs both algorithms: --algorithm does not apply");
      if (!o.scene.empty() && !c.scene.empty()) throw UsageError("give one scene, before or after 'compare'");
      if (o.scene.empty() && c.scene.empty()) throw UsageError("compare needs a SCENE");
      if (!o.svg.empty() && !c.svg.empty()) throw UsageError("give one --svg, before or after 'compare'");
      if (o.scene.empty()) o.scene = c.scene;
      if (o.svg.empty()) o.svg = c.svg;
    } else if (o.scene.empty()) {
      throw cspace::apps::UsageError("SCENE is required");
    }
    // The file's start or goal is checked only when it is the one used.
    Scene scene = read_scene_file(o.scene, std::nullopt, ReadOptions{o.start.empty(), o.goal.empty()});
    cspace::apps::note_point_only(scene, "cspace-bug");
    ExactPoint2 start, goal;
    if (!endpoints(o, scene, start, goal)) {
      throw cspace::apps::UsageError(o.scene + " has no start or goal: give --start X Y and --goal X Y");
    }
    const FollowSide side = o.right ? FollowSide::right : FollowSide::left;
    if (comparing) {
      const BugResult b1 = checked(run_bug(scene, start, goal, {BugAlgorithm::bug1, side}), scene);
      const BugResult b2 = checked(run_bug(scene, start, goal, {BugAlgorithm::bug2, side}), scene);
      const std::string report =
          o.json ? cspace::apps::json_text({{"scene", o.scene}, {"bug1", to_json(b1, "bug1")}, {"bug2", to_json(b2, "bug2")}})
                 : comparison(o, b1, b2);
      if (!o.svg.empty()) write_file_atomically(o.svg, picture(o, scene, start, goal, b1, &b2));
      std::cout << report;
      return 0;
    }
    const bool bug1 = o.algorithm == "bug1";
    const BugResult r = checked(run_bug(scene, start, goal, {bug1 ? BugAlgorithm::bug1 : BugAlgorithm::bug2, side}), scene);
    const std::string report = o.json ? cspace::apps::json_text(to_json(r, bug1 ? "bug1" : "bug2")) : text(r, bug1 ? "Bug 1" : "Bug 2", bug1, o);
    if (!o.svg.empty()) write_file_atomically(o.svg, picture(o, scene, start, goal, r, nullptr));
    std::cout << report;
    return 0;
  });
}
