// SPDX-License-Identifier: MIT
// cspace-bench: planner benchmarks through OMPL's Benchmark for the horn chain of OMPL's
// kinematic-chain demo, a box robot or a point on any scene; OMPL logs, CSV, per-run paths, SVG
// box plots and an index.html; shards and their merge.
#include <cspace/cspace.hpp>
#include <cspace/planning/benchmark.hpp>
#include <cspace/planning/plan.hpp>

#include "../common/cli.hpp"
#include "../common/format.hpp"
#include "../common/json.hpp"
#include "../common/robot.hpp"
#include "plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include <unistd.h>
#include <cerrno>
#include <cstring>

namespace {

using namespace cspace;
using apps::shortest;
namespace pl = cspace::planning;
namespace fs = std::filesystem;

constexpr double kDegrees = M_PI / 180.0;

// The write-up's worlds (the same text as data/env1.scene and data/env2.scene; a test compares).
const char* const kEnv1 =
    "# Environment 1 of the write-up: two rectangles in the 10 x 10 workspace.\n"
    "# rect NAME x y w h: lower-left corner (x, y), width w, height h.\n"
    "bounds 0 0 10 10\nrect A 3 3 1 4\nrect B 6 5 3 2\nstart 1 1 0\ngoal 9 9 0\n";
const char* const kEnv2 =
    "# Environment 2 of the write-up: three rectangles in the 10 x 10 workspace.\n"
    "bounds 0 0 10 10\nrect A 2 2 1 3\nrect B 5 5 3 3\nrect C 8 0 1 4\nstart 1 1 0\ngoal 9 9 0\n";
// The write-up's robot: a 1 x 0.5 box, reference point at its centre (data/robots/box.scene).
const char* const kBox = "robot box -0.5 -0.25 0.5 -0.25 0.5 0.25 -0.5 0.25\n";

const char* const kWriteUpPlanners = "RTP,EST,RRT,KPIECE1,PRM,STRIDE,RRTConnect";

// The shortest decimal that reads back as the same double, as Python's repr writes it (the
// shipped horn scenes were written by scripts/chain-horn): "0.05", "9.0", "1e-05".
std::string repr(double v) {
  char buf[64];
  const double a = std::fabs(v);
  const bool plain = a == 0 || (a >= 1e-4 && a < 1e16);
  const auto r = std::to_chars(buf, buf + sizeof buf, v, plain ? std::chars_format::fixed : std::chars_format::scientific);
  std::string s(buf, r.ptr);
  if (plain && s.find('.') == std::string::npos) s += ".0";
  if (!plain) {
    // Python writes a two-digit exponent at least: 1e-05.
    const std::size_t e = s.find('e');
    const std::size_t digits = e + 2;
    if (s.size() - digits < 2) s.insert(digits, "0");
  }
  return s;
}

// The horn channel of OMPL's kinematic-chain demo for n links (createHornEnvironment(n, ln n / n)),
// each wall segment a polygon 0.001 thick on the wall's outer side, with the demo's chain, start
// and goal: what scripts/chain-horn writes.
std::string horn_scene(unsigned n) {
  const double w = 1.0 / n, eps = std::log(static_cast<double>(n)) / n, thick = 0.001;
  std::ostringstream out;
  out << "# The horn channel of OMPL's kinematic-chain demo for " << n << " links (scripts/chain-horn " << n << ").\n";
  out << "bounds -1.1 -1.1 1.1 1.1\n";
  struct Wall {
    const char* name;
    double y0, scale, side;
  };
  for (const Wall& wall : {Wall{"lower", -eps, w * (1 + M_PI * eps), -1}, Wall{"upper", eps, w * (1 - M_PI * eps), 1}}) {
    double x = w, y = wall.y0, theta = 0;
    for (unsigned i = 0; i + 1 < n; ++i) {
      theta += M_PI / n;
      const double xn = x + std::cos(theta) * wall.scale, yn = y + std::sin(theta) * wall.scale;
      const double nx = -std::sin(theta) * wall.side, ny = std::cos(theta) * wall.side;
      out << "obstacle " << wall.name << i + 1;
      for (const auto& [px, py] : {std::pair{x, y}, {xn, yn}, {xn + thick * nx, yn + thick * ny}, {x + thick * nx, y + thick * ny}}) {
        out << ' ' << repr(px) << ' ' << repr(py);
      }
      out << '\n';
      x = xn;
      y = yn;
    }
  }
  out << "chain horn" << n << " 0 0 0\n";
  for (unsigned i = 0; i < n; ++i) out << "link " << repr(1.0 / n) << " 0\n";
  out << "chain-start " << repr(0.0);
  for (unsigned i = 1; i < n; ++i) out << ' ' << repr(180.0 / n);
  out << "\nchain-goal " << repr((M_PI - 0.001) * (180.0 / M_PI));  // as Python's math.degrees
  for (unsigned i = 1; i < n; ++i) out << ' ' << repr(0.0);
  out << '\n';
  return out.str();
}

struct Options {
  std::string planners = kWriteUpPlanners, motion = "certified", out = "out/bench", shard = "1/1", time = "60", memory = "4096";
  std::string runs = "20", seed = "1";
  bool simplify = false, quiet = false;
  // chain
  std::string links = "10", link_width = "0", write_scene;
  // box / point
  std::string scene;
  apps::RobotOptions robot;
  // merge
  std::vector<std::string> merge_dirs;
  std::vector<std::string> start, goal;  ///< box / point: X Y [THETA]
};

unsigned whole(const std::string& option, const std::string& text, unsigned long lo, unsigned long hi) {
  std::size_t used = 0;
  unsigned long v = 0;
  try {
    if (text.empty() || !std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); })) {
      throw std::invalid_argument("not digits");
    }
    v = std::stoul(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw InvalidArgument(option + ": '" + text + "' is not a whole number");
  if (v < lo || v > hi) throw InvalidArgument(option + ": " + text + " is not in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<unsigned>(v);
}

double real(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) throw InvalidArgument(option + ": '" + text + "' is not a number");
  if (!(v > 0)) throw InvalidArgument(option + ": must be positive, got " + text);
  return v;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// The request the common options describe (every check made before any run).
pl::BenchmarkRequest request_of(const Options& o) {
  pl::BenchmarkRequest r;
  r.planners.clear();
  if (o.planners == "all") {
    r.planners = pl::planner_names();
  } else {
    for (const std::string& p : split(o.planners, ',')) {
      if (p.empty()) throw InvalidArgument("--planners: an empty planner name in '" + o.planners + "'");
      r.planners.push_back(p);
    }
  }
  r.runs = whole("--runs", o.runs, 1, 1000000);
  r.time = real("--time", o.time);
  if (r.time > 1e6) throw InvalidArgument("--time: at most 1e6 seconds, got " + o.time);
  r.memory = real("--memory", o.memory);
  r.seed = whole("--seed", o.seed, 1, 4294967295UL);
  r.simplify = o.simplify;
  r.motion = o.motion == "discrete" ? MotionCheck::discrete : MotionCheck::certified;
  const std::vector<std::string> km = split(o.shard, '/');
  if (km.size() != 2) throw InvalidArgument("--shard: '" + o.shard + "' is not K/M");
  r.shard = whole("--shard K", km[0], 0, 1000000);
  r.shards = whole("--shard M", km[1], 0, 1000000);
  r.parameters["certified motions BOOLEAN"] = r.motion == MotionCheck::certified ? "1" : "0";
  r.parameters["simplify BOOLEAN"] = r.simplify ? "1" : "0";
  r.parameters["resolution REAL"] = shortest(r.resolution);
  return r;
}

// A benchmark to run: a problem, its name, and how its states are shown.
struct Job {
  std::string name, problem_text;
  pl::RobotKind kind = pl::RobotKind::point;
  Scene scene;
  std::optional<pl::Problem> problem;
  std::optional<double> shortest_length;
  std::string dir;
};

const char* motion_name(MotionCheck m) { return m == MotionCheck::certified ? "certified" : "discrete"; }

std::uint64_t fnv(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return h;
}

// The states of a path file: x y, x y theta (degrees) or joint angles (degrees).
std::string path_text(const pl::BenchmarkRun& r, pl::RobotKind kind) {
  std::ostringstream out;
  out << "# " << r.planner << " run " << r.run << ", seed " << r.seed << ": one state a line, "
      << (kind == pl::RobotKind::point ? "x y" : kind == pl::RobotKind::rigid ? "x y theta (degrees)" : "joint angles (degrees)") << '\n';
  for (const pl::State& s : r.path) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      const bool angle = kind == pl::RobotKind::chain || (kind == pl::RobotKind::rigid && i == 2);
      out << (i ? " " : "") << shortest(angle ? s[i] / kDegrees : s[i]);
    }
    out << '\n';
  }
  return out.str();
}

std::string path_file(const pl::BenchmarkRun& r) {
  char run[16];
  std::snprintf(run, sizeof run, "%04u", r.run);
  return "paths/" + r.planner + "-" + run + ".txt";
}

std::string property(const pl::BenchmarkRun& r, const std::string& key) {
  const auto it = r.properties.find(key);
  return it == r.properties.end() ? std::string() : it->second;
}

std::optional<double> number_property(const pl::BenchmarkRun& r, const std::string& key) {
  const std::string v = property(r, key);
  if (v.empty()) return std::nullopt;
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (*end != '\0' || !std::isfinite(d)) return std::nullopt;
  return d;
}

bool exact(const pl::BenchmarkRun& r) { return pl::status_name(std::atoi(property(r, "status ENUM").c_str())) == "exact"; }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + '"';
}

std::string runs_csv(const pl::BenchmarkData& d, pl::RobotKind kind) {
  std::ostringstream out;
  out << "planner,run,seed,status,certified,time,solution_length,simplified_length,graph_states,graph_motions,collision_checks,"
         "certified_motion_checks,state_checks,motion_checks,motion_states,memory"
      << (kind == pl::RobotKind::point ? ",optimality_ratio" : "") << ",path_file\n";
  for (const pl::BenchmarkRun& r : d.runs) {
    const bool has_path = !r.path.empty();
    const std::string certified = property(r, "certified BOOLEAN");
    out << csv_field(r.planner) << ',' << r.run << ',' << r.seed << ',' << csv_field(pl::status_name(std::atoi(property(r, "status ENUM").c_str())))
        << ',' << (certified.empty() ? "" : certified == "1" ? "true" : "false") << ',' << property(r, "time REAL") << ','
        << property(r, "solution length REAL") << ',' << property(r, "simplified solution length REAL") << ','
        << property(r, "graph states INTEGER") << ',' << property(r, "graph motions INTEGER") << ',' << property(r, "collision checks INTEGER")
        << ',' << property(r, "certified motion checks INTEGER") << ',' << property(r, "state checks INTEGER") << ','
        << property(r, "motion checks INTEGER") << ',' << property(r, "motion states INTEGER") << ',' << property(r, "memory REAL");
    if (kind == pl::RobotKind::point) out << ',' << property(r, "optimality ratio REAL");
    out << ',' << (has_path ? path_file(r) : "") << '\n';
  }
  return out.str();
}

// --- the record as JSON (runs.json), what merge reads --------------------------------------

nlohmann::json to_json(const pl::BenchmarkData& d, pl::RobotKind kind) {
  const pl::BenchmarkRequest& q = d.request;
  nlohmann::json planners = nlohmann::json::array(), runs = nlohmann::json::array();
  for (const pl::BenchmarkPlanner& p : d.planners) {
    planners.push_back({{"name", p.name}, {"ompl_name", p.ompl_name}, {"common", p.common}, {"setup_info", p.setup_info},
                        {"progress_names", p.progress_names}});
  }
  for (const pl::BenchmarkRun& r : d.runs) {
    runs.push_back({{"planner", r.planner}, {"run", r.run}, {"seed", r.seed}, {"properties", r.properties}, {"progress", r.progress}, {"path", r.path}});
  }
  return {{"format", "cspace-bench 1"},
          {"kind", kind == pl::RobotKind::point ? "point" : kind == pl::RobotKind::rigid ? "rigid" : "chain"},
          {"request",
           {{"name", q.name},
            {"problem", q.problem},
            {"planners", q.planners},
            {"runs", q.runs},
            {"time", q.time},
            {"memory", q.memory},
            {"seed", q.seed},
            {"simplify", q.simplify},
            {"motion", motion_name(q.motion)},
            {"resolution", q.resolution},
            {"shard", q.shard},
            {"shards", q.shards},
            {"parameters", q.parameters},
            {"shortest_length", q.shortest_length ? nlohmann::json(*q.shortest_length) : nlohmann::json(nullptr)}}},
          {"host", d.host},
          {"cpu_info", d.cpu_info},
          {"start_time_us", d.start_time_us},
          {"total_seconds", d.total_seconds},
          {"planners", planners},
          {"runs", runs}};
}

pl::BenchmarkData from_json(const nlohmann::json& j, pl::RobotKind& kind) {
  if (j.value("format", "") != "cspace-bench 1") throw InvalidArgument("not a cspace-bench output (no \"format\": \"cspace-bench 1\")");
  pl::BenchmarkData d;
  const std::string k = j.at("kind").get<std::string>();
  kind = k == "point" ? pl::RobotKind::point : k == "rigid" ? pl::RobotKind::rigid : pl::RobotKind::chain;
  const nlohmann::json& q = j.at("request");
  d.request.name = q.at("name").get<std::string>();
  d.request.problem = q.at("problem").get<std::string>();
  d.request.planners = q.at("planners").get<std::vector<std::string>>();
  d.request.runs = q.at("runs").get<unsigned>();
  d.request.time = q.at("time").get<double>();
  d.request.memory = q.at("memory").get<double>();
  d.request.seed = q.at("seed").get<std::uint32_t>();
  d.request.simplify = q.at("simplify").get<bool>();
  d.request.motion = q.at("motion").get<std::string>() == "discrete" ? MotionCheck::discrete : MotionCheck::certified;
  d.request.resolution = q.at("resolution").get<double>();
  d.request.shard = q.at("shard").get<unsigned>();
  d.request.shards = q.at("shards").get<unsigned>();
  d.request.parameters = q.at("parameters").get<std::map<std::string, std::string>>();
  if (!q.at("shortest_length").is_null()) d.request.shortest_length = q.at("shortest_length").get<double>();
  d.host = j.at("host").get<std::string>();
  d.cpu_info = j.at("cpu_info").get<std::string>();
  d.start_time_us = j.at("start_time_us").get<std::int64_t>();
  d.total_seconds = j.at("total_seconds").get<double>();
  for (const nlohmann::json& p : j.at("planners")) {
    d.planners.push_back({p.at("name").get<std::string>(), p.at("ompl_name").get<std::string>(),
                          p.at("common").get<std::map<std::string, std::string>>(), p.at("setup_info").get<std::string>(),
                          p.at("progress_names").get<std::vector<std::string>>()});
  }
  for (const nlohmann::json& r : j.at("runs")) {
    pl::BenchmarkRun run;
    run.planner = r.at("planner").get<std::string>();
    run.run = r.at("run").get<unsigned>();
    run.seed = r.at("seed").get<std::uint32_t>();
    run.properties = r.at("properties").get<std::map<std::string, std::string>>();
    run.progress = r.at("progress").get<std::vector<std::map<std::string, std::string>>>();
    run.path = r.at("path").get<std::vector<pl::State>>();
    d.runs.push_back(std::move(run));
  }
  return d;
}

// --- pictures and the page -----------------------------------------------------------------

// Per planner (request order): its runs, those with an exact solution, and those also certified.
std::vector<apps::bench::Solved> solved_of(const pl::BenchmarkData& d) {
  std::vector<apps::bench::Solved> out;
  for (const std::string& p : d.request.planners) {
    apps::bench::Solved s;
    s.planner = p;
    for (const pl::BenchmarkRun& r : d.runs) {
      if (r.planner != p) continue;
      ++s.runs;
      s.exact += exact(r);
      s.certified += exact(r) && property(r, "certified BOOLEAN") == "1";
    }
    out.push_back(s);
  }
  return out;
}

std::vector<apps::bench::Series> series_of(const pl::BenchmarkData& d, const std::string& key, bool exact_only) {
  std::vector<apps::bench::Series> out;
  for (const std::string& p : d.request.planners) {
    apps::bench::Series s;
    s.planner = p;
    for (const pl::BenchmarkRun& r : d.runs) {
      if (r.planner != p) continue;
      ++s.runs;
      if (exact_only && !exact(r)) continue;
      if (const auto v = number_property(r, key)) s.values.push_back(*v);
    }
    out.push_back(s);
  }
  return out;
}

std::string quartiles(const apps::bench::Series& s) {
  const apps::bench::Summary m = apps::bench::summarize(s.values);
  if (m.n == 0) return "<td>–</td>";
  auto f = [](double v) {
    std::ostringstream o;
    if (std::fabs(v) >= 1000) {
      o << std::llround(v);  // counts and long times: 15002, not 1.5e+04
    } else {
      o.precision(4);
      o << v;
    }
    return o.str();
  };
  return "<td>" + f(m.median) + " <small>[" + f(m.q1) + ", " + f(m.q3) + "]</small></td>";
}

std::string index_html(const pl::BenchmarkData& d, const std::string& title, const std::vector<std::pair<std::string, std::string>>& plots) {
  using apps::bench::escape;
  const pl::BenchmarkRequest& q = d.request;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escape(title) << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:1.5em;max-width:1200px}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:3px 8px;text-align:right;white-space:nowrap}th{background:#eef}td:first-child{text-align:left}"
       "img{display:block;margin:1em 0;max-width:100%}small{color:#666}</style>\n</head>\n<body>\n<h1>"
    << escape(title) << "</h1>\n<p>" << escape(q.problem) << "<br>" << q.runs << " runs per planner, " << shortest(q.time)
    << " s and " << shortest(q.memory) << " MB per run, seeds " << q.seed << " to " << (static_cast<std::uint64_t>(q.seed) + q.runs - 1)
    << ", " << motion_name(q.motion) << " motion checks"
    << (q.simplify ? ", paths simplified" : "") << "; host " << escape(d.host) << ", " << shortest(std::round(d.total_seconds * 10) / 10)
    << " s in all.</p>\n<p>Files: <a href=\"benchmark.log\">benchmark.log</a> (OMPL's format; <code>ompl_benchmark_statistics "
       "benchmark.log -d benchmark.db</code> makes Planner Arena's database), <a href=\"runs.csv\">runs.csv</a>, "
       "<a href=\"runs.json\">runs.json</a> (for <code>cspace-bench merge</code>), <code>paths/</code>.</p>\n";
  h << "<h2>Medians [quartiles]</h2>\n<table id=\"summary\">\n<tr><th>planner</th><th>runs</th><th>exact</th><th>certified</th>"
       "<th>time (s)</th><th>solution length</th><th>graph states</th><th>collision checks</th></tr>\n";
  const auto times = series_of(d, "time REAL", false), lengths = series_of(d, "solution length REAL", true),
             states = series_of(d, "graph states INTEGER", false), checks = series_of(d, "collision checks INTEGER", false);
  const std::vector<apps::bench::Solved> solved = solved_of(d);
  for (std::size_t i = 0; i < q.planners.size(); ++i) {
    const std::size_t n = solved[i].runs;
    auto pct = [n](std::size_t k) { return n ? shortest(std::round(1000.0 * k / n) / 10) + " %" : std::string("–"); };
    h << "<tr><td>" << escape(q.planners[i]) << "</td><td>" << n << "</td><td>" << pct(solved[i].exact) << "</td><td>"
      << pct(solved[i].certified) << "</td>"
      << quartiles(times[i]) << quartiles(lengths[i]) << quartiles(states[i]) << quartiles(checks[i]) << "</tr>\n";
  }
  h << "</table>\n<p><small>Solution length over runs with an exact solution; the others over all runs. \"certified\": exact, and "
       "the path passed the certified re-check (no motion of it collides, however thin the obstacle).</small></p>\n";
  for (const auto& [file, alt] : plots) h << "<img src=\"" << escape(file) << "\" alt=\"" << escape(alt) << "\">\n";
  // For the browser test: how many plots the browser drew (decoded with a size).
  h << "<script>\nwindow.addEventListener('load', function () {\n  var images = document.images, drawn = 0;\n"
       "  for (var i = 0; i < images.length; ++i) if (images[i].complete && images[i].naturalWidth > 0) ++drawn;\n"
       "  document.body.setAttribute('data-rendered', drawn + '/' + images.length);\n});\n</script>\n</body>\n</html>\n";
  return h.str();
}

// Writes DIR's files, all or nothing.
void write_outputs(const pl::BenchmarkData& d, pl::RobotKind kind, const std::string& dir, const std::string& title) {
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("benchmark.log", pl::ompl_log(d));
  files.emplace_back("runs.csv", runs_csv(d, kind));
  files.emplace_back("runs.json", apps::json_text(to_json(d, kind)));
  for (const pl::BenchmarkRun& r : d.runs) {
    if (!r.path.empty()) files.emplace_back(path_file(r), path_text(r, kind));
  }
  using apps::bench::box_plot;
  files.emplace_back("time.svg", box_plot(title + ": time", "time per run (s)", series_of(d, "time REAL", false), true));
  files.emplace_back("length.svg", box_plot(title + ": solution length", "solution length (exact solutions)",
                                            series_of(d, "solution length REAL", true), false));
  files.emplace_back("states.svg", box_plot(title + ": graph states", "states in the planner's graph", series_of(d, "graph states INTEGER", false), true));
  files.emplace_back("solved.svg", apps::bench::solved_chart(title + ": runs solved", solved_of(d)));
  files.emplace_back("index.html", index_html(d, title, {{"time.svg", "time per run"}, {"length.svg", "solution length"},
                                                         {"states.svg", "graph states"}, {"solved.svg", "runs solved"}}));
  std::vector<std::pair<std::string, std::string_view>> views;
  std::vector<std::string> paths;
  paths.reserve(files.size());
  for (const auto& [name, text] : files) paths.push_back((fs::path(dir) / name).string());
  for (std::size_t i = 0; i < files.size(); ++i) views.emplace_back(paths[i], files[i].second);
  // The directories this call makes are removed again when the files cannot be written.
  std::vector<fs::path> made;
  std::error_code ec;
  // (symlink_status: a symbolic link, even a dangling one, is there and never removed.)
  for (fs::path p = fs::path(dir) / "paths"; !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) {
    made.push_back(p);
  }
  try {
    fs::create_directories(fs::path(dir) / "paths");
    write_files_atomically(views);
  } catch (const std::exception& e) {
    for (const fs::path& p : made) fs::remove(p, ec);  // only when empty
    if (dynamic_cast<const Error*>(&e)) throw;
    throw Error("cannot write " + dir + ": " + e.what());
  }
  // Path files of an earlier benchmark in DIR would read as this one's: remove them.
  std::set<std::string> current;
  for (const pl::BenchmarkRun& r : d.runs) {
    if (!r.path.empty()) current.insert(fs::path(path_file(r)).filename().string());
  }
  // Only files named as cspace-bench names them: a planner's name, a dash, a run number.
  const std::regex ours(R"(([A-Za-z0-9]+)-[0-9]{4,}\.txt)");
  const std::vector<std::string> planners = pl::planner_names();
  for (const auto& entry : fs::directory_iterator(fs::path(dir) / "paths", ec)) {
    const std::string name = entry.path().filename().string();
    std::smatch m;
    if (!entry.is_regular_file(ec) || entry.is_symlink(ec) || !std::regex_match(name, m, ours) || current.count(name)) continue;
    if (std::find(planners.begin(), planners.end(), m[1].str()) != planners.end()) fs::remove(entry.path(), ec);
  }
}

// Fails (before any run) when DIR cannot become an output directory: it, or its nearest
// existing ancestor, is not a writable directory; DIR/paths exists and is not a writable
// directory; a symbolic link on the way is dangling; an output file's name is taken by a directory.
void check_output_dir(const std::string& dir) {
  if (dir.empty()) throw InvalidArgument("-o: an empty output directory name");
  std::error_code ec;
  auto writable_dir = [&](const fs::path& p) {
    if (fs::is_symlink(fs::symlink_status(p, ec)) && !fs::exists(fs::status(p, ec))) {
      throw Error("cannot write " + dir + ": " + p.string() + " is a symbolic link to nothing");
    }
    if (!fs::is_directory(p, ec)) throw Error("cannot write " + dir + ": " + p.string() + " is not a directory");
    if (::access(p.c_str(), W_OK | X_OK) != 0) throw Error("cannot write " + dir + ": " + p.string() + ": " + std::strerror(errno));
  };
  fs::path p = fs::absolute(dir, ec);
  while (!p.empty() && !fs::exists(fs::symlink_status(p, ec))) p = p.parent_path();
  writable_dir(p);
  const fs::path paths = fs::path(dir) / "paths";
  if (fs::exists(fs::symlink_status(paths, ec))) writable_dir(paths);
  for (const char* f : {"benchmark.log", "runs.csv", "runs.json", "time.svg", "length.svg", "states.svg", "solved.svg", "index.html"}) {
    if (fs::is_directory(fs::path(dir) / f, ec)) throw Error("cannot write " + (fs::path(dir) / f).string() + ": it is a directory");
  }
}

std::string title_of(const pl::BenchmarkData& d) {
  return d.request.name + " (" + motion_name(d.request.motion) + ")";
}

void run_job(const Job& job, pl::BenchmarkRequest request, const Options& o) {
  request.name = job.name;
  request.problem = job.problem_text;
  request.shortest_length = job.shortest_length;
  pl::check_request(request);
  check_output_dir(job.dir);
  const bool quiet = o.quiet;
  auto progress = [&](const pl::BenchmarkProgress& p) {
    if (quiet) return;
    auto secs = [](double s) { return shortest(std::round(s * 10) / 10) + " s"; };
    const bool sharded = request.shards > 1;
    std::cerr << "cspace-bench: " << job.name << ": " << p.planner << " run " << p.run + 1 << " of " << request.runs << (p.done ? " done" : "");
    if (sharded) std::cerr << " (" << p.planner_runs_done + (p.done ? 0 : 1) << " of its " << p.planner_runs << " in this shard)";
    std::cerr << ", solved " << p.planner_solved << " so far; " << secs(p.elapsed) << " elapsed, about " << secs(p.left) << " left ("
              << p.runs_done << " of " << p.runs_total << " runs done)\n";
  };
  const pl::BenchmarkData data = pl::run_benchmark(*job.problem, request, progress);
  write_outputs(data, job.kind, job.dir, title_of(data));
  std::cout << job.name << ": " << data.runs.size() << " runs in " << shortest(std::round(data.total_seconds * 10) / 10) << " s; results in "
            << job.dir << "/ (index.html, benchmark.log, runs.csv, runs.json, paths/, time.svg, length.svg, states.svg, solved.svg)\n";
}

std::string state_text(const pl::State& s, pl::RobotKind kind) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool angle = kind == pl::RobotKind::chain || (kind == pl::RobotKind::rigid && i == 2);
    out += (i ? " " : "") + shortest(angle ? s[i] / kDegrees : s[i]);
  }
  return out;
}

Job scene_job(const std::string& scene_arg, const Options& o, bool point, const std::string& dir) {
  Job job;
  job.kind = point ? pl::RobotKind::point : pl::RobotKind::rigid;
  std::string text_name, scene_text;
  if (scene_arg == "env1" || scene_arg == "env2") {
    scene_text = scene_arg == "env1" ? kEnv1 : kEnv2;
    job.scene = parse_scene(scene_text, scene_arg + " (the write-up's)");
    text_name = scene_arg;
  } else {
    // Read once: the text is parsed and hashed (the hash tells experiments apart in a merge).
    scene_text = read_text_file(scene_arg);
    const std::optional<SceneFormat> format = format_from_path(scene_arg);
    job.scene = format ? parse(scene_text, *format, scene_arg) : read_scene_file(scene_arg);  // (the latter: its error)
    // The experiment's name goes on one line of OMPL's log, and Planner Arena splits on spaces.
    text_name = fs::path(scene_arg).stem().string();
    for (char& c : text_name) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
    }
  }
  auto placement = [&](const std::vector<std::string>& values, const std::optional<Placement>& from_scene, const char* what) {
    if (values.empty()) {
      if (!from_scene) throw apps::UsageError(scene_arg + " has no " + what + ": give --" + what + " X Y [THETA]");
      return *from_scene;
    }
    if (values.size() != 2 && values.size() != 3) throw apps::UsageError(std::string("--") + what + " takes X Y [THETA] (degrees)");
    Placement out;
    try {
      out.position = ExactPoint2{Decimal::parse(values[0]), Decimal::parse(values[1])};
      if (values.size() == 3) out.theta_degrees = Decimal::parse(values[2]);
      check_coordinate_range(out.position.x);
      check_coordinate_range(out.position.y);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(std::string("--") + what + ": " + e.what());
    }
    return out;
  };
  job.scene.start = placement(o.start, job.scene.start, "start");
  job.scene.goal = placement(o.goal, job.scene.goal, "goal");
  const Pose2 s = job.scene.start->to_pose(), g = job.scene.goal->to_pose();
  std::string robot_text = "point";
  if (point) {
    if (!o.robot.file.empty() || !o.robot.rect.empty()) throw apps::UsageError("point benchmarks plan for a point: --robot and --robot-rect are for box");
    job.problem = pl::Problem::point(job.scene, s.position, g.position);
    if (job.scene.bounds) {
      const VisibilityGraph graph(job.scene);
      const ShortestPath sp = graph.shortest_path(job.scene.start->position, job.scene.goal->position);
      if (sp.status == PathStatus::found) job.shortest_length = sp.length;
    }
  } else {
    if (o.robot.point) throw apps::UsageError("box benchmarks a box: for a point robot, use `cspace-bench point`");
    Robot robot;
    if (!o.robot.file.empty() || !o.robot.rect.empty()) {
      robot = apps::choose_robot(job.scene, o.robot).robot;
    } else if (job.scene.robot && !job.scene.robot->is_point()) {
      robot = *job.scene.robot;
    } else {
      robot = *parse_scene(kBox, "the write-up's box").robot;
    }
    Scene holder;
    holder.robot = robot;
    robot_text = robot.name + " (" + std::to_string(robot.shape.vertices.size()) + " vertices, hash " +
                 std::to_string(fnv(format_scene(holder))) + ")";
    job.problem = pl::Problem::rigid(job.scene, CollisionRobot::rigid(robot), s, g);
  }
  job.name = text_name + "-" + (point ? "point" : "box");
  job.dir = dir;
  // The file's name and content, not the path it was given by (shards run in other folders).
  job.problem_text = "scene " + fs::path(scene_arg).filename().string() + " (hash " + std::to_string(fnv(scene_text)) + "), robot " + robot_text + ", start " +
                     state_text(job.problem->start(), job.kind) + ", goal " + state_text(job.problem->goal(), job.kind);
  return job;
}

Job chain_job(const Options& o) {
  const unsigned n = whole("--links", o.links, 2, 1000);
  char* end = nullptr;
  const double width = std::strtod(o.link_width.c_str(), &end);
  if (o.link_width.empty() || *end != '\0' || !std::isfinite(width) || width < 0) {
    throw InvalidArgument("--link-width: must be a number >= 0, got '" + o.link_width + "'");
  }
  Job job;
  job.kind = pl::RobotKind::chain;
  const std::string text = horn_scene(n);
  job.scene = parse_scene(text, "horn-" + std::to_string(n) + " (generated)");
  std::vector<ChainLink> links;
  pl::State start, goal;
  for (std::size_t k = 0; k < n; ++k) {
    links.push_back({job.scene.chain->lengths[k].to_double(), width});
    start.push_back(job.scene.chain->start_degrees[k].to_double() * kDegrees);
    goal.push_back(job.scene.chain->goal_degrees[k].to_double() * kDegrees);
  }
  job.problem = pl::Problem::chain(job.scene, CollisionRobot::chain(links), Pose2{{0, 0}, 0}, start, goal);
  job.name = "chain-horn-" + std::to_string(n);
  job.dir = o.out;
  job.problem_text = "the horn of OMPL's kinematic-chain demo, " + std::to_string(n) + " links of length 1/" + std::to_string(n) +
                     " and width " + shortest(width) + " (scene hash " + std::to_string(fnv(text)) + ")";
  return job;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Benchmarks OMPL planners through ompl::tools::Benchmark on the horn chain of OMPL's kinematic-chain\n"
               "demo, a box robot or a point robot on any scene. Writes OMPL's benchmark log (for\n"
               "ompl_benchmark_statistics and Planner Arena), runs.csv, each run's path, SVG box plots and an\n"
               "index.html. Run i of every planner uses seed K + i; --shard K/M runs a share, `merge` joins shares.",
               "cspace-bench"};
  apps::show_defaults(app);
  app.require_subcommand(1);
  Options o;
  auto common = [&](CLI::App* sub) {
    sub->add_option("--planners", o.planners, "planners, comma-separated (cspace-plan --list-planners), or 'all'");
    sub->add_option("--runs", o.runs, "runs per planner");
    sub->add_option("--time", o.time, "seconds per run");
    sub->add_option("--memory", o.memory, "MB a run may add to the process");
    sub->add_option("--seed", o.seed, "run i of every planner uses seed K + i (1 to 4294967295)");
    sub->add_flag("--simplify", o.simplify, "simplify each solution with OMPL's PathSimplifier (recorded beside the raw length)");
    sub->add_option("--motion", o.motion, "motion check while planning: certified, or discrete (OMPL's resolution check)")
        ->check(apps::one_of({"certified", "discrete"}));
    sub->add_option("--shard", o.shard, "run only share K of M (runs dealt round-robin); join shares with `merge`")->type_name("K/M");
    sub->add_option("-o,--out", o.out, "output directory");
    sub->add_flag("-q,--quiet", o.quiet, "no progress lines on stderr");
  };
  CLI::App* chain = app.add_subcommand("chain", "the horn channel of OMPL's kinematic-chain demo for an N-link chain");
  common(chain);
  chain->add_option("--links", o.links, "number of links N (each 1/N long)");
  chain->add_option("--link-width", o.link_width, "width of each link (0: line segments, as in the demo)");
  chain->add_option("--write-scene", o.write_scene, "write the horn scene to FILE and exit (no benchmark)")->check(apps::file_name());
  CLI::App* box = app.add_subcommand("box", "a box (or polygon) robot in SE(2) on a scene");
  common(box);
  box->add_option("SCENE", o.scene, "scene file, or env1 / env2 (the write-up's worlds); default: both, in OUT/env1 and OUT/env2");
  apps::add_robot_options(*box, o.robot);
  box->get_option("--robot")->description("robot file: any scene file with a 'robot' statement; default: the scene's own robot, else the write-up's 1 x 0.5 box");
  CLI::App* point = app.add_subcommand("point", "a point robot in the plane on a scene (records each run's optimality ratio)");
  common(point);
  point->add_option("SCENE", o.scene, "scene file, or env1 / env2 (the write-up's worlds); default: both, in OUT/env1 and OUT/env2");
  for (CLI::App* sub : {box, point}) {
    sub->add_option("--start", o.start, "start X Y [THETA] (degrees), instead of the scene's")->expected(2, 3);
    sub->add_option("--goal", o.goal, "goal X Y [THETA] (degrees), instead of the scene's")->expected(2, 3);
    sub->add_option("--write-scene", o.write_scene, "write SCENE's text (env1 / env2: the built-in world) to FILE and exit")->check(apps::file_name());
  }
  CLI::App* merge = app.add_subcommand("merge", "join the outputs of the shards of one experiment");
  merge->add_option("DIR", o.merge_dirs, "shard output directories")->required()->expected(-1);
  merge->add_option("-o,--out", o.out, "output directory")->required();

  return apps::run(app, argc, argv, [&] {
    pl::quiet_ompl(true);
    if (merge->parsed()) {
      check_output_dir(o.out);
      std::error_code ec;
      for (const std::string& dir : o.merge_dirs) {
        if (fs::weakly_canonical(dir, ec) == fs::weakly_canonical(o.out, ec)) {
          throw apps::UsageError("-o " + o.out + " is one of the shards merged: write the merge elsewhere");
        }
      }
      std::vector<pl::BenchmarkData> shards;
      std::optional<pl::RobotKind> kind;
      for (const std::string& dir : o.merge_dirs) {
        const std::string file = (fs::path(dir) / "runs.json").string();
        std::ifstream in(file);
        if (!in) throw Error("cannot read " + file + ": not a cspace-bench output directory");
        nlohmann::json j;
        try {
          j = nlohmann::json::parse(in);
        } catch (const nlohmann::json::exception& e) {
          throw ParseError(file, 1, 1, std::string("not JSON: ") + e.what());
        }
        pl::RobotKind k = pl::RobotKind::point;
        try {
          shards.push_back(from_json(j, k));
        } catch (const nlohmann::json::exception& e) {
          throw ParseError(file, 1, 1, std::string("not a cspace-bench record: ") + e.what());
        } catch (const InvalidArgument& e) {
          throw ParseError(file, 1, 1, e.what());
        }
        if (kind && *kind != k) throw InvalidArgument(file + ": the outputs are of different experiments (robots of different kinds)");
        kind = k;
      }
      const pl::BenchmarkData merged = pl::merge_benchmarks(shards);
      write_outputs(merged, *kind, o.out, title_of(merged));
      std::cout << "merged " << shards.size() << " shards, " << merged.runs.size() << " runs; results in " << o.out << "/\n";
      return 0;
    }
    if (chain->parsed()) {
      if (!o.write_scene.empty()) {
        write_file_atomically(o.write_scene, horn_scene(whole("--links", o.links, 2, 1000)));
        return 0;
      }
      const pl::BenchmarkRequest request = request_of(o);
      const Job job = chain_job(o);
      run_job(job, request, o);
      return 0;
    }
    const bool is_point = point->parsed();
    if (!o.write_scene.empty()) {
      if (o.scene != "env1" && o.scene != "env2") throw apps::UsageError("--write-scene writes a built-in world: give SCENE env1 or env2");
      write_file_atomically(o.write_scene, o.scene == "env1" ? kEnv1 : kEnv2);
      return 0;
    }
    const pl::BenchmarkRequest request = request_of(o);
    std::vector<Job> jobs;
    if (o.scene.empty()) {
      for (const char* world : {"env1", "env2"}) jobs.push_back(scene_job(world, o, is_point, (fs::path(o.out) / world).string()));
    } else {
      jobs.push_back(scene_job(o.scene, o, is_point, o.out));
    }
    // Every problem is built (and its errors found) before the first run.
    for (const Job& job : jobs) {
      pl::BenchmarkRequest r = request;
      r.name = job.name;
      pl::check_request(r);
      check_output_dir(job.dir);
    }
    for (const Job& job : jobs) run_job(job, request, o);
    return 0;
  });
}
