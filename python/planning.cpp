// SPDX-License-Identifier: MIT
// The Python module's planning part (cspace::planning): problems, OMPL plans and benchmarks.
#include "common.hpp"

#include <cspace/planning/benchmark.hpp>
#include <cspace/planning/plan.hpp>


#include <cmath>
#include <sstream>

namespace cspace::python {

using namespace pybind11::literals;
using release = py::call_guard<py::gil_scoped_release>;
namespace pl = cspace::planning;

namespace {

constexpr double kRadiansPerDegree = M_PI / 180.0;

py::array_t<double> state_array(const pl::State& s) {
  py::array_t<double> a(static_cast<py::ssize_t>(s.size()));
  std::copy(s.begin(), s.end(), a.mutable_data());
  return a;
}

std::size_t width_of(const std::vector<pl::State>& states, std::size_t fallback) {
  return states.empty() ? fallback : states.front().size();
}

// A plan and the dimension of its problem's states, so an empty path is still N x d.
struct PlanOutcome {
  pl::PlanResult result;
  std::size_t dimension = 0;
};

PlanOutcome run_plan(const pl::Problem& problem, const pl::PlanRequest& request) {
  PlanOutcome out;
  out.dimension = problem.dimension();
  py::gil_scoped_release unlocked;
  out.result = pl::plan(problem, request);
  return out;
}

pl::PlanRequest request_of(std::string planner, double time, std::optional<std::uint64_t> seed, bool simplify,
                           MotionCheck motion, double resolution, bool keep_graph,
                           std::map<std::string, std::string> parameters) {
  pl::PlanRequest r;
  r.planner = std::move(planner);
  r.time = time;
  r.seed = seed;
  r.simplify = simplify;
  r.motion = motion;
  r.resolution = resolution;
  r.keep_graph = keep_graph;
  r.parameters = std::move(parameters);
  return r;
}

// The problem plan(scene, robot, ...) means: the robot given (a Robot, Polygon or
// CollisionRobot), else the scene's robot, else the scene's chain, else a point; start and goal
// given (a point, an (x, y, yaw) pose with yaw in radians, or joint angles in radians), else the
// scene's (its headings and joint angles are degrees).
// o as a T, or InvalidArgument saying what `what` must be (pybind11's own cast error names no
// argument and is not a cspace.Error).
template <typename T>
T cast_arg(const py::object& o, const std::string& what) {
  try {
    return o.cast<T>();
  } catch (const py::cast_error&) {
    throw InvalidArgument(what + ", not " + py::repr(o).cast<std::string>());
  }
}

pl::Problem problem_for(const Scene& scene, const py::object& robot, const py::object& start, const py::object& goal,
                        const py::object& base) {
  enum class Kind { point, rigid, chain } kind = Kind::point;
  std::optional<CollisionRobot> body;
  if (robot.is_none()) {
    if (scene.robot && !scene.robot->is_point()) {
      kind = Kind::rigid;
      body = CollisionRobot::rigid(*scene.robot);
    } else if (scene.chain) {
      kind = Kind::chain;
      std::vector<ChainLink> links;
      for (std::size_t k = 0; k < scene.chain->lengths.size(); ++k) {
        links.push_back({scene.chain->lengths[k].to_double(), scene.chain->widths[k].to_double()});
      }
      body = CollisionRobot::chain(links);
    }
  } else if (py::isinstance<CollisionRobot>(robot)) {
    body = robot.cast<CollisionRobot>();
    kind = body->is_chain() ? Kind::chain : Kind::rigid;
  } else {
    const Robot r = py::isinstance<Robot>(robot)
                        ? robot.cast<Robot>()
                        : Robot{"robot", cast_arg<Polygon>(robot, "robot must be a Robot, a Polygon, a CollisionRobot or None")};
    if (!r.is_point()) {
      kind = Kind::rigid;
      body = CollisionRobot::rigid(r);
    }
  }
  auto placement = [&](const py::object& given, const std::optional<Placement>& own, const char* which) {
    if (!given.is_none()) return given;
    if (!own) throw InvalidArgument(std::string("the scene has no ") + which + ": give " + which + "=");
    if (kind == Kind::point) return py::cast(own->position.approx());
    return py::cast(own->to_pose());
  };
  auto joints = [&](const py::object& given, const std::vector<Decimal>& own, const char* which) {
    if (!given.is_none()) return cast_arg<pl::State>(given, std::string(which) + " must be the chain's joint angles (radians)");
    if (!scene.chain || own.empty()) throw InvalidArgument(std::string("the scene's chain has no ") + which + " angles: give " + which + "=");
    pl::State s;
    for (const Decimal& d : own) s.push_back(d.to_double() * kRadiansPerDegree);
    return s;
  };
  switch (kind) {
    case Kind::point: {
      const Point2 a = cast_arg<Point2>(placement(start, scene.start, "start"), "start must be an (x, y) point for a point robot");
      const Point2 b = cast_arg<Point2>(placement(goal, scene.goal, "goal"), "goal must be an (x, y) point for a point robot");
      py::gil_scoped_release unlocked;
      return pl::Problem::point(scene, a, b);
    }
    case Kind::rigid: {
      const Pose2 a = cast_arg<Pose2>(placement(start, scene.start, "start"), "start must be an (x, y, yaw) pose for a rigid robot");
      const Pose2 b = cast_arg<Pose2>(placement(goal, scene.goal, "goal"), "goal must be an (x, y, yaw) pose for a rigid robot");
      py::gil_scoped_release unlocked;
      return pl::Problem::rigid(scene, *body, a, b);
    }
    case Kind::chain:
    default: {
      Pose2 at;
      if (!base.is_none()) at = cast_arg<Pose2>(base, "base must be an (x, y, yaw) pose");
      else if (scene.chain) at = Pose2{scene.chain->base.approx(), scene.chain->base_theta_degrees.to_double() * kRadiansPerDegree};
      const pl::State a = joints(start, scene.chain ? scene.chain->start_degrees : std::vector<Decimal>{}, "start");
      const pl::State b = joints(goal, scene.chain ? scene.chain->goal_degrees : std::vector<Decimal>{}, "goal");
      py::gil_scoped_release unlocked;
      return pl::Problem::chain(scene, *body, at, a, b);
    }
  }
}

void bind_problem(py::module_& m) {
  bind_enum<pl::RobotKind>(m, "RobotKind", "Which robot a problem plans for: point [x, y], rigid [x, y, theta], chain [joints].",
                           {{"point", pl::RobotKind::point, "states [x, y]"}, {"rigid", pl::RobotKind::rigid, "states [x, y, theta] (radians)"}, {"chain", pl::RobotKind::chain, "states [joint 1, ..., joint n] (radians)"}});
  py::class_<pl::Problem> problem(m, "Problem",
                                  "A planning problem: a collision world built once from a scene, a robot, its start and "
                                  "goal, and the state space's bounds. Immutable, cheap to copy. States are float arrays "
                                  "(radians for headings and joints).");
  problem
      .def_static("point", &pl::Problem::point, "scene"_a, "start"_a, "goal"_a, release(),
                  "A point robot from start to goal; InvalidArgument when either collides or the plane is unbounded.")
      .def_static("rigid", &pl::Problem::rigid, "scene"_a, "robot"_a, "start"_a, "goal"_a, release(),
                  "A rigid robot (CollisionRobot) from start to goal poses (x, y, yaw radians).")
      .def_static("chain", &pl::Problem::chain, "scene"_a, "robot"_a, "base"_a, "start"_a, "goal"_a, release(),
                  "A chain on the fixed base from joint angles start to goal (radians, one per link).")
      .def("kind", &pl::Problem::kind, "The robot kind.")
      .def("world", &pl::Problem::world, py::return_value_policy::reference_internal, "The collision world.")
      .def("robot", &pl::Problem::robot, "The robot (InvalidArgument for a point problem).")
      .def("start", [](const pl::Problem& p) { return state_array(p.start()); }, "The start state.")
      .def("goal", [](const pl::Problem& p) { return state_array(p.goal()); }, "The goal state.")
      .def("base", &pl::Problem::base, "The chain's fixed base (the origin for other kinds).")
      .def("bounds", &pl::Problem::bounds, "Bounds of the position (x, y).")
      .def("dimension", &pl::Problem::dimension, "Number of state coordinates.")
      .def("collides", &pl::Problem::collides, "state"_a, release(), "Whether a state collides, and with what.")
      .def("motion_valid", &pl::Problem::motion_valid, "a"_a, "b"_a, "mode"_a = MotionCheck::certified,
           "resolution"_a = 0.01, release(), "Whether the straight motion from a to b is free (as the planners check it).")
      .def("distance", &pl::Problem::distance, "a"_a, "b"_a,
           "The straight motion's length in the planning metric (Euclidean; |dp| + 0.5 |dtheta|; the chain demo's).");
}

void bind_plan(py::module_& m) {
  bind_enum<pl::PlanStatus>(m, "PlanStatus", "How a plan ended.",
                            {{"exact", pl::PlanStatus::exact, "a path to the goal"}, {"approximate", pl::PlanStatus::approximate, "time ran out: a path to the state nearest the goal"}, {"none", pl::PlanStatus::none, "no path"}});

  py::class_<pl::PlanRequest> request(m, "PlanRequest", "What to plan with.");
  request.def(py::init(&request_of), "planner"_a = "RRTConnect", "time"_a = 1.0, "seed"_a = py::none(), "simplify"_a = false,
              "motion"_a = MotionCheck::certified, "resolution"_a = 0.01, "keep_graph"_a = false,
              "parameters"_a = std::map<std::string, std::string>{});
  def_field(request, "planner", &pl::PlanRequest::planner, "A name of planner_names().");
  def_field(request, "time", &pl::PlanRequest::time, "Seconds the planner may run, in (0, 1e6].");
  def_field(request, "seed", &pl::PlanRequest::seed, "Seed of OMPL's random generators (None: OMPL's own).");
  def_field(request, "simplify", &pl::PlanRequest::simplify, "Shorten the path with OMPL's PathSimplifier.");
  def_field(request, "motion", &pl::PlanRequest::motion, "How motions are checked while planning.");
  def_field(request, "resolution", &pl::PlanRequest::resolution, "The discrete check's step, a fraction of the largest extent.");
  def_field(request, "keep_graph", &pl::PlanRequest::keep_graph, "Return the planner's graph.");
  def_field(request, "parameters", &pl::PlanRequest::parameters, "Planner parameters by name (e.g. RTP's goal_bias).");

  py::class_<PlanOutcome> result(m, "PlanResult",
                                 "A plan. Every path is re-checked with the certified check; one that fails is not "
                                 "reported (status none, the path in rejected_path). Paths are N x d float arrays.");
  result.def_property_readonly("status", [](const PlanOutcome& o) { return o.result.status; }, "exact, approximate or none.")
      .def_property_readonly("planner", [](const PlanOutcome& o) { return o.result.planner; }, "The planner's name.")
      .def_property_readonly("seconds", [](const PlanOutcome& o) { return o.result.seconds; }, "Time spent in the planner's solve.")
      .def_property_readonly("simplify_seconds", [](const PlanOutcome& o) { return o.result.simplify_seconds; }, "Time spent simplifying.")
      .def_property_readonly("path", [](const PlanOutcome& o) { return rows_array(o.result.path, o.dimension); },
                             "Start first, an N x d float array (N x 3 (x, y, yaw) for a rigid robot).")
      .def_property_readonly("length", [](const PlanOutcome& o) { return o.result.length; }, "Length of path, in the space's metric.")
      .def_property_readonly("unsimplified_length", [](const PlanOutcome& o) { return o.result.unsimplified_length; },
                             "Length before simplification.")
      .def_property_readonly("unsimplified_path", [](const PlanOutcome& o) { return rows_array(o.result.unsimplified_path, o.dimension); },
                             "The planner's path before simplification.")
      .def_property_readonly("certified", [](const PlanOutcome& o) { return o.result.certified; }, "The path passed the certified re-check.")
      .def_property_readonly("goal_distance", [](const PlanOutcome& o) { return o.result.goal_distance; },
                             "From the path's last state to the goal (0 when exact).")
      .def_property_readonly("rejected_path", [](const PlanOutcome& o) { return rows_array(o.result.rejected_path, o.dimension); },
                             "The planner's path when it failed the certified re-check.")
      .def_property_readonly("graph_states", [](const PlanOutcome& o) { return o.result.graph_states; }, "Vertices of the planner's graph.")
      .def_property_readonly("graph_edges", [](const PlanOutcome& o) { return o.result.graph_edges; }, "Edges of the planner's graph.")
      .def_property_readonly("state_checks", [](const PlanOutcome& o) { return o.result.state_checks; }, "State validity checks made.")
      .def_property_readonly("motion_checks", [](const PlanOutcome& o) { return o.result.motion_checks; }, "Motions checked.")
      .def_property_readonly("motion_states", [](const PlanOutcome& o) { return o.result.motion_states; }, "States those checks examined.")
      .def_property_readonly("seeded", [](const PlanOutcome& o) { return o.result.seeded; },
                             "The request's seed took effect as OMPL's first seed (see plan()).")
      .def_property_readonly("seed", [](const PlanOutcome& o) { return o.result.seed; }, "The seed OMPL reports.")
      .def_property_readonly(
          "graph",
          [](const PlanOutcome& o) {
            const std::size_t d = o.dimension;
            py::array_t<double> a({static_cast<py::ssize_t>(o.result.graph.size()), py::ssize_t{2}, static_cast<py::ssize_t>(d)});
            double* out = a.mutable_data();
            for (std::size_t i = 0; i < o.result.graph.size(); ++i) {
              for (std::size_t j = 0; j < d; ++j) {
                out[(2 * i) * d + j] = o.result.graph[i].first[j];
                out[(2 * i + 1) * d + j] = o.result.graph[i].second[j];
              }
            }
            return a;
          },
          "The planner's graph when asked for (keep_graph): an E x 2 x d array of edges.")
      .def("__repr__", [](const PlanOutcome& o) {
        std::ostringstream s;
        s.precision(17);
        s << "PlanResult(" << pl::to_string(o.result.status) << ", " << o.result.planner << ", " << o.result.path.size()
          << " states, length=" << o.result.length << ")";
        return s.str();
      });

  m.def("planner_names", &pl::planner_names, "The planners plan() knows: OMPL 1.5.2's geometric planners and RTP.");
  m.def("plan", &run_plan, "problem"_a, "request"_a, "Plans problem with request (GIL released).");
  m.def(
      "plan",
      [](const pl::Problem& problem, std::string planner, double time, std::optional<std::uint64_t> seed, bool simplify,
         MotionCheck motion, double resolution, bool keep_graph, std::map<std::string, std::string> parameters) {
        return run_plan(problem, request_of(std::move(planner), time, seed, simplify, motion, resolution, keep_graph, std::move(parameters)));
      },
      "problem"_a, "planner"_a = "RRTConnect", "time"_a = 1.0, "seed"_a = py::none(), py::kw_only(), "simplify"_a = false,
      "motion"_a = MotionCheck::certified, "resolution"_a = 0.01, "keep_graph"_a = false,
      "parameters"_a = std::map<std::string, std::string>{}, "Plans problem with the request given as keywords.");
  m.def(
      "plan",
      [](const Scene& scene, const py::object& robot, std::string planner, double time, std::optional<std::uint64_t> seed,
         const py::object& start, const py::object& goal, const py::object& base, bool simplify, MotionCheck motion,
         double resolution, bool keep_graph, std::map<std::string, std::string> parameters) {
        const pl::Problem problem = problem_for(scene, robot, start, goal, base);
        return run_plan(problem, request_of(std::move(planner), time, seed, simplify, motion, resolution, keep_graph, std::move(parameters)));
      },
      "scene"_a, "robot"_a = py::none(), "planner"_a = "RRTConnect", "time"_a = 1.0, "seed"_a = py::none(), py::kw_only(),
      "start"_a = py::none(), "goal"_a = py::none(), "base"_a = py::none(), "simplify"_a = false,
      "motion"_a = MotionCheck::certified, "resolution"_a = 0.01, "keep_graph"_a = false,
      "parameters"_a = std::map<std::string, std::string>{},
      "Plans in a scene: robot is a Robot, Polygon or CollisionRobot (None: the scene's robot, else its chain, else a "
      "point); start and goal default to the scene's (a rigid robot's poses are (x, y, yaw radians); a chain's are "
      "joint angles in radians, base its fixed base). The seed is set before planning: OMPL takes a first seed only "
      "once per process (seeded says whether this was it), but later seeds still reset its seed generator, so the "
      "same seed gives the same path (single-threaded planners).");
  m.def("quiet_ompl", &pl::quiet_ompl, "quiet"_a = true,
        "Turns OMPL's console messages (Debug and Info on stderr) off, or back on. The module starts quiet.");
  m.def("seed_ompl", &pl::seed_ompl, "seed"_a,
        "Sets the seed of OMPL's random generators; True when it took effect as the first seed of the process.");
}

void bind_benchmark(py::module_& m) {
  py::class_<pl::BenchmarkRequest> request(m, "BenchmarkRequest", "What to benchmark.");
  request.def(py::init([](std::string name, std::string problem, std::vector<std::string> planners, unsigned runs, double time,
                          double memory, std::uint32_t seed, bool simplify, MotionCheck motion, double resolution,
                          unsigned shard, unsigned shards, std::map<std::string, std::string> parameters,
                          std::optional<double> shortest_length) {
                pl::BenchmarkRequest r;
                r.name = std::move(name);
                r.problem = std::move(problem);
                r.planners = std::move(planners);
                r.runs = runs;
                r.time = time;
                r.memory = memory;
                r.seed = seed;
                r.simplify = simplify;
                r.motion = motion;
                r.resolution = resolution;
                r.shard = shard;
                r.shards = shards;
                r.parameters = std::move(parameters);
                r.shortest_length = shortest_length;
                return r;
              }),
              "name"_a = "cspace", "problem"_a = "", "planners"_a = std::vector<std::string>{}, "runs"_a = 20u,
              "time"_a = 60.0, "memory"_a = 4096.0, "seed"_a = 1u, "simplify"_a = false, "motion"_a = MotionCheck::certified,
              "resolution"_a = 0.01, "shard"_a = 1u, "shards"_a = 1u, "parameters"_a = std::map<std::string, std::string>{},
              "shortest_length"_a = py::none());
  def_field(request, "name", &pl::BenchmarkRequest::name, "The experiment's name.");
  def_field(request, "problem", &pl::BenchmarkRequest::problem, "What is planned, as the caller describes it (merges match on it).");
  def_field(request, "planners", &pl::BenchmarkRequest::planners, "Names of planner_names(), each at most once.");
  def_field(request, "runs", &pl::BenchmarkRequest::runs, "Runs per planner, at least 1.");
  def_field(request, "time", &pl::BenchmarkRequest::time, "Seconds per run.");
  def_field(request, "memory", &pl::BenchmarkRequest::memory, "MB a run may add to the process.");
  def_field(request, "seed", &pl::BenchmarkRequest::seed, "Run i of every planner is seeded seed + i (>= 1, 32 bits).");
  def_field(request, "simplify", &pl::BenchmarkRequest::simplify, "Simplify each solved run's path.");
  def_field(request, "motion", &pl::BenchmarkRequest::motion, "How motions are checked.");
  def_field(request, "resolution", &pl::BenchmarkRequest::resolution, "The discrete check's step.");
  def_field(request, "shard", &pl::BenchmarkRequest::shard, "Run only shard `shard` of `shards` (1-based).");
  def_field(request, "shards", &pl::BenchmarkRequest::shards, "Number of shards.");
  def_field(request, "parameters", &pl::BenchmarkRequest::parameters, "Experiment parameters for the log ('name TYPE' -> value).");
  def_field(request, "shortest_length", &pl::BenchmarkRequest::shortest_length, "The exact shortest length, when known.");

  py::class_<pl::BenchmarkRun> run(m, "BenchmarkRun", "One run: OMPL's run properties plus cspace's, and the final path.");
  def_value(run, "planner", &pl::BenchmarkRun::planner, "The planner's name as requested.");
  def_value(run, "run", &pl::BenchmarkRun::run, "0-based index among the planner's runs.");
  def_value(run, "seed", &pl::BenchmarkRun::seed, "The run's seed.");
  def_value(run, "properties", &pl::BenchmarkRun::properties, "Run properties ('time REAL', 'status ENUM', ...) as text.");
  def_value(run, "progress", &pl::BenchmarkRun::progress, "OMPL's progress samples, if any.");
  run.def_property_readonly("path", [](const pl::BenchmarkRun& r) { return rows_array(r.path, width_of(r.path, 0)); },
                            "The final path, an N x d float array (empty when none).");

  py::class_<pl::BenchmarkPlanner> planner(m, "BenchmarkPlanner", "One planner's settings as OMPL records them.");
  def_value(planner, "name", &pl::BenchmarkPlanner::name, "As requested, e.g. 'RRT'.");
  def_value(planner, "ompl_name", &pl::BenchmarkPlanner::ompl_name, "As in the log, e.g. 'geometric_RRT'.");
  def_value(planner, "common", &pl::BenchmarkPlanner::common, "The planner's and space information's parameters.");
  def_value(planner, "setup_info", &pl::BenchmarkPlanner::setup_info, "SimpleSetup::print and the planner's properties.");
  def_value(planner, "progress_names", &pl::BenchmarkPlanner::progress_names, "The planner's progress properties.");

  py::class_<pl::BenchmarkData> data(m, "BenchmarkData", "A benchmark's record, run by run.");
  def_value(data, "request", &pl::BenchmarkData::request, "The request.");
  def_value(data, "host", &pl::BenchmarkData::host, "Host name(s).");
  def_value(data, "cpu_info", &pl::BenchmarkData::cpu_info, "CPU description.");
  def_value(data, "start_time_us", &pl::BenchmarkData::start_time_us, "Start, microseconds since the Unix epoch.");
  def_value(data, "total_seconds", &pl::BenchmarkData::total_seconds, "Total time.");
  def_value(data, "planners", &pl::BenchmarkData::planners, "In the request's order.");
  def_value(data, "runs", &pl::BenchmarkData::runs, "By planner (request order), then run.");

  py::class_<pl::BenchmarkProgress> progress(m, "BenchmarkProgress", "Where a benchmark is, for a progress line.");
  def_value(progress, "planner", &pl::BenchmarkProgress::planner, "The planner.");
  def_value(progress, "run", &pl::BenchmarkProgress::run, "0-based run about to start (or just finished, when done).");
  def_value(progress, "planner_runs_done", &pl::BenchmarkProgress::planner_runs_done, "Of this planner in this shard.");
  def_value(progress, "planner_runs", &pl::BenchmarkProgress::planner_runs, "Of this planner in this shard.");
  def_value(progress, "planner_solved", &pl::BenchmarkProgress::planner_solved, "Runs of this planner with an exact solution.");
  def_value(progress, "runs_done", &pl::BenchmarkProgress::runs_done, "All runs of this shard done.");
  def_value(progress, "runs_total", &pl::BenchmarkProgress::runs_total, "All runs of this shard.");
  def_value(progress, "elapsed", &pl::BenchmarkProgress::elapsed, "Seconds since the benchmark started.");
  def_value(progress, "left", &pl::BenchmarkProgress::left, "Estimated seconds left.");
  def_value(progress, "done", &pl::BenchmarkProgress::done, "After the run (else before it).");

  m.def("in_shard", &pl::in_shard, "planner_index"_a, "run"_a, "request"_a,
        "Whether run `run` of the planner at planner_index belongs to the request's shard (round-robin).");
  m.def("check_request", &pl::check_request, "request"_a, "Checks a request without running it (InvalidArgument).");
  m.def(
      "run_benchmark",
      [](const pl::Problem& problem, const pl::BenchmarkRequest& req, const std::optional<py::function>& on_progress) {
        // The callback is called from the benchmark's C++ code with the GIL released: take it back
        // for the call only. The std::function holds a pointer, so copying it needs no GIL.
        const py::function* callback = on_progress ? &*on_progress : nullptr;
        std::function<void(const pl::BenchmarkProgress&)> report;
        if (callback) {
          report = [callback](const pl::BenchmarkProgress& p) {
            py::gil_scoped_acquire locked;
            (*callback)(p);
          };
        }
        py::gil_scoped_release unlocked;
        return pl::run_benchmark(problem, req, report);
      },
      "problem"_a, "request"_a, "progress"_a = py::none(),
      "Runs the benchmark (GIL released): each run on a fresh OMPL setup seeded seed + run. progress(BenchmarkProgress) "
      "is called before and after each run.");
  m.def("merge_benchmarks", &pl::merge_benchmarks, "shards"_a, release(),
        "Joins shards of one experiment into the record one run of all shards would have made (InvalidArgument when they differ).");
  m.def("ompl_log", &pl::ompl_log, "data"_a, release(),
        "The benchmark log in OMPL 1.5.2's format (ompl_benchmark_statistics reads it).");
  m.def("status_name", &pl::status_name, "ompl_status"_a, "The name of a status ENUM value of the log ('exact', 'timeout', ...).");
}

}  // namespace

void bind_planning(py::module_& m) {
  bind_problem(m);
  bind_plan(m);
  bind_benchmark(m);
  pl::quiet_ompl(true);  // as the apps do unless --verbose
}

}  // namespace cspace::python
