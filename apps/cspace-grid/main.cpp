// SPDX-License-Identifier: MIT
// cspace-grid: grid search, heuristic audits and MovingAI scenario runs.
#include <cspace/cspace.hpp>

#include "../common/cli.hpp"
#include "../common/json.hpp"
#include "../common/format.hpp"
#include "../common/robot.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace {

using namespace cspace;

struct MapOptions {
  std::string path;
  std::string cell;  // cell size for .scene maps
  int connectivity = 8;
  std::string cost = "octile";
  bool corner_cutting = false;
};

void add_map_options(CLI::App& sub, MapOptions& o, bool with_moves) {
  sub.add_option("MAP", o.path, "map: MovingAI .map, plain ASCII, or a .scene (with --cell)")->required()->check(cspace::apps::file_name());
  sub.add_option("--cell", o.cell, "cell size for rasterising a .scene (exact decimal)")
      ->check(cspace::apps::positive_decimal());
  if (!with_moves) return;
  sub.add_option("--connectivity", o.connectivity, "4 or 8")->check(cspace::apps::one_of({"4", "8"}));
  sub.add_option("--cost", o.cost, "uniform (every move 1) or octile (diagonals sqrt 2)")
      ->check(cspace::apps::one_of({"uniform", "octile"}));
  sub.add_flag("--corner-cutting", o.corner_cutting, "allow diagonals past a blocked side cell");
}

GridMap load_map(const MapOptions& o) {
  // .scene, .wkt and .poly are scenes to rasterise; everything else is a grid file.
  if (format_from_path(o.path)) {
    if (o.cell.empty()) throw cspace::apps::UsageError("rasterising " + o.path + " needs --cell SIZE");
    const Scene scene = read_scene_file(o.path);
    cspace::apps::note_point_only(scene, "cspace-grid");
    return GridMap::rasterize(scene, Decimal::parse(o.cell));
  }
  return GridMap::read(o.path);
}

GridMoves moves_of(const MapOptions& o) { return {o.connectivity, o.cost == "octile", o.corner_cutting}; }

Cell cell_option(const std::vector<int>& xy) { return {xy.at(0), xy.at(1)}; }

std::string cell_text(const Cell& c) { return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"; }

std::string number(double v) { return cspace::apps::shortest(v); }

// A CLI11 validator: the text names a heuristic (Heuristic::parse's grammar).
CLI::Validator heuristic_name() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          Heuristic::parse(text);
          return {};
        } catch (const InvalidArgument& e) {
          return e.what();
        }
      },
      "HEURISTIC");
}

// The settings a search used, as the text output's second line.
std::string settings_text(const GridMoves& m, const std::string& search, const std::string& heuristic, double weight) {
  std::string out = std::to_string(m.connectivity) + "-connected, " + (m.octile ? "octile costs" : "uniform costs") +
                    ", corner cutting " + (m.corner_cutting ? "on" : "off") + ", " + search;
  if (search != "dijkstra") out += " with heuristic " + heuristic;
  if (search == "wastar") out += ", weight " + number(weight);
  return out;
}

// --- audit -------------------------------------------------------------------------------

std::string audit_row(const HeuristicAudit& a, const std::string& heuristic, const std::string& cost, int connectivity) {
  char line[400];
  std::snprintf(line, sizeof line, "%-28s %-8s %2d  %-3s %8zu  %-3s %8zu  worst h-h*: %s h=%s h*=%s\n", heuristic.c_str(),
                cost.c_str(), connectivity, a.admissible ? "yes" : "NO", a.inadmissible, a.consistent ? "yes" : "NO",
                a.inconsistent, cell_text(a.worst_cell).c_str(), number(a.worst_h).c_str(), number(a.worst_hstar).c_str());
  return line;
}

int run_audit(const MapOptions& o, const std::vector<int>& goal_xy, const std::string& heuristic, bool all, bool json) {
  const GridMap map = load_map(o);
  const Cell goal = cell_option(goal_xy);
  std::vector<std::pair<std::string, GridMoves>> cases;
  std::vector<std::string> names;
  if (all) {
    names = {"zero", "manhattan", "manhattan/2", "chebyshev", "octile", "euclidean", "euclidean/2",
             "max(chebyshev,manhattan/2)", "max(octile,euclidean)"};
    for (const char* cost : {"uniform", "octile"}) {
      for (int k : {4, 8}) cases.push_back({std::string(cost), GridMoves{k, std::string(cost) == "octile", o.corner_cutting}});
    }
  } else {
    names = {heuristic};
    cases.push_back({o.cost, moves_of(o)});
  }
  std::ostringstream out;
  nlohmann::json rows = nlohmann::json::array();
  char head[200];
  std::snprintf(head, sizeof head, "%-28s %-8s %2s  %-3s %8s  %-3s %8s\n", "heuristic", "cost", "k", "adm", "cells",
                "con", "moves");
  if (!json) {
    out << "map: " << o.path << " (" << map.width() << " x " << map.height() << "), goal " << cell_text(goal)
        << ", corner cutting " << (o.corner_cutting ? "on" : "off") << "\n";
    out << "columns: k = connectivity; adm = admissible (h <= h* at every cell), cells = cells where h > h*;\n"
           "con = consistent (h(n) <= c(n, n') + h(n') on every move), moves = moves that break it;\n"
           "worst h-h* = the cell where h exceeds the true cost-to-go h* most (or comes closest)\n";
    out << head;
  }
  for (const auto& [cost, moves] : cases) {
    for (const std::string& name : names) {
      const Heuristic h = Heuristic::parse(name);
      const HeuristicAudit a = audit(map, moves, goal, h);
      if (json) {
        rows.push_back({{"heuristic", h.name()}, {"cost", cost}, {"connectivity", moves.connectivity},
                        {"reachable", a.reachable}, {"admissible", a.admissible}, {"inadmissible_cells", a.inadmissible},
                        {"worst", {{"cell", {a.worst_cell.x, a.worst_cell.y}}, {"h", a.worst_h}, {"hstar", a.worst_hstar}}},
                        {"consistent", a.consistent}, {"inconsistent_moves", a.inconsistent},
                        {"worst_move", {{"from", {a.worst_from.x, a.worst_from.y}}, {"to", {a.worst_to.x, a.worst_to.y}},
                                        {"excess", a.worst_excess}}}});
      } else {
        out << audit_row(a, h.name(), cost, moves.connectivity);
      }
    }
  }
  if (json) out << cspace::apps::json_text({{"map", o.path}, {"goal", {goal.x, goal.y}}, {"audits", rows}});
  std::cout << out.str();
  return 0;
}

// --- scen --------------------------------------------------------------------------------

int run_scen(const std::string& scen_path, std::string map_path, const std::string& heuristic, bool json) {
  const std::vector<Scenario> scenarios = parse_scenarios(read_text_file(scen_path), scen_path);
  if (map_path.empty()) {
    // The map the scenarios name (every row the same one): as written when absolute, else
    // relative to the .scen file's folder, else by its file name beside the .scen file.
    const std::string named = scenarios.empty() ? std::string() : scenarios.front().map;
    for (const Scenario& s : scenarios) {
      if (s.map != named) {
        throw cspace::apps::UsageError("the scenarios name more than one map ('" + named + "' on line " +
                                       std::to_string(scenarios.front().line) + ", '" + s.map + "' on line " +
                                       std::to_string(s.line) + "): give --map FILE for the rows of one map");
      }
    }
    namespace fs = std::filesystem;
    const fs::path folder = fs::path(scen_path).parent_path(), name(named);
    std::vector<fs::path> candidates;
    if (name.is_absolute()) candidates.push_back(name);
    else candidates.push_back(folder / name);
    candidates.push_back(folder / name.filename());
    std::error_code ec;
    for (const fs::path& c : candidates) {
      if (fs::is_regular_file(c, ec)) {
        map_path = c.string();
        break;
      }
    }
    if (map_path.empty()) {
      throw cspace::apps::UsageError("the scenarios' map '" + named + "' is not beside " + scen_path + " (looked for " +
                                     candidates.back().string() + "): give --map FILE");
    }
  }
  const GridMap map = GridMap::read(map_path);
  check_scenarios(scenarios, map, scen_path, map_path);
  // The benchmark's rules: octile costs, 8-connected, no corner cutting.
  GridSearch engine(map, GridMoves{8, true, false});
  const Heuristic h = Heuristic::parse(heuristic);
  std::size_t solved = 0, expansions = 0;
  double seconds = 0;
  std::vector<std::string> mismatches;
  for (const Scenario& s : scenarios) {
    const GridPath p = engine.search(s.start, s.goal, h);
    // A scenario whose start or goal is off the map or blocked is a bad scenario file.
    if (p.status != PathStatus::found && p.status != PathStatus::no_path) throw ParseError(scen_path, s.line, 1, p.reason);
    expansions += p.expansions;
    seconds += p.seconds;
    const bool ok = p.status == PathStatus::found && std::fabs(p.cost - s.optimal) <= 1e-4;
    solved += p.status == PathStatus::found;
    if (!ok) {
      mismatches.push_back(scen_path + ":" + std::to_string(s.line) + ": " + cell_text(s.start) + " -> " +
                           cell_text(s.goal) + ": expected " + number(s.optimal) + ", got " +
                           (p.status == PathStatus::found ? number(p.cost) : std::string("no path")));
    }
  }
  const double rate = seconds > 0 ? static_cast<double>(expansions) / seconds : 0.0;
  if (json) {
    std::cout << cspace::apps::json_text({{"scenarios", scenarios.size()}, {"solved", solved}, {"mismatches", mismatches},
                                          {"expansions", expansions}, {"seconds", seconds}, {"expansions_per_second", rate},
                                          {"heuristic", h.name()}, {"map", map_path}});
  } else {
    std::cout << "scenarios: " << scenarios.size() << " (" << scen_path << " on " << map_path << ", heuristic "
              << h.name() << ")\n";
    std::cout << "rules: 8-connected, octile costs, no corner cutting (the benchmark's); optimal lengths match to 1e-4\n";
    std::cout << "solved: " << solved << "\nmismatches: " << mismatches.size() << "\n";
    for (const std::string& m : mismatches) std::cout << "  " << m << "\n";
    std::cout << "expansions: " << expansions << "\ntime: " << cspace::apps::milliseconds(seconds)
              << "\nexpansions per second: " << number(std::round(rate)) << "\n";
  }
  return mismatches.empty() ? 0 : 1;
}

// --- plan --------------------------------------------------------------------------------

std::string picture(const GridMap& map, const GridSearch& engine, const GridPath& path, const Cell& start,
                    const Cell& goal, const std::string& title) {
  const double w = map.width(), h = map.height();
  SvgCanvas canvas(Box2{{0, 0}, {w, h}}, std::min(1200.0, std::max(400.0, 12.0 * w)));
  // Cell (x, y) spans [x, x+1] x [h-y-1, h-y] in the picture (row 0 at the top).
  auto square = [&](int x, int y) {
    const double y0 = h - y - 1;
    return std::vector<Point2>{{x, y0}, {x + 1.0, y0}, {x + 1.0, y0 + 1}, {double(x), y0 + 1}};
  };
  canvas.title(title);
  const SvgStyle blocked{"#2c3e50", "none", 0.0, 1.0, ""};
  const SvgStyle expanded{"#f5b041", "none", 0.0, 0.45, ""};
  canvas.legend(SvgSwatch::area, blocked, "blocked cell");
  canvas.legend(SvgSwatch::area, expanded, "expanded cell (" + std::to_string(path.expansions) + ")");
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!map.free(x, y)) canvas.polygon(SvgLayer::obstacles, square(x, y), {}, blocked);
      else if (engine.expanded(x, y)) canvas.polygon(SvgLayer::overlaps, square(x, y), {}, expanded);
    }
  }
  canvas.polygon(SvgLayer::bounds, {{0, 0}, {w, 0}, {w, h}, {0, h}}, {}, SvgStyle{"none", "#333333", 1.5, 1.0, ""});
  auto centre = [&](const Cell& c) { return Point2(c.x + 0.5, h - c.y - 0.5); };
  std::vector<Point2> line;
  for (const Cell& c : path.cells) line.push_back(centre(c));
  const SvgStyle path_style{"none", "#27ae60", 2.5, 1.0, ""};
  canvas.polyline(SvgLayer::paths, line, path_style);
  canvas.legend(SvgSwatch::line, path_style,
                path.status == PathStatus::found
                    ? "path through cell centres, cost " + number(path.cost) + ", " + cspace::apps::count(path.cells.size(), "cell", "cells")
                    : "no path: " + path.reason);
  const SvgStyle start_style{"#27ae60", "white", 1.5, 1.0, ""}, goal_style{"#c0392b", "white", 1.5, 1.0, ""};
  canvas.marker(SvgLayer::markers, centre(start), 5.0, start_style, "start");
  canvas.marker(SvgLayer::markers, centre(goal), 5.0, goal_style, "goal");
  canvas.legend(SvgSwatch::marker, start_style, "start " + cell_text(start));
  canvas.legend(SvgSwatch::marker, goal_style, "goal " + cell_text(goal));
  return canvas.str();
}

int run_plan(const MapOptions& o, const std::vector<int>& start_xy, const std::vector<int>& goal_xy,
             const std::string& heuristic, const std::string& search, double weight, const std::string& svg, bool json) {
  const GridMap map = load_map(o);
  const Cell start = cell_option(start_xy), goal = cell_option(goal_xy);
  GridSearch engine(map, moves_of(o));
  const Heuristic h = Heuristic::parse(search == "dijkstra" ? "zero" : heuristic);
  const double used_weight = search == "wastar" ? weight : 1.0;
  const GridPath path = engine.search(start, goal, h, used_weight);
  if (path.status != PathStatus::found && path.status != PathStatus::no_path) throw Error("--" + path.reason);
  const std::string picture_text =
      svg.empty() ? std::string()
                  : picture(map, engine, path, start, goal, "cspace-grid plan: " + o.path + ", " + settings_text(moves_of(o), search, h.name(), used_weight));
  std::ostringstream out;
  const bool found = path.status == PathStatus::found;
  if (json) {
    nlohmann::json cells = nlohmann::json::array();
    for (const Cell& c : path.cells) cells.push_back({c.x, c.y});
    out << cspace::apps::json_text({{"map", o.path}, {"status", to_string(path.status)}, {"reason", path.reason},
                                    {"cost", found ? nlohmann::json(path.cost) : nlohmann::json(nullptr)},
                                    {"length_cells", path.cells.size()}, {"path", cells}, {"expansions", path.expansions},
                                    {"seconds", path.seconds}, {"heuristic", h.name()}, {"search", search},
                                    {"weight", used_weight}});
  } else {
    out << "map: " << o.path << " (" << map.width() << " x " << map.height() << ")\n";
    out << "settings: " << settings_text(moves_of(o), search, h.name(), used_weight) << "\n";
    out << "start " << cell_text(start) << ", goal " << cell_text(goal) << "\n";
    if (found) {
      out << "cost: " << number(path.cost) << "\nlength: " << cspace::apps::count(path.cells.size(), "cell", "cells") << "\npath:";
      for (const Cell& c : path.cells) out << ' ' << cell_text(c);
      out << "\n";
    } else {
      out << "no path: " << path.reason << "\n";
    }
    out << "expansions: " << path.expansions << "\ntime: " << cspace::apps::milliseconds(path.seconds) << "\n";
  }
  if (!svg.empty()) write_file_atomically(svg, picture_text);
  std::cout << out.str();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Grid search on occupancy grids: plan a path, audit a heuristic against the true cost-to-go,\n"
               "or run a MovingAI scenario file and check every optimal length. Cells are (column, row),\n"
               "row 0 at the top, as in MovingAI files.",
               "cspace-grid"};
  cspace::apps::show_defaults(app);
  app.require_subcommand(1);
  MapOptions plan_map, audit_map;
  std::vector<int> start_xy, goal_xy, audit_goal;
  std::string heuristic = "octile", audit_heuristic = "octile", search = "astar", svg, scen_path, scen_map,
              scen_heuristic = "octile";
  double weight = 1.5;
  bool json = false, all = false;

  auto* plan = app.add_subcommand("plan", "shortest path on a grid");
  add_map_options(*plan, plan_map, true);
  const CLI::Validator cell_number = cspace::apps::whole_number(-1000000000, 1000000000);
  plan->add_option("--start", start_xy, "start cell (column, row from the top)")->expected(2)->required()
      ->type_name("X Y")->check(cell_number);
  plan->add_option("--goal", goal_xy, "goal cell")->expected(2)->required()->type_name("X Y")->check(cell_number);
  plan->add_option("--heuristic", heuristic, "zero, manhattan, chebyshev, octile, euclidean, H/K, max(H1,H2) (not used by dijkstra)")
      ->check(heuristic_name());
  plan->add_option("--search", search, "astar, dijkstra or wastar")->check(cspace::apps::one_of({"astar", "dijkstra", "wastar"}));
  plan->add_option("--weight", weight, "weight of weighted A* (>= 1; used by wastar only)")->check(cspace::apps::real_number(1.0));
  plan->add_option("--svg", svg, "draw the map, expanded cells and the path")->check(cspace::apps::file_name());
  plan->add_flag("--json", json, "print JSON");

  auto* aud = app.add_subcommand("audit", "is a heuristic admissible and consistent? (against a reverse Dijkstra)");
  add_map_options(*aud, audit_map, true);
  aud->add_option("--goal", audit_goal, "goal cell")->expected(2)->required()->type_name("X Y")->check(cell_number);
  aud->add_option("--heuristic", audit_heuristic, "the heuristic to audit")->check(heuristic_name());
  aud->add_flag("--all", all, "audit every heuristic under both cost models and both connectivities");
  aud->add_flag("--json", json, "print JSON");

  auto* scen = app.add_subcommand("scen", "run every problem of a MovingAI .scen file and check its optimal length");
  scen->add_option("SCEN", scen_path, "scenario file")->required()->check(cspace::apps::file_name());
  scen->add_option("--map", scen_map, "the map (default: the one the scenarios name, beside the .scen file)")->check(cspace::apps::file_name());
  scen->add_option("--heuristic", scen_heuristic, "heuristic for A* (must be admissible to match)")->check(heuristic_name());
  scen->add_flag("--json", json, "print JSON");

  return cspace::apps::run(app, argc, argv, [&] {
    if (*plan) return run_plan(plan_map, start_xy, goal_xy, heuristic, search, weight, svg, json);
    if (*aud) return run_audit(audit_map, audit_goal, audit_heuristic, all, json);
    return run_scen(scen_path, scen_map, scen_heuristic, json);
  });
}
