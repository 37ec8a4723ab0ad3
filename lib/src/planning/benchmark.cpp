// SPDX-License-Identifier: MIT
// Planner benchmarks: one ompl::tools::Benchmark of one run per (planner, run), each on fresh
// OMPL objects made after the seed generator is set to the run's seed, joined into one record
// that OMPL's own writer turns into the log.
#include <cspace/error.hpp>
#include <cspace/planning/benchmark.hpp>
#include <cspace/planning/ompl.hpp>

#include "planning/problem_impl.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>

namespace cspace::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace {

// The planner a Benchmark runs: the requested planner inside, so that the collision-check
// counts can be read the moment solve() returns (OMPL's Benchmark
// checks and simplifies the path before its post-run event, which would count those checks too).
class Recorded : public ob::Planner {
 public:
  explicit Recorded(ob::PlannerPtr inner) : ob::Planner(inner->getSpaceInformation(), inner->getName()), inner_(std::move(inner)) {
    specs_ = inner_->getSpecs();
    params_.include(inner_->params());
    for (const auto& [name, f] : inner_->getPlannerProgressProperties()) addPlannerProgressProperty(name, f);
  }
  void setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) override {
    ob::Planner::setProblemDefinition(pdef);
    inner_->setProblemDefinition(pdef);
  }
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    // Counted from here: SimpleSetup::print, which OMPL's Benchmark calls first, samples states
    // through the validity checker to estimate the share of valid ones.
    const auto* validity = static_cast<const ValidityChecker*>(si_->getStateValidityChecker().get());
    const auto* motions = static_cast<const MotionValidator*>(si_->getMotionValidator().get());
    const std::size_t s0 = validity->checks(), m0 = motions->motions(), ms0 = motions->states();
    const ob::PlannerStatus status = inner_->solve(ptc);
    state_checks = validity->checks() - s0;
    motion_checks = motions->motions() - m0;
    motion_states = motions->states() - ms0;
    return status;
  }
  void clear() override {
    ob::Planner::clear();
    inner_->clear();
  }
  void setup() override {
    ob::Planner::setup();
    if (!inner_->isSetup()) inner_->setup();
    setName(inner_->getName());  // some planners name themselves in setup (BITstar: kBITstar)
  }
  void getPlannerData(ob::PlannerData& data) const override { inner_->getPlannerData(data); }
  void printProperties(std::ostream& out) const override { inner_->printProperties(out); }
  void printSettings(std::ostream& out) const override { inner_->printSettings(out); }

  std::size_t state_checks = 0, motion_checks = 0, motion_states = 0;

 private:
  ob::PlannerPtr inner_;
};

// A Benchmark whose record can be read and written: the per-run records are joined into one,
// and OMPL's own saveResultsToStream writes it.
class Record : public ot::Benchmark {
 public:
  explicit Record(og::SimpleSetup& setup, const std::string& name) : ot::Benchmark(setup, name) {}
  ot::Benchmark::CompleteExperiment& experiment() { return exp_; }
};

std::string shortest(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// OMPL prints a warning when the seed generator is reset after its first use; resetting it
// is the point here (verified on OMPL 1.5.2: the generators made after setSeed(s) are those a
// fresh process seeded with s makes).
void reset_seed_generator(std::uint32_t seed) {
  const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
  ompl::msg::setLogLevel(level);
}

struct OneRun {
  BenchmarkRun run;
  BenchmarkPlanner planner;
  std::string host, cpu_info;
};

OneRun run_once(const Problem& problem, const BenchmarkRequest& request, const std::string& name, unsigned index) {
  OneRun out;
  out.run.planner = name;
  out.run.run = index;
  out.run.seed = request.seed + index;
  reset_seed_generator(out.run.seed);
  const ob::StateSpacePtr space = state_space(problem);
  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr si = setup.getSpaceInformation();
  use_cspace_checks(si, problem, request.motion, request.resolution);
  ob::ScopedState<> start(space), goal(space);
  from_state(problem, problem.start(), start.get());
  from_state(problem, problem.goal(), goal.get());
  setup.setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<Recorded>(make_planner(name, si));
  setup.setPlanner(planner);
  Record bench(setup, request.name);
  for (const auto& [key, value] : request.parameters) {
    const std::size_t space_at = key.rfind(' ');
    bench.addExperimentParameter(key.substr(0, space_at), key.substr(space_at + 1), value);
  }
  bench.addPlanner(planner);
  bench.setPostRunEvent([&](const ob::PlannerPtr&, ot::Benchmark::RunProperties& run) {
    run["seed INTEGER"] = std::to_string(out.run.seed);
    run["state checks INTEGER"] = std::to_string(planner->state_checks);
    run["motion checks INTEGER"] = std::to_string(planner->motion_checks);
    run["motion states INTEGER"] = std::to_string(planner->motion_states);
    run["collision checks INTEGER"] = std::to_string(planner->state_checks + planner->motion_states);
    run["certified motion checks INTEGER"] = std::to_string(request.motion == MotionCheck::certified ? planner->motion_checks : 0);
    if (!setup.haveSolutionPath()) return;
    const og::PathGeometric& path = setup.getSolutionPath();
    for (std::size_t i = 0; i < path.getStateCount(); ++i) out.run.path.push_back(to_state(problem, path.getState(i)));
    bool certified = true;
    for (std::size_t i = 1; i < out.run.path.size() && certified; ++i) {
      certified = problem.motion_valid(out.run.path[i - 1], out.run.path[i], MotionCheck::certified, 0.01).valid;
    }
    run["certified BOOLEAN"] = certified ? "1" : "0";
    if (request.shortest_length && setup.haveExactSolutionPath() && *request.shortest_length > 0) {
      double length = 0;
      for (std::size_t i = 1; i < out.run.path.size(); ++i) length += problem.distance(out.run.path[i - 1], out.run.path[i]);
      run["optimality ratio REAL"] = shortest(length / *request.shortest_length);
    }
  });
  // One run; no progress bar and no console file (OMPL's defaults write both).
  ot::Benchmark::Request req(request.time, request.memory, 1, 0.1, false, false, request.simplify);
  bench.benchmark(req);
  const ot::Benchmark::CompleteExperiment& exp = bench.experiment();
  if (exp.planners.size() != 1 || exp.planners[0].runs.size() != 1) {
    throw InternalError("OMPL's Benchmark recorded no run of " + name + " (run " + std::to_string(index) + ")");
  }
  const ot::Benchmark::PlannerExperiment& pe = exp.planners[0];
  out.run.properties = pe.runs[0];
  if (!pe.runsProgressData.empty()) out.run.progress = pe.runsProgressData[0];
  out.planner.progress_names = pe.progressPropertyNames;
  out.planner.name = name;
  out.planner.ompl_name = pe.name;
  out.planner.common = pe.common;
  out.planner.setup_info = exp.setupInfo;
  out.host = exp.host;
  out.cpu_info = exp.cpuInfo;
  return out;
}

bool exact_solution(const BenchmarkRun& r) {
  const auto it = r.properties.find("status ENUM");
  return it != r.properties.end() && it->second == std::to_string(static_cast<int>(ob::PlannerStatus::EXACT_SOLUTION));
}

// Everything that makes two records the same experiment.
std::string signature(const BenchmarkRequest& r) {
  std::ostringstream s;
  s << r.name << '|' << r.problem << '|';
  for (const std::string& p : r.planners) s << p << ',';
  s << '|' << r.runs << '|' << shortest(r.time) << '|' << shortest(r.memory) << '|' << r.seed << '|' << r.simplify << '|'
    << (r.motion == MotionCheck::certified ? "certified" : "discrete") << '|' << shortest(r.resolution) << '|' << r.shards << '|';
  for (const auto& [k, v] : r.parameters) s << k << '=' << v << ';';
  s << '|' << (r.shortest_length ? shortest(*r.shortest_length) : "-");
  return s.str();
}

}  // namespace

bool in_shard(std::size_t planner_index, unsigned run, const BenchmarkRequest& request) {
  if (request.shards == 0 || request.shard == 0 || request.shard > request.shards) {
    throw InvalidArgument("shard " + std::to_string(request.shard) + " of " + std::to_string(request.shards) + ": need 1 <= shard <= shards");
  }
  const std::uint64_t g = static_cast<std::uint64_t>(planner_index) * request.runs + run;
  return g % request.shards == request.shard - 1;
}

void check_request(const BenchmarkRequest& r) {
  if (r.planners.empty()) throw InvalidArgument("no planners to benchmark");
  const std::vector<std::string> known = planner_names();
  std::set<std::string> seen;
  for (const std::string& p : r.planners) {
    if (std::find(known.begin(), known.end(), p) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InvalidArgument("unknown planner '" + p + "'; known planners: " + list);
    }
    if (!seen.insert(p).second) throw InvalidArgument("planner " + p + " is named twice");
  }
  if (r.runs < 1) throw InvalidArgument("the number of runs must be at least 1");
  if (!(r.time > 0 && r.time <= 1e6)) throw InvalidArgument("the time per run must be a number of seconds in (0, 1e6]");
  // (OMPL turns MB into bytes in a size_t: beyond about 1.7e13 MB it wraps and stops runs at once.)
  if (!(r.memory > 0 && r.memory <= 1e9)) throw InvalidArgument("the memory per run must be a number of MB in (0, 1e9]");
  if (r.seed < 1) throw InvalidArgument("the seed must be at least 1");
  if (static_cast<std::uint64_t>(r.seed) + r.runs - 1 > 4294967295ULL) {
    throw InvalidArgument("seeds " + std::to_string(r.seed) + " to " + std::to_string(static_cast<std::uint64_t>(r.seed) + r.runs - 1) +
                          " go beyond 4294967295 (OMPL's seeds are 32-bit)");
  }
  if (r.shards > 1000000) throw InvalidArgument("at most 1000000 shards");
  if (r.shards < 1 || r.shard < 1 || r.shard > r.shards) {
    throw InvalidArgument("shard " + std::to_string(r.shard) + "/" + std::to_string(r.shards) + " does not exist: K/M needs 1 <= K <= M");
  }
  if (!(r.resolution > 0 && r.resolution <= 1)) throw InvalidArgument("the motion resolution is a fraction of the space's extent, in (0, 1]");
  for (const auto& [key, value] : r.parameters) {
    const std::size_t space_at = key.rfind(' ');
    if (space_at == std::string::npos || space_at == 0) throw InvalidArgument("experiment parameter '" + key + "' needs a name and a type");
  }
}

BenchmarkData run_benchmark(const Problem& problem, const BenchmarkRequest& request,
                            const std::function<void(const BenchmarkProgress&)>& progress) {
  check_request(request);
  BenchmarkData data;
  data.request = request;
  const auto t0 = std::chrono::steady_clock::now();
  data.start_time_us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  unsigned total = 0;
  for (std::size_t p = 0; p < request.planners.size(); ++p) {
    for (unsigned i = 0; i < request.runs; ++i) total += in_shard(p, i, request);
  }
  BenchmarkProgress at;
  at.runs_total = total;
  for (std::size_t p = 0; p < request.planners.size(); ++p) {
    const std::string& name = request.planners[p];
    at.planner = name;
    at.planner_runs = at.planner_runs_done = at.planner_solved = 0;
    for (unsigned i = 0; i < request.runs; ++i) at.planner_runs += in_shard(p, i, request);
    std::optional<BenchmarkPlanner> settings;
    for (unsigned i = 0; i < request.runs; ++i) {
      if (!in_shard(p, i, request)) continue;
      at.run = i;
      at.done = false;
      at.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const unsigned left_runs = at.runs_total - at.runs_done;
      at.left = at.runs_done ? std::min(at.elapsed / at.runs_done * left_runs, left_runs * request.time * 1.25) : left_runs * request.time;
      if (progress) progress(at);
      OneRun one = run_once(problem, request, name, i);
      if (!settings) settings = one.planner;
      if (data.host.empty()) {
        data.host = one.host;
        data.cpu_info = one.cpu_info;
      }
      at.planner_solved += exact_solution(one.run);
      ++at.planner_runs_done;
      ++at.runs_done;
      data.runs.push_back(std::move(one.run));
      at.done = true;
      at.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      at.left = at.elapsed / at.runs_done * (at.runs_total - at.runs_done);
      if (progress) progress(at);
    }
    if (settings) {
      data.planners.push_back(*settings);
    } else {
      // No run of this planner in this shard: its settings still go in the record (a planner of
      // the experiment), from a planner that is made and never run.
      reset_seed_generator(request.seed);
      const ob::StateSpacePtr space = state_space(problem);
      og::SimpleSetup setup(space);
      use_cspace_checks(setup.getSpaceInformation(), problem, request.motion, request.resolution);
      const ob::PlannerPtr planner = make_planner(name, setup.getSpaceInformation());
      ob::ScopedState<> start(space), goal(space);
      from_state(problem, problem.start(), start.get());
      from_state(problem, problem.goal(), goal.get());
      setup.setStartAndGoalStates(start, goal);
      setup.setPlanner(planner);
      setup.setup();  // planners set some parameters (RRT's range) in setup
      BenchmarkPlanner b;
      b.name = name;
      b.ompl_name = "geometric_" + planner->getName();
      planner->params().getParams(b.common);
      setup.getSpaceInformation()->params().getParams(b.common);
      // As OMPL's Benchmark names them: "time REAL" for every planner, and its own.
      b.progress_names.push_back("time REAL");
      for (const auto& [key, f] : planner->getPlannerProgressProperties()) b.progress_names.push_back(key);
      std::sort(b.progress_names.begin(), b.progress_names.end());
      data.planners.push_back(b);
    }
  }
  data.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return data;
}

namespace {

// A record that holds together: its request is valid, its planner records are the request's
// planners, and each run is one of its shard's runs with its seed.
void check_record(const BenchmarkData& d) {
  const BenchmarkRequest& q = d.request;
  check_request(q);
  const std::string shard = "shard " + std::to_string(q.shard) + "/" + std::to_string(q.shards);
  if (d.planners.size() != q.planners.size()) throw InvalidArgument(shard + ": planner records do not match the planners requested");
  for (std::size_t p = 0; p < q.planners.size(); ++p) {
    if (d.planners[p].name != q.planners[p]) throw InvalidArgument(shard + ": planner record " + d.planners[p].name + " is not " + q.planners[p]);
  }
  std::set<std::pair<std::string, unsigned>> seen;
  for (const BenchmarkRun& r : d.runs) {
    const auto at = std::find(q.planners.begin(), q.planners.end(), r.planner);
    if (at == q.planners.end()) throw InvalidArgument(shard + ": a run of " + r.planner + ", not a planner of the experiment");
    const std::string which = shard + ": run " + std::to_string(r.run) + " of " + r.planner;
    if (r.run >= q.runs) throw InvalidArgument(which + " is beyond the experiment's " + std::to_string(q.runs) + " runs");
    if (!in_shard(static_cast<std::size_t>(at - q.planners.begin()), r.run, q)) throw InvalidArgument(which + " is not this shard's");
    if (r.seed != q.seed + r.run) throw InvalidArgument(which + " has seed " + std::to_string(r.seed) + ", not " + std::to_string(q.seed + r.run));
    const auto seed = r.properties.find("seed INTEGER");
    if (seed == r.properties.end() || seed->second != std::to_string(r.seed)) throw InvalidArgument(which + ": its log properties disagree on the seed");
    if (!seen.insert({r.planner, r.run}).second) throw InvalidArgument(which + " is there twice");
  }
}

}  // namespace

BenchmarkData merge_benchmarks(const std::vector<BenchmarkData>& shards) {
  if (shards.empty()) throw InvalidArgument("no benchmark outputs to merge");
  for (const BenchmarkData& d : shards) check_record(d);
  const BenchmarkRequest& first = shards.front().request;
  const std::string sig = signature(first);
  std::vector<bool> have(first.shards, false);
  for (const BenchmarkData& d : shards) {
    if (signature(d.request) != sig) {
      throw InvalidArgument("the outputs are of different experiments (shard " + std::to_string(d.request.shard) + "/" +
                            std::to_string(d.request.shards) + " of '" + d.request.name + "' differs from shard " +
                            std::to_string(first.shard) + "/" + std::to_string(first.shards) + " of '" + first.name +
                            "' in its problem, planners, runs, limits, seed, motion check, simplification or parameters)");
    }
    if (d.request.shard < 1 || d.request.shard > first.shards) throw InvalidArgument("a shard number is out of range");
    if (have[d.request.shard - 1]) throw InvalidArgument("shard " + std::to_string(d.request.shard) + "/" + std::to_string(first.shards) + " is given twice");
    have[d.request.shard - 1] = true;
  }
  for (unsigned k = 0; k < first.shards; ++k) {
    if (!have[k]) throw InvalidArgument("shard " + std::to_string(k + 1) + "/" + std::to_string(first.shards) + " is missing");
  }
  BenchmarkData out;
  out.request = first;
  out.request.shard = out.request.shards = 1;
  out.start_time_us = shards.front().start_time_us;
  std::set<std::string> hosts;
  for (const BenchmarkData& d : shards) {
    out.start_time_us = std::min(out.start_time_us, d.start_time_us);
    out.total_seconds += d.total_seconds;
    if (!d.host.empty() && hosts.insert(d.host).second) out.host += (out.host.empty() ? "" : ",") + d.host;
    if (out.cpu_info.empty()) out.cpu_info = d.cpu_info;
    for (const BenchmarkRun& r : d.runs) out.runs.push_back(r);
  }
  // Planner settings: from a shard that ran the planner (the settings are the same in all).
  for (std::size_t p = 0; p < first.planners.size(); ++p) {
    // (check_record: every shard has a record of every planner.)
    const BenchmarkPlanner* best = &shards.front().planners[p];
    for (const BenchmarkData& d : shards) {
      if (best->setup_info.empty() && !d.planners[p].setup_info.empty()) best = &d.planners[p];
    }
    out.planners.push_back(*best);
  }
  auto index_of = [&](const std::string& name) {
    return std::find(first.planners.begin(), first.planners.end(), name) - first.planners.begin();
  };
  std::stable_sort(out.runs.begin(), out.runs.end(), [&](const BenchmarkRun& a, const BenchmarkRun& b) {
    const auto pa = index_of(a.planner), pb = index_of(b.planner);
    return pa != pb ? pa < pb : a.run < b.run;
  });
  for (std::size_t i = 1; i < out.runs.size(); ++i) {
    if (out.runs[i].planner == out.runs[i - 1].planner && out.runs[i].run == out.runs[i - 1].run) {
      throw InvalidArgument("run " + std::to_string(out.runs[i].run) + " of " + out.runs[i].planner + " is in two shards");
    }
  }
  if (out.runs.size() != first.planners.size() * static_cast<std::size_t>(first.runs)) {
    throw InvalidArgument("the shards hold " + std::to_string(out.runs.size()) + " runs; the experiment has " +
                          std::to_string(first.planners.size() * static_cast<std::size_t>(first.runs)));
  }
  return out;
}

std::string ompl_log(const BenchmarkData& data) {
  // Any SimpleSetup will do: the writer reads only the record.
  og::SimpleSetup dummy(std::make_shared<ob::RealVectorStateSpace>(1));
  Record record(dummy, data.request.name);
  ot::Benchmark::CompleteExperiment& exp = record.experiment();
  exp.name = data.request.name;
  exp.maxTime = data.request.time;
  exp.maxMem = data.request.memory;
  exp.runCount = data.request.runs;
  exp.startTime = ompl::time::point(std::chrono::microseconds(data.start_time_us));
  exp.totalDuration = data.total_seconds;
  exp.seed = data.request.seed;
  exp.host = data.host;
  exp.cpuInfo = data.cpu_info;
  exp.parameters = data.request.parameters;
  std::string setup_info;
  for (const BenchmarkPlanner& p : data.planners) setup_info += p.setup_info;
  exp.setupInfo = setup_info;
  for (const BenchmarkPlanner& p : data.planners) {
    ot::Benchmark::PlannerExperiment pe;
    pe.name = p.ompl_name;
    pe.common = p.common;
    for (const BenchmarkRun& r : data.runs) {
      if (r.planner == p.name) pe.runs.push_back(r.properties);
    }
    pe.progressPropertyNames = p.progress_names;  // OMPL's list: "time REAL" and the planner's, sorted
    // OMPL keeps progress data only for planners with progress properties beyond the time.
    const bool has_progress = std::any_of(pe.progressPropertyNames.begin(), pe.progressPropertyNames.end(),
                                          [](const std::string& n) { return n != "time REAL"; });
    if (has_progress) {
      for (const BenchmarkRun& r : data.runs) {
        if (r.planner != p.name) continue;
        for (const auto& sample : r.progress) {
          std::vector<std::string> keys;
          for (const auto& [key, value] : sample) keys.push_back(key);
          if (keys != pe.progressPropertyNames) {
            throw InvalidArgument("run " + std::to_string(r.run) + " of " + p.name + " has progress samples with other properties than the planner's");
          }
        }
        pe.runsProgressData.push_back(r.progress);
      }
    }
    exp.planners.push_back(std::move(pe));
  }
  std::ostringstream out;
  if (!record.saveResultsToStream(out)) throw InternalError("OMPL's Benchmark wrote no log");
  return out.str();
}

std::string status_name(int s) {
  switch (static_cast<ob::PlannerStatus::StatusType>(s)) {
    case ob::PlannerStatus::EXACT_SOLUTION: return "exact";
    case ob::PlannerStatus::APPROXIMATE_SOLUTION: return "approximate";
    case ob::PlannerStatus::TIMEOUT: return "timeout";
    case ob::PlannerStatus::CRASH: return "crash";
    case ob::PlannerStatus::ABORT: return "abort";
    case ob::PlannerStatus::INVALID_START: return "invalid start";
    case ob::PlannerStatus::INVALID_GOAL: return "invalid goal";
    case ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE: return "unrecognized goal type";
    default: return "unknown";
  }
}

}  // namespace cspace::planning
