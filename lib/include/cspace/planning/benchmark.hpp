// SPDX-License-Identifier: MIT
// Planner benchmarks through OMPL's ompl::tools::Benchmark: every run seeded on its own (run i
// of every planner with seed K + i), its path and collision-check counts kept, shards of a
// campaign run apart and merged, and the log written by OMPL's own writer, so Debian's
// ompl_benchmark_statistics and Planner Arena read it. No OMPL type appears here.
#pragma once

#include <cspace/planning/plan.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cspace::planning {

/// What to benchmark.
struct BenchmarkRequest {
  std::string name = "cspace";          ///< the experiment's name (OMPL's `Experiment` line)
  /// What is planned (scene, robot, start and goal), as the caller describes it: not in the log,
  /// but merge_benchmarks() joins only shards whose descriptions are equal.
  std::string problem;
  std::vector<std::string> planners;    ///< names of planner_names(), each at most once
  unsigned runs = 20;                   ///< runs per planner, at least 1
  double time = 60.0;                   ///< seconds per run, in (0, 1e6]
  double memory = 4096.0;               ///< MB a run may add to the process, in (0, 1e9]
  /// Run i (0-based) of every planner seeds OMPL's random generators with seed + i, so a run's
  /// sampling does not depend on which runs came before it (or which shard it ran in).
  /// seed + runs - 1 must fit in 32 bits; seed ≥ 1.
  std::uint32_t seed = 1;
  bool simplify = false;                ///< OMPL's path simplification after each solved run
  MotionCheck motion = MotionCheck::certified;
  double resolution = 0.01;             ///< the discrete check's step, fraction of the space's extent
  unsigned shard = 1, shards = 1;       ///< run only the runs of shard `shard` of `shards` (1-based)
  /// Experiment parameters for the log ("name TYPE" → value, e.g. "links INTEGER" → "20").
  std::map<std::string, std::string> parameters;
  /// The exact shortest length, when known (a point robot): each solved run then records its
  /// "optimality ratio REAL", the final path's length over this.
  std::optional<double> shortest_length;
};

/// One run. `properties` are OMPL's run properties as its Benchmark records them ("time REAL",
/// "status ENUM", "graph states INTEGER", "solution length REAL", …), plus cspace's: "seed
/// INTEGER", "state checks INTEGER", "motion checks INTEGER", "motion states INTEGER",
/// "collision checks INTEGER" (collision queries while planning: state checks plus the states
/// discrete motion checks examined, or the distance queries certified ones made), "certified motion checks INTEGER" (motions checked with the
/// certified check while planning), "certified BOOLEAN" (the final path passed the certified
/// re-check) and, with BenchmarkRequest::shortest_length, "optimality ratio REAL".
struct BenchmarkRun {
  std::string planner;   ///< the planner's name as requested (e.g. "RRT")
  unsigned run = 0;      ///< 0-based index of the run among the planner's runs
  std::uint32_t seed = 0;
  std::map<std::string, std::string> properties;
  std::vector<std::map<std::string, std::string>> progress;  ///< OMPL's progress samples, if any
  std::vector<State> path;  ///< the final path (simplified with BenchmarkRequest::simplify), empty when none
};

/// One planner's settings as OMPL records them.
struct BenchmarkPlanner {
  std::string name;                           ///< as requested, e.g. "RRT"
  std::string ompl_name;                      ///< as in the log, e.g. "geometric_RRT"
  std::map<std::string, std::string> common;  ///< the planner's and space information's parameters
  std::string setup_info;                     ///< SimpleSetup::print and the planner's properties
  /// The planner's progress properties with "time REAL", sorted, as OMPL's Benchmark lists them.
  std::vector<std::string> progress_names;
};

/// A benchmark's record: what OMPL's CompleteExperiment holds, run by run.
struct BenchmarkData {
  BenchmarkRequest request;
  std::string host, cpu_info;
  std::int64_t start_time_us = 0;  ///< start, microseconds since the Unix epoch
  double total_seconds = 0.0;
  std::vector<BenchmarkPlanner> planners;  ///< in the request's order
  std::vector<BenchmarkRun> runs;          ///< by planner (request order), then run
};

/// Where a benchmark is, for a progress line.
struct BenchmarkProgress {
  std::string planner;
  unsigned run = 0;        ///< 0-based run about to start (or just finished, when `done`)
  unsigned planner_runs_done = 0, planner_runs = 0;  ///< of this planner in this shard
  unsigned planner_solved = 0;  ///< runs of this planner so far with an exact solution
  unsigned runs_done = 0, runs_total = 0;  ///< all runs of this shard
  double elapsed = 0.0;    ///< seconds since the benchmark started
  double left = 0.0;       ///< estimated seconds left (elapsed per run so far, times runs left; capped by the limit)
  bool done = false;
};

/// Whether run `run` of the planner at `planner_index` belongs to shard `shard` of `shards`:
/// runs are dealt round-robin over the shards in (planner, run) order. InvalidArgument unless
/// 1 <= shard <= shards.
CSPACE_PLANNING_EXPORT bool in_shard(std::size_t planner_index, unsigned run, const BenchmarkRequest& request);

/// Checks a request without running it: InvalidArgument for an unknown or repeated planner, 0
/// runs, a time or memory that is not positive (or beyond 1e6 s, 1e9 MB), seeds beyond 32 bits,
/// a shard like 3/2 or 0/2, more than 10^6 shards.
CSPACE_PLANNING_EXPORT void check_request(const BenchmarkRequest& request);

/// Runs the benchmark: each run its own ompl::tools::Benchmark of one run, on a fresh state
/// space, SimpleSetup and planner made after OMPL's seed generator is set to seed + run.
/// `progress` (optional) is called before and after each run. InvalidArgument as check_request.
CSPACE_PLANNING_EXPORT BenchmarkData run_benchmark(const Problem& problem, const BenchmarkRequest& request,
                                                   const std::function<void(const BenchmarkProgress&)>& progress = {});

/// Joins shards of one experiment into the record a single run of all shards would have made:
/// the runs in (planner, run) order; start the earliest; total seconds the sum; hosts joined.
/// InvalidArgument when the shards' experiments differ (name, problem, planners, runs, time,
/// memory, seed, simplification, motion check, parameters, shard count), a shard is given twice,
/// one is missing, or a record does not hold together (a request check_request refuses, planner
/// records that are not the request's planners, a run of an unknown planner, beyond the run
/// count, outside its shard, with a seed other than seed + run, or twice).
CSPACE_PLANNING_EXPORT BenchmarkData merge_benchmarks(const std::vector<BenchmarkData>& shards);

/// The benchmark log, written by ompl::tools::Benchmark::saveResultsToStream itself (so it is
/// exactly OMPL 1.5.2's format: `ompl_benchmark_statistics LOG -d DB` reads it).
CSPACE_PLANNING_EXPORT std::string ompl_log(const BenchmarkData& data);

/// The name of a status ENUM value of the log: "exact", "approximate", "timeout", "crash",
/// "abort", "invalid start", "invalid goal", "unrecognized goal type" or "unknown".
CSPACE_PLANNING_EXPORT std::string status_name(int ompl_status);

}  // namespace cspace::planning
