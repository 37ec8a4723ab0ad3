// SPDX-License-Identifier: MIT
// cspace::planning benchmarks: per-run seeds make runs repeatable whatever ran before, shards
// partition the runs and merge back to the single run, the counts add up, bad requests and
// merges are refused; the chain's metric against link ends computed apart; the discrete motion
// check against OMPL's own DiscreteMotionValidator.
#include <cspace/cspace.hpp>
#include <cspace/planning/benchmark.hpp>
#include <cspace/planning/ompl.hpp>

#include "horn.hpp"

#include <gtest/gtest.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <functional>
#include <random>
#include <set>
#include <sstream>
#include <string>

namespace cspace::planning {
namespace {

Scene scene(const std::string& name) { return read_scene_file(std::string(CSPACE_DATA_DIR) + "/" + name); }

Problem env1_point() { return Problem::point(scene("env1.scene"), {1, 1}, {9, 9}); }

BenchmarkRequest small(unsigned runs = 3) {
  BenchmarkRequest r;
  r.name = "test";
  r.planners = {"RRTConnect", "KPIECE1", "RTP"};  // single-threaded: the seed decides everything but times
  r.runs = runs;
  r.time = 5;
  r.seed = 11;
  return r;
}

// A run's properties that the seed decides (not the clock).
std::map<std::string, std::string> decided(const BenchmarkRun& r) {
  std::map<std::string, std::string> out = r.properties;
  for (const char* measured : {"time REAL", "memory REAL", "simplification time REAL"}) out.erase(measured);
  return out;
}

TEST(Benchmark, EachRunIsRepeatableWhateverRanBeforeIt) {
  quiet_ompl();
  const Problem p = env1_point();
  const BenchmarkData a = run_benchmark(p, small(3));
  // The same runs, with others before them (a different planner list and more runs): each run i
  // still sees seed 11 + i.
  BenchmarkRequest other = small(3);
  other.planners = {"PRM", "RTP", "RRTConnect", "KPIECE1"};
  const BenchmarkData b = run_benchmark(p, other);
  ASSERT_EQ(a.runs.size(), 9u);
  ASSERT_EQ(b.runs.size(), 12u);
  for (const BenchmarkRun& ra : a.runs) {
    const auto it = std::find_if(b.runs.begin(), b.runs.end(), [&](const BenchmarkRun& rb) { return rb.planner == ra.planner && rb.run == ra.run; });
    ASSERT_NE(it, b.runs.end());
    EXPECT_EQ(ra.seed, 11 + ra.run);
    EXPECT_EQ(ra.properties.at("seed INTEGER"), std::to_string(11 + ra.run));
    EXPECT_EQ(decided(ra), decided(*it)) << ra.planner << " run " << ra.run;
    EXPECT_EQ(ra.path, it->path) << ra.planner << " run " << ra.run;
  }
  // Different seeds make different runs (else the seed would do nothing).
  std::set<std::string> graphs;
  for (const BenchmarkRun& r : a.runs) {
    if (r.planner == "RTP") graphs.insert(r.properties.at("graph states INTEGER") + "/" + r.properties.at("collision checks INTEGER"));
  }
  EXPECT_GT(graphs.size(), 1u);
}

TEST(Benchmark, ShardsPartitionTheRunsAndMergeToTheSingleRun) {
  quiet_ompl();
  BenchmarkRequest r = small(5);
  for (unsigned m = 1; m <= 6; ++m) {
    r.shards = m;
    for (std::size_t p = 0; p < r.planners.size(); ++p) {
      for (unsigned i = 0; i < r.runs; ++i) {
        int owners = 0;
        for (unsigned k = 1; k <= m; ++k) {
          r.shard = k;
          owners += in_shard(p, i, r);
        }
        EXPECT_EQ(owners, 1) << "planner " << p << " run " << i << " of " << m << " shards";
      }
    }
  }
  const Problem p = env1_point();
  const BenchmarkData single = run_benchmark(p, small(5));
  std::vector<BenchmarkData> parts;
  for (unsigned k : {2u, 1u}) {  // any order
    BenchmarkRequest q = small(5);
    q.shard = k;
    q.shards = 2;
    parts.push_back(run_benchmark(p, q));
  }
  EXPECT_EQ(parts[0].runs.size() + parts[1].runs.size(), 15u);
  const BenchmarkData merged = merge_benchmarks(parts);
  ASSERT_EQ(merged.runs.size(), single.runs.size());
  for (std::size_t i = 0; i < merged.runs.size(); ++i) {
    EXPECT_EQ(merged.runs[i].planner, single.runs[i].planner);
    EXPECT_EQ(merged.runs[i].run, single.runs[i].run);
    EXPECT_EQ(decided(merged.runs[i]), decided(single.runs[i]));
    EXPECT_EQ(merged.runs[i].path, single.runs[i].path);
  }
  EXPECT_EQ(merged.request.shards, 1u);
  ASSERT_EQ(merged.planners.size(), 3u);
  EXPECT_EQ(merged.planners[0].common, single.planners[0].common);

  // Refused: a shard twice, a shard missing, another experiment.
  EXPECT_THROW(merge_benchmarks({parts[0], parts[0], parts[1]}), InvalidArgument);
  EXPECT_THROW(merge_benchmarks({parts[0]}), InvalidArgument);
  BenchmarkData other = parts[1];
  other.request.seed = 12;
  EXPECT_THROW(merge_benchmarks({parts[0], other}), InvalidArgument);
  other = parts[1];
  other.request.problem = "another scene";
  EXPECT_THROW(merge_benchmarks({parts[0], other}), InvalidArgument);
  // Records that do not hold together.
  auto refused = [&](const std::function<void(BenchmarkData&)>& spoil, const std::string& words) {
    BenchmarkData bad = parts[1];
    spoil(bad);
    try {
      merge_benchmarks({parts[0], bad});
      ADD_FAILURE() << "merged; wanted: " << words;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused([](BenchmarkData& d) { d.runs[0].run = 7; }, "beyond the experiment's 5 runs");
  refused([](BenchmarkData& d) { d.runs[0].planner = "Bogus"; }, "not a planner of the experiment");
  refused([](BenchmarkData& d) { d.runs[0].seed += 1; }, "has seed");
  refused([](BenchmarkData& d) { d.runs[0].properties["seed INTEGER"] = "999"; }, "disagree on the seed");
  refused([](BenchmarkData& d) { d.planners.pop_back(); }, "planner records do not match");
  refused([](BenchmarkData& d) { d.request.time = -5; }, "time per run");
  refused([](BenchmarkData& d) { d.runs.push_back(d.runs[0]); }, "there twice");
  // parts[1] is shard 1/2: runs dealt round-robin, so run 1 of the first planner is shard 2's.
  refused([](BenchmarkData& d) {
    d.runs[0].run = 1;
    d.runs[0].seed = 12;
    d.runs[0].properties["seed INTEGER"] = "12";
  },
          "not this shard's");
}

TEST(Benchmark, CountsAddUpAndPathsAreCertified) {
  quiet_ompl();
  const Problem p = env1_point();
  BenchmarkRequest r = small(3);
  r.shortest_length = 12.0;  // below any path here (the exact shortest is about 11.7)
  for (MotionCheck mode : {MotionCheck::certified, MotionCheck::discrete}) {
    r.motion = mode;
    const BenchmarkData d = run_benchmark(p, r);
    for (const BenchmarkRun& run : d.runs) {
      const auto& q = run.properties;
      const long states = std::stol(q.at("state checks INTEGER")), motion_states = std::stol(q.at("motion states INTEGER"));
      EXPECT_EQ(std::stol(q.at("collision checks INTEGER")), states + motion_states);
      EXPECT_EQ(q.at("certified motion checks INTEGER"), mode == MotionCheck::certified ? q.at("motion checks INTEGER") : "0");
      EXPECT_GT(std::stol(q.at("motion checks INTEGER")), 0);
      ASSERT_EQ(q.at("status ENUM"), "6") << run.planner;  // exact, on env1
      ASSERT_FALSE(run.path.empty());
      EXPECT_EQ(run.path.front(), p.start());
      EXPECT_EQ(q.at("certified BOOLEAN"), "1");
      double length = 0;
      for (std::size_t i = 1; i < run.path.size(); ++i) {
        length += p.distance(run.path[i - 1], run.path[i]);
        EXPECT_TRUE(p.motion_valid(run.path[i - 1], run.path[i], MotionCheck::certified, 0.01).valid);
      }
      // OMPL 1.5.2's Benchmark records lengths with 6 significant digits.
      EXPECT_NEAR(std::stod(q.at("solution length REAL")), length, 5e-6 * length);
      EXPECT_NEAR(std::stod(q.at("optimality ratio REAL")), length / 12.0, 1e-12);
    }
  }
}

TEST(Benchmark, TheLogIsOmplsFormat) {
  quiet_ompl();
  const BenchmarkData d = run_benchmark(env1_point(), small(2));
  const std::string log = ompl_log(d);
  std::istringstream in(log);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_GT(lines.size(), 10u);
  EXPECT_EQ(lines[0].rfind("OMPL version", 0), 0u);  // Debian's build prints an empty version after it
  EXPECT_EQ(lines[1], "Experiment test");
  EXPECT_NE(log.find("\n11 is the random seed\n"), std::string::npos);
  EXPECT_NE(log.find("\n5 seconds per run\n"), std::string::npos);
  EXPECT_NE(log.find("\n2 runs per planner\n"), std::string::npos);
  EXPECT_NE(log.find("\n3 planners\ngeometric_RRTConnect\n"), std::string::npos);
  // Each planner: K property names, then "2 runs" and two lines of K values each ending "; ".
  std::size_t planners = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string suffix = " properties for each run";
    if (lines[i].size() > suffix.size() && lines[i].compare(lines[i].size() - suffix.size(), suffix.size(), suffix) == 0 &&
        lines[i].find("progress") == std::string::npos) {
      const std::size_t k = std::stoul(lines[i]);
      ASSERT_EQ(lines[i + k + 1], "2 runs");
      for (std::size_t r = 0; r < 2; ++r) {
        const std::string& values = lines[i + k + 2 + r];
        ASSERT_GE(values.size(), 2u);
        EXPECT_EQ(values.substr(values.size() - 2), "; ");
        std::size_t separators = 0;
        for (std::size_t at = values.find("; "); at != std::string::npos; at = values.find("; ", at + 2)) ++separators;
        EXPECT_EQ(separators, k);
      }
      ++planners;
    }
  }
  EXPECT_EQ(planners, 3u);
  EXPECT_EQ(lines.back(), ".");
}

TEST(Benchmark, BadRequestsAreRefusedBeforeAnyRun) {
  const Problem p = env1_point();
  auto refused = [&](const BenchmarkRequest& r, const std::string& words) {
    try {
      run_benchmark(p, r);
      ADD_FAILURE() << "accepted; wanted: " << words;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  BenchmarkRequest r = small();
  r.planners = {"RRT", "Nope"};
  refused(r, "unknown planner 'Nope'");
  r = small();
  r.planners = {};
  refused(r, "no planners");
  r = small();
  r.runs = 0;
  refused(r, "at least 1");
  r = small();
  r.time = 0;
  refused(r, "time per run");
  r = small();
  r.time = NAN;
  refused(r, "time per run");
  r = small();
  r.memory = -1;
  refused(r, "memory");
  r = small();
  r.shard = 3;
  r.shards = 2;
  refused(r, "shard 3/2 does not exist");
  r = small();
  r.shard = 0;
  r.shards = 2;
  refused(r, "shard 0/2 does not exist");
  r = small();
  r.seed = 4294967295u;
  refused(r, "beyond 4294967295");
}

// The chain's metric: Σ over the link ends of how far each moves, the ends computed by the
// collision world's chain_link_ends (not the metric's own cumulative sums).
TEST(Benchmark, ChainMetricIsTheDemosOnLinkEnds) {
  const std::vector<ChainLink> links{{0.3, 0}, {0.5, 0.1}, {0.2, 0}, {0.4, 0}};
  std::vector<double> lengths;
  for (const ChainLink& l : links) lengths.push_back(l.length);
  ChainStateSpace space(lengths);
  const Pose2 base{{0.7, -0.2}, 0.4};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  ompl::base::ScopedState<> a(std::shared_ptr<ompl::base::StateSpace>(&space, [](auto*) {})), b(a);
  for (int trial = 0; trial < 200; ++trial) {
    State sa, sb;
    for (std::size_t i = 0; i < links.size(); ++i) {
      sa.push_back(angle(rng));
      sb.push_back(angle(rng));
      a[i] = sa[i];
      b[i] = sb[i];
    }
    const auto ea = chain_link_ends(links, ChainPose{base, sa}), eb = chain_link_ends(links, ChainPose{base, sb});
    double want = 0;
    for (std::size_t i = 0; i < links.size(); ++i) want += (ea[i].second - eb[i].second).norm();
    EXPECT_NEAR(space.distance(a.get(), b.get()), want, 1e-12);
  }
  // The demo's extent: the joint box's diagonal.
  EXPECT_NEAR(space.getMaximumExtent(), 2 * M_PI * 2, 1e-12);
}

// The discrete motion check against OMPL's own DiscreteMotionValidator over the same validity
// checker: the same verdict on every motion, random ones across the 10-link horn.
TEST(Benchmark, DiscreteMotionsAreOmplsDiscreteMotions) {
  const Problem problem = testing::horn_problem(scene("chain-horn-10.scene"));
  const State& start = problem.start();
  const std::size_t links = problem.dimension();
  const auto space = state_space(problem);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  use_cspace_checks(si, problem, MotionCheck::discrete);
  si->setup();
  const auto ours = si->getMotionValidator();
  ompl::base::DiscreteMotionValidator theirs(si);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> jitter(-0.6, 0.6);
  ompl::base::ScopedState<> a(space), b(space);
  int agree = 0, invalid = 0;
  for (int trial = 0; trial < 300; ++trial) {
    for (std::size_t i = 0; i < links; ++i) {
      a[i] = std::remainder(start[i] + jitter(rng), 2 * M_PI);
      b[i] = std::remainder(start[i] + jitter(rng) * 2, 2 * M_PI);
    }
    if (!si->isValid(a.get())) continue;
    const bool o = ours->checkMotion(a.get(), b.get());
    std::pair<ompl::base::State*, double> last{nullptr, 0.0};
    const bool o2 = ours->checkMotion(a.get(), b.get(), last);
    const bool t = theirs.checkMotion(a.get(), b.get());
    std::pair<ompl::base::State*, double> tlast{nullptr, 0.0};
    const bool t2 = theirs.checkMotion(a.get(), b.get(), tlast);
    EXPECT_EQ(o, t);
    EXPECT_EQ(o2, t2);
    if (!o2 && !t2) {
      EXPECT_DOUBLE_EQ(last.second, tlast.second);
    }
    agree += o == t;
    invalid += !t;
  }
  EXPECT_GT(agree, 100);
  EXPECT_GT(invalid, 10);  // the motions test both verdicts
}

}  // namespace
}  // namespace cspace::planning
