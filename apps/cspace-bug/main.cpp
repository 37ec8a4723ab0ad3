// SPDX-License-Identifier: MIT
// cspace-bug: Bug 1 and Bug 2 for a point robot with a tactile sensor.
#include <cspace/cspace.hpp>

#include "../common/cli.hpp"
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

struct Options {
  std::string scene, algorithm = "bug2", svg;
  std::vector<std::string> start, goal;
  bool right = false, json = false;
};

void add_common(CLI::App& app, Options& o) {
  app.add_option("SCENE", o.scene, "scene file (.scene, .wkt or .poly)")->required();
  app.add_option("--start", o.start, "start point (default: the scene's)")->expected(2)->allow_extra_args(false)->type_name("X Y")
      ->check(cspace::apps::decimal_number());
  app.add_option("--goal", o.goal, "goal point (default: the scene's)")->expected(2)->allow_extra_args(false)->type_name("X Y")
      ->check(cspace::apps::decimal_number());
  app.add_flag("--right", o.right, "follow boundaries with the obstacle on the right (default: on the left)");
  app.add_flag("--json", o.json, "print JSON");
}

// A start or goal the user put in an obstacle or beyond the bounds is bad input for the app.
const BugResult& checked(const BugResult& r) {
  if (r.status != PathStatus::found && r.status != PathStatus::no_path) throw Error(r.reason);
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

std::string text(const BugResult& r, const char* name, bool bug1) {
  std::ostringstream out;
  char line[256];
  out << name << ": " << (r.status == PathStatus::found ? "reached the goal" : "no path: " + r.reason) << "\n";
  std::snprintf(line, sizeof line, "  length %.10g, D = %.10g, %zu hits, %zu leaves\n", r.length, r.distance,
                r.hits.size(), r.leaves.size());
  out << line;
  for (std::size_t i = 0; i < r.hits.size(); ++i) {
    out << "  H" << i + 1 << " " << point_text(r.hits[i]);
    if (i < r.leaves.size()) out << "  L" << i + 1 << " " << point_text(r.leaves[i]);
    out << "\n";
  }
  double sum = 0;
  for (std::size_t i = 0; i < r.perimeters.size(); ++i) sum += bug1 ? r.perimeters[i] : r.crossings[i] * r.perimeters[i];
  std::snprintf(line, sizeof line, "  bound %s = %.10g: %s\n", bug1 ? "D + 1.5 sum P_i" : "D + 0.5 sum n_i P_i",
                r.bound, r.bound_holds ? "holds" : "VIOLATED");
  out << line;
  return out.str();
}

// The trace of `r` (and, when comparing, of `second` in another colour) over the scene.
std::string picture(const Scene& scene, const ExactPoint2& start, const ExactPoint2& goal, const BugResult& r,
                    const BugResult* second) {
  SvgPalette palette;
  Scene shown = scene;
  shown.start.reset();
  shown.goal.reset();
  Box2 view = extent(scene);
  for (const Point2& p : {start.approx(), goal.approx()}) {
    view.min = view.min.cwiseMin(p);
    view.max = view.max.cwiseMax(p);
  }
  SvgCanvas canvas = draw_scene(shown, palette, view);
  canvas.segment(SvgLayer::graph_edges, start.approx(), goal.approx(), SvgStyle{"none", "#7f8c8d", 1.2, 1.0, "6 4"});
  canvas.polyline(SvgLayer::paths, r.trace, palette.path);
  if (second) canvas.polyline(SvgLayer::paths, second->trace, SvgStyle{"none", "#8e44ad", 2.0, 0.9, "5 3"});
  for (std::size_t i = 0; i < r.hits.size(); ++i) {
    canvas.marker(SvgLayer::markers, r.hits[i], 4.0, SvgStyle{"#c0392b", "white", 1.0, 1.0, ""}, "H" + std::to_string(i + 1));
    canvas.label(r.hits[i], "H" + std::to_string(i + 1), 11.0);
  }
  for (std::size_t i = 0; i < r.leaves.size(); ++i) {
    canvas.marker(SvgLayer::markers, r.leaves[i], 4.0, SvgStyle{"#2980b9", "white", 1.0, 1.0, ""}, "L" + std::to_string(i + 1));
    canvas.label(r.leaves[i] + Point2(0, -0.02 * (view.max.y() - view.min.y())), "L" + std::to_string(i + 1), 11.0);
  }
  canvas.marker(SvgLayer::markers, start.approx(), 5.0, palette.start, "start");
  canvas.label(start.approx(), "start");
  canvas.marker(SvgLayer::markers, goal.approx(), 5.0, palette.goal, "goal");
  canvas.label(goal.approx(), "goal");
  return canvas.str();
}

// Start and goal from the options or the scene; nullopt (usage error printed) when missing.
bool endpoints(const Options& o, const Scene& scene, ExactPoint2& start, ExactPoint2& goal) {
  if (!o.start.empty()) start = cspace::apps::point_option(o.start);
  else if (scene.start) start = scene.start->position;
  else return false;
  if (!o.goal.empty()) goal = cspace::apps::point_option(o.goal);
  else if (scene.goal) goal = scene.goal->position;
  else return false;
  return true;
}

std::string comparison(const Options& o, const BugResult& b1, const BugResult& b2) {
  char line[256];
  std::ostringstream out;
  out << "scene: " << o.scene << " (following with the obstacle on the " << (o.right ? "right" : "left") << ")\n";
  std::snprintf(line, sizeof line, "%-22s %-16s %-16s\n", "", "Bug 1", "Bug 2");
  out << line;
  auto row = [&](const char* what, const std::string& a, const std::string& b) {
    std::snprintf(line, sizeof line, "%-22s %-16s %-16s\n", what, a.c_str(), b.c_str());
    out << line;
  };
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return std::string(buf);
  };
  row("result", b1.status == PathStatus::found ? "reached" : "no path", b2.status == PathStatus::found ? "reached" : "no path");
  row("length", num(b1.length), num(b2.length));
  row("hits", std::to_string(b1.hits.size()), std::to_string(b2.hits.size()));
  row("bound", num(b1.bound), num(b2.bound));
  row("bound holds", b1.bound_holds ? "yes" : "NO", b2.bound_holds ? "yes" : "NO");
  row("start-goal distance", num(b1.distance), num(b2.distance));
  const char* shorter = b1.length < b2.length ? "Bug 1" : (b2.length < b1.length ? "Bug 2" : "neither");
  out << "shorter: " << shorter << "\n";
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Bug 1 and Bug 2 for a point robot with a tactile sensor among polygonal obstacles\n"
               "(merged by exact union): move toward the goal, follow boundaries on contact, leave by the\n"
               "algorithm's rule. Prints the trace, hit and leave points and the length bound.\n"
               "`cspace-bug compare SCENE` runs both algorithms side by side."};
  cspace::apps::show_defaults(app);
  Options o, c;  // the main command's and compare's (options may stand before or after `compare`)
  add_common(app, o);
  app.get_option("SCENE")->required(false);
  app.add_option("--algorithm", o.algorithm, "bug1 or bug2")->check(CLI::IsMember({"bug1", "bug2"}));
  app.add_option("--svg", o.svg, "draw obstacles, the m-line, the trace and the hit and leave points");
  auto* compare = app.add_subcommand("compare", "run Bug 1 and Bug 2 on the same problem and print them side by side");
  compare->add_option("SCENE", c.scene, "scene file (.scene, .wkt or .poly); may also stand before 'compare'");
  compare->add_option("--svg", c.svg, "draw both traces (Bug 1, then Bug 2) to this SVG file");
  compare->fallthrough();  // --json, --right, --start, --goal after `compare` belong to the main command
  app.require_subcommand(0, 1);

  return cspace::apps::run(app, argc, argv, [&] {
    const bool comparing = compare->parsed();
    if (comparing) {
      auto usage = [](const std::string& message) {
        std::cerr << "cspace-bug: " << message << "\nRun with --help for more information.\n";
        return cspace::apps::kExitBadUsage;
      };
      if (app.count("--algorithm") > 0) return usage("compare runs both algorithms: --algorithm does not apply");
      if (!o.scene.empty() && !c.scene.empty()) return usage("give one scene, before or after 'compare'");
      if (o.scene.empty() && c.scene.empty()) return usage("compare needs a SCENE");
      if (o.scene.empty()) o.scene = c.scene;
    } else if (o.scene.empty()) {
      std::cerr << "cspace-bug: SCENE is required\nRun with --help for more information.\n";
      return cspace::apps::kExitBadUsage;
    }
    const Scene scene = read_scene_file(o.scene);
    cspace::apps::note_point_only(scene, "cspace-bug");
    ExactPoint2 start, goal;
    if (!endpoints(o, scene, start, goal)) {
      std::cerr << "cspace-bug: " << o.scene << " has no start or goal: give --start X Y and --goal X Y\n";
      return cspace::apps::kExitBadUsage;
    }
    const FollowSide side = o.right ? FollowSide::right : FollowSide::left;
    if (comparing) {
      const BugResult b1 = checked(run_bug(scene, start, goal, {BugAlgorithm::bug1, side}));
      const BugResult b2 = checked(run_bug(scene, start, goal, {BugAlgorithm::bug2, side}));
      const std::string report =
          o.json ? nlohmann::json{{"scene", o.scene}, {"bug1", to_json(b1, "bug1")}, {"bug2", to_json(b2, "bug2")}}.dump(2) + "\n"
                 : comparison(o, b1, b2);
      if (!c.svg.empty()) write_file_atomically(c.svg, picture(scene, start, goal, b1, &b2));
      std::cout << report;
      return 0;
    }
    const bool bug1 = o.algorithm == "bug1";
    const BugResult r = checked(run_bug(scene, start, goal, {bug1 ? BugAlgorithm::bug1 : BugAlgorithm::bug2, side}));
    const std::string report = o.json ? to_json(r, bug1 ? "bug1" : "bug2").dump(2) + "\n" : text(r, bug1 ? "Bug 1" : "Bug 2", bug1);
    if (!o.svg.empty()) write_file_atomically(o.svg, picture(scene, start, goal, r, nullptr));
    std::cout << report;
    return 0;
  });
}
