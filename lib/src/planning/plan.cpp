// SPDX-License-Identifier: MIT
// Problems and plan(): OMPL's SimpleSetup over cspace's state spaces and collision checks.
#include <cspace/error.hpp>
#include <cspace/planning/ompl.hpp>
#include <cspace/polygon.hpp>

#include "planning/problem_impl.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <charconv>
#include <chrono>
#include <cmath>

namespace cspace::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v == 0 ? 0.0 : v);
  return std::string(buf, r.ptr);
}

std::string text(const State& s, RobotKind kind) {
  std::string out = "(";
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool angle = kind == RobotKind::chain || (kind == RobotKind::rigid && i == 2);
    out += (i ? ", " : "") + shortest(angle ? s[i] * 180 / M_PI : s[i]) + (angle ? " degrees" : "");
  }
  return out + ')';
}

std::shared_ptr<Problem::Impl> start_impl(const Scene& scene, RobotKind kind) {
  auto impl = std::make_shared<Problem::Impl>();
  impl->kind = kind;
  impl->scene = std::make_shared<const Scene>(scene);
  impl->world = std::make_shared<const CollisionWorld>(scene);
  if (scene.bounds) {
    impl->bounds = Box2{scene.bounds->min.approx(), scene.bounds->max.approx()};
  } else {
    if (scene.obstacles.empty() && scene.enclosures.empty()) {
      throw InvalidArgument("a scene without bounds needs obstacles or enclosures to bound the plan");
    }
    impl->bounds = extent(scene);
  }
  return impl;
}

void check_ends(const Problem& p) {
  for (const auto& [what, s] : {std::pair<const char*, const State*>{"start", &p.start()}, {"goal", &p.goal()}}) {
    for (double v : *s) {
      if (!std::isfinite(v)) throw InvalidArgument(std::string("the ") + what + " is not finite");
    }
    if (p.kind() != RobotKind::chain) {
      const Box2& b = p.bounds();
      const double x = (*s)[0], y = (*s)[1];
      if (!(x >= b.min.x() && x <= b.max.x() && y >= b.min.y() && y <= b.max.y())) {
        throw InvalidArgument(std::string("the ") + what + " " + text(*s, p.kind()) + " lies outside the planning bounds (" +
                              shortest(b.min.x()) + ", " + shortest(b.min.y()) + ") to (" + shortest(b.max.x()) + ", " +
                              shortest(b.max.y()) + ")");
      }
    }
    const CollisionHit hit = p.collides(*s);
    if (hit.colliding) {
      throw InvalidArgument(std::string("the ") + what + " " + text(*s, p.kind()) + " collides with " +
                            (hit.what.rfind("links ", 0) == 0 ? "itself (" + hit.what + ")" : hit.what));
    }
  }
}

}  // namespace

double Problem::Impl::clearance(const State& s) const {
  switch (kind) {
    case RobotKind::point: return world->clearance(Point2(s[0], s[1])).distance;
    case RobotKind::rigid: return world->clearance(*robot, pose(s)).distance;
    case RobotKind::chain: return world->clearance(*robot, chain_pose(s)).distance;
  }
  return 0;
}

Problem Problem::point(const Scene& scene, const Point2& start, const Point2& goal) {
  auto impl = start_impl(scene, RobotKind::point);
  impl->start = {start.x(), start.y()};
  impl->goal = {goal.x(), goal.y()};
  Problem p(impl);
  check_ends(p);
  return p;
}

Problem Problem::rigid(const Scene& scene, const CollisionRobot& robot, const Pose2& start, const Pose2& goal) {
  if (robot.is_chain()) throw InvalidArgument("Problem::rigid needs a rigid robot; use Problem::chain for a chain");
  auto impl = start_impl(scene, RobotKind::rigid);
  impl->robot = robot;
  impl->start = {start.position.x(), start.position.y(), start.theta};
  impl->goal = {goal.position.x(), goal.position.y(), goal.theta};
  Problem p(impl);
  check_ends(p);
  return p;
}

Problem Problem::chain(const Scene& scene, const CollisionRobot& robot, const Pose2& base, const State& start, const State& goal) {
  if (!robot.is_chain()) throw InvalidArgument("Problem::chain needs a chain robot");
  const std::size_t n = robot.links().size();
  if (start.size() != n || goal.size() != n) {
    throw InvalidArgument("the chain has " + std::to_string(n) + " links; the start and goal need one joint angle each");
  }
  auto impl = start_impl(scene, RobotKind::chain);
  impl->robot = robot;
  impl->base = base;
  for (const ChainLink& l : robot.links()) impl->lengths.push_back(l.length);
  impl->start = start;
  impl->goal = goal;
  Problem p(impl);
  check_ends(p);
  return p;
}

RobotKind Problem::kind() const { return impl_->kind; }
const CollisionWorld& Problem::world() const { return *impl_->world; }
const CollisionRobot& Problem::robot() const {
  if (!impl_->robot) throw InvalidArgument("a point problem has no robot outline");
  return *impl_->robot;
}
const State& Problem::start() const { return impl_->start; }
const State& Problem::goal() const { return impl_->goal; }
const Pose2& Problem::base() const { return impl_->base; }
const Box2& Problem::bounds() const { return impl_->bounds; }
std::size_t Problem::dimension() const {
  switch (impl_->kind) {
    case RobotKind::point: return 2;
    case RobotKind::rigid: return 3;
    case RobotKind::chain: return impl_->robot->links().size();
  }
  return 0;
}

namespace {
void check_size(const State& s, std::size_t dimension) {
  if (s.size() != dimension) throw InvalidArgument("a state of this problem has " + std::to_string(dimension) + " coordinates");
}
}  // namespace

CollisionHit Problem::collides(const State& s) const {
  check_size(s, dimension());
  switch (impl_->kind) {
    case RobotKind::point: return impl_->world->collides(Point2(s[0], s[1]));
    case RobotKind::rigid: return impl_->world->collides(*impl_->robot, impl_->pose(s));
    case RobotKind::chain: return impl_->world->collides(*impl_->robot, impl_->chain_pose(s));
  }
  return {};
}

MotionResult Problem::motion_valid(const State& a, const State& b, MotionCheck mode, double resolution) const {
  check_size(a, dimension());
  check_size(b, dimension());
  switch (impl_->kind) {
    case RobotKind::point: return impl_->world->motion_valid(Point2(a[0], a[1]), Point2(b[0], b[1]), mode, resolution);
    case RobotKind::rigid: return impl_->world->motion_valid(*impl_->robot, impl_->pose(a), impl_->pose(b), mode, resolution);
    case RobotKind::chain:
      return impl_->world->motion_valid(*impl_->robot, impl_->chain_pose(a), impl_->chain_pose(b), mode, resolution);
  }
  return {};
}

double Problem::distance(const State& a, const State& b) const {
  check_size(a, dimension());
  check_size(b, dimension());
  switch (impl_->kind) {
    case RobotKind::point: return std::hypot(b[0] - a[0], b[1] - a[1]);
    case RobotKind::rigid: return std::hypot(b[0] - a[0], b[1] - a[1]) + 0.5 * std::fabs(wrapped(a[2], b[2]));
    case RobotKind::chain: return chain_distance(impl_->lengths, a.data(), b.data());
  }
  return 0;
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::exact: return "exact";
    case PlanStatus::approximate: return "approximate";
    case PlanStatus::none: return "none";
  }
  return "none";
}

void quiet_ompl(bool quiet) { ompl::msg::setLogLevel(quiet ? ompl::msg::LOG_WARN : ompl::msg::LOG_DEBUG); }

bool seed_ompl(std::uint64_t seed) {
  // OMPL complains on its console when the seed comes too late; the result says so instead.
  const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
  ompl::msg::setLogLevel(level);
  return ompl::RNG::getSeed() == static_cast<std::uint_fast32_t>(seed);
}

PlanResult plan(const Problem& problem, const PlanRequest& request) {
  // (OMPL adds the limit to a clock time point: beyond about 1e9 s it overflows and stops at once.)
  if (!(request.time > 0 && request.time <= 1e6)) throw InvalidArgument("the planning time must be a number of seconds in (0, 1e6]");
  PlanResult out;
  out.planner = request.planner;
  if (request.seed) out.seeded = seed_ompl(*request.seed);
  const ob::StateSpacePtr space = state_space(problem);
  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr si = setup.getSpaceInformation();
  use_cspace_checks(si, problem, request.motion, request.resolution);
  ob::PlannerPtr planner = make_planner(request.planner, si);
  for (const auto& [key, value] : request.parameters) {
    if (!planner->params().hasParam(key)) {
      std::string known;
      for (const auto& [name, p] : planner->params().getParams()) known += (known.empty() ? "" : ", ") + name;
      throw InvalidArgument("planner " + request.planner + " has no parameter '" + key + "'; its parameters: " + known);
    }
    bool ok = false;
    try {
      ok = planner->params().setParam(key, value);
    } catch (const std::exception&) {  // our setters' InvalidArgument, OMPL's own exceptions
      ok = false;
    }
    if (!ok) throw InvalidArgument("planner " + request.planner + ": bad value '" + value + "' for parameter '" + key + "'");
  }
  ob::ScopedState<> start(space), goal(space);
  from_state(problem, problem.start(), start.get());
  from_state(problem, problem.goal(), goal.get());
  setup.setStartAndGoalStates(start, goal);
  setup.setPlanner(planner);
  setup.setup();
  out.seed = ompl::RNG::getSeed();
  const ob::PlannerStatus status = setup.solve(request.time);
  out.seconds = setup.getLastPlanComputationTime();
  const auto* validity = static_cast<const ValidityChecker*>(si->getStateValidityChecker().get());
  const auto* motions = static_cast<const MotionValidator*>(si->getMotionValidator().get());
  out.state_checks = validity->checks();
  out.motion_checks = motions->motions();
  out.motion_states = motions->states();
  if (status == ob::PlannerStatus::EXACT_SOLUTION) out.status = PlanStatus::exact;
  else if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION) out.status = PlanStatus::approximate;
  ob::PlannerData data(si);
  setup.getPlannerData(data);
  out.graph_states = data.numVertices();
  out.graph_edges = data.numEdges();
  if (request.keep_graph) {
    for (unsigned int i = 0; i < data.numVertices(); ++i) {
      std::vector<unsigned int> to;
      data.getEdges(i, to);
      for (unsigned int j : to) {
        out.graph.emplace_back(to_state(problem, data.getVertex(i).getState()), to_state(problem, data.getVertex(j).getState()));
      }
    }
  }
  if (out.status == PlanStatus::none || !setup.haveSolutionPath()) {
    out.status = PlanStatus::none;
    return out;
  }
  og::PathGeometric path = setup.getSolutionPath();
  auto length_of = [&](const std::vector<State>& states) {
    double sum = 0;
    for (std::size_t i = 1; i < states.size(); ++i) sum += problem.distance(states[i - 1], states[i]);
    return sum;
  };
  auto states_of = [&](const og::PathGeometric& p) {
    std::vector<State> states;
    for (std::size_t i = 0; i < p.getStateCount(); ++i) states.push_back(to_state(problem, p.getState(i)));
    return states;
  };
  out.path = states_of(path);
  out.unsimplified_path = out.path;
  out.unsimplified_length = out.length = length_of(out.path);
  if (request.simplify) {
    const auto t0 = std::chrono::steady_clock::now();
    og::PathSimplifier simplifier(si);
    simplifier.simplifyMax(path);
    out.simplify_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.path = states_of(path);
    out.length = length_of(out.path);
  }
  out.goal_distance = problem.distance(out.path.back(), problem.goal());
  // Whatever mode planned, the path is re-checked with the certified check; a path that fails
  // it (a discrete check stepped through a thin obstacle) is not reported as a solution.
  out.certified = true;
  for (std::size_t i = 1; i < out.path.size() && out.certified; ++i) {
    out.certified = problem.motion_valid(out.path[i - 1], out.path[i], MotionCheck::certified, 0.01).valid;
  }
  if (!out.certified) {
    out.rejected_path = std::move(out.path);
    out.path.clear();
    out.status = PlanStatus::none;
    out.length = out.unsimplified_length = 0;
  }
  return out;
}

}  // namespace cspace::planning
