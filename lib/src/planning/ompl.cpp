// SPDX-License-Identifier: MIT
// The OMPL adapter: state spaces, the validity checker and motion validator over the collision
// world, the RTP planner, and the planners by name.
#include <cspace/error.hpp>
#include <cspace/planning/ompl.hpp>

#include "planning/problem_impl.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <cmath>
#include <functional>
#include <limits>

namespace cspace::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

double wrap(double a) {
  const double d = std::remainder(a, 2 * M_PI);
  return d <= -M_PI ? d + 2 * M_PI : d;
}

}  // namespace

// --- the chain's space -------------------------------------------------------------------

ChainStateSpace::ChainStateSpace(unsigned int links) : ChainStateSpace(std::vector<double>(links, links ? 1.0 / links : 1.0)) {}

ChainStateSpace::ChainStateSpace(std::vector<double> lengths)
    : ob::RealVectorStateSpace(static_cast<unsigned int>(lengths.size())), lengths_(std::move(lengths)) {
  for (double l : lengths_) {
    if (!(l > 0 && std::isfinite(l))) throw InvalidArgument("a chain's link lengths must be positive and finite");
  }
  setName("Chain" + getName());
  setBounds(-M_PI, M_PI);
}

double chain_distance(const std::vector<double>& lengths, const double* a, const double* b) {
  // Σ over the link ends of how far each moves (the base stays put): OMPL's kinematic-chain demo.
  double ta = 0, tb = 0, dx = 0, dy = 0, sum = 0;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    ta += a[i];
    tb += b[i];
    dx += lengths[i] * (std::cos(ta) - std::cos(tb));
    dy += lengths[i] * (std::sin(ta) - std::sin(tb));
    sum += std::hypot(dx, dy);
  }
  return sum;
}

double ChainStateSpace::distance(const ob::State* a, const ob::State* b) const {
  return chain_distance(lengths_, a->as<StateType>()->values, b->as<StateType>()->values);
}

void ChainStateSpace::interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const {
  const auto* x = from->as<StateType>();
  const auto* y = to->as<StateType>();
  auto* z = state->as<StateType>();
  for (unsigned int i = 0; i < dimension_; ++i) z->values[i] = wrap(x->values[i] + t * wrapped(x->values[i], y->values[i]));
}

void ChainStateSpace::enforceBounds(ob::State* state) const {
  auto* z = state->as<StateType>();
  for (unsigned int i = 0; i < dimension_; ++i) z->values[i] = wrap(z->values[i]);
}

bool ChainStateSpace::equalStates(const ob::State* a, const ob::State* b) const {
  const auto* x = a->as<StateType>();
  const auto* y = b->as<StateType>();
  for (unsigned int i = 0; i < dimension_; ++i) {
    if (std::fabs(wrapped(x->values[i], y->values[i])) > std::numeric_limits<double>::epsilon() * 2) return false;
  }
  return true;
}

void ChainStateSpace::registerProjections() {
  if (!hasDefaultProjection()) ob::RealVectorStateSpace::registerProjections();
}

namespace {

// The chain's end point (the tip of the last link), the projection KPIECE1 and its kin grid.
class TipProjection : public ob::ProjectionEvaluator {
 public:
  TipProjection(const ob::StateSpace* space, Problem problem) : ob::ProjectionEvaluator(space), problem_(std::move(problem)) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override {
    double reach = 0;
    for (const ChainLink& l : problem_.robot().links()) reach += l.length;
    cellSizes_.assign(2, reach / 10);
  }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    State joints(s->values, s->values + problem_.dimension());
    const auto ends = chain_link_ends(problem_.robot().links(), ChainPose{problem_.base(), joints});
    projection[0] = ends.back().second.x();
    projection[1] = ends.back().second.y();
  }

 private:
  Problem problem_;
};

// The point's space: R², keeping the projection below.
class PointStateSpace : public ob::RealVectorStateSpace {
 public:
  PointStateSpace() : ob::RealVectorStateSpace(2) {}
  void registerProjections() override {
    if (!hasDefaultProjection()) ob::RealVectorStateSpace::registerProjections();
  }
};

// The point's position, the projection of the point's space. (OMPL 1.5.2's own identity
// projection for a 2-D real vector space fails an Eigen assertion in KPIECE1 and its kin.)
class PositionProjection : public ob::ProjectionEvaluator {
 public:
  PositionProjection(const ob::StateSpace* space, const Box2& bounds) : ob::ProjectionEvaluator(space), bounds_(bounds) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override {
    cellSizes_ = {(bounds_.max.x() - bounds_.min.x()) / 20, (bounds_.max.y() - bounds_.min.y()) / 20};
  }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    projection[0] = s->values[0];
    projection[1] = s->values[1];
  }

 private:
  Box2 bounds_;
};

}  // namespace

ob::StateSpacePtr state_space(const Problem& problem) {
  const Box2& b = problem.bounds();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, b.min.x());
  bounds.setLow(1, b.min.y());
  bounds.setHigh(0, b.max.x());
  bounds.setHigh(1, b.max.y());
  switch (problem.kind()) {
    case RobotKind::point: {
      auto space = std::make_shared<PointStateSpace>();
      space->setBounds(bounds);
      space->registerDefaultProjection(std::make_shared<PositionProjection>(space.get(), b));
      return space;
    }
    case RobotKind::rigid: {
      auto space = std::make_shared<ob::SE2StateSpace>();
      space->setBounds(bounds);
      return space;
    }
    case RobotKind::chain: {
      auto space = std::make_shared<ChainStateSpace>(problem.impl().lengths);
      space->registerDefaultProjection(std::make_shared<TipProjection>(space.get(), problem));
      return space;
    }
  }
  throw InternalError("unknown robot kind");
}

State to_state(const Problem& problem, const ob::State* s) {
  switch (problem.kind()) {
    case RobotKind::rigid: {
      const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
      return {se2->getX(), se2->getY(), se2->getYaw()};
    }
    case RobotKind::point:
    case RobotKind::chain: {
      const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
      return State(r->values, r->values + problem.dimension());
    }
  }
  throw InternalError("unknown robot kind");
}

void from_state(const Problem& problem, const State& in, ob::State* out) {
  if (in.size() != problem.dimension()) throw InvalidArgument("a state of this problem has " + std::to_string(problem.dimension()) + " coordinates");
  if (problem.kind() == RobotKind::rigid) {
    auto* se2 = out->as<ob::SE2StateSpace::StateType>();
    se2->setXY(in[0], in[1]);
    // OMPL's SO(2) bounds are [-π, π): a heading of π is -π there.
    double yaw = std::remainder(in[2], 2 * M_PI);
    if (yaw >= M_PI) yaw -= 2 * M_PI;
    se2->setYaw(yaw);
    return;
  }
  auto* r = out->as<ob::RealVectorStateSpace::StateType>();
  for (std::size_t i = 0; i < in.size(); ++i) r->values[i] = problem.kind() == RobotKind::chain ? wrap(in[i]) : in[i];
}

// --- checks ------------------------------------------------------------------------------

ValidityChecker::ValidityChecker(const ob::SpaceInformationPtr& si, Problem problem)
    : ob::StateValidityChecker(si), problem_(std::move(problem)) {
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
}

bool ValidityChecker::isValid(const ob::State* state) const {
  ++checks_;
  const State s = to_state(problem_, state);
  return si_->satisfiesBounds(state) && !problem_.collides(s).colliding;
}

double ValidityChecker::clearance(const ob::State* state) const {
  return problem_.impl().clearance(to_state(problem_, state));
}

MotionValidator::MotionValidator(const ob::SpaceInformationPtr& si, Problem problem, MotionCheck mode)
    : ob::MotionValidator(si), problem_(std::move(problem)), mode_(mode) {}

bool MotionValidator::free(const ob::State* s, std::size_t& checks) const {
  ++checks;
  return si_->satisfiesBounds(s) && !problem_.collides(to_state(problem_, s)).colliding;
}

MotionResult MotionValidator::discrete(const ob::State* s1, const ob::State* s2, bool in_order) const {
  // OMPL's DiscreteMotionValidator, over our collision checks: the end state first, then the
  // states between, nd = validSegmentCount apart in the space's metric; bisection order when only
  // the verdict is wanted, in order from s1 when the last valid state is.
  MotionResult r;
  r.valid = true;
  r.last_valid = 1.0;
  const ob::StateSpacePtr& space = si_->getStateSpace();
  const unsigned int nd = space->validSegmentCount(s1, s2);
  ob::State* test = si_->allocState();
  if (in_order) {
    for (unsigned int j = 1; j <= nd && r.valid; ++j) {
      const ob::State* at = s2;
      if (j < nd) {
        space->interpolate(s1, s2, static_cast<double>(j) / nd, test);
        at = test;
      }
      if (!free(at, r.checks)) {
        r.valid = false;
        r.last_valid = static_cast<double>(j - 1) / nd;
      }
    }
  } else if (!free(s2, r.checks)) {
    r.valid = false;
    r.last_valid = 0.0;
  } else if (nd > 1) {
    std::vector<std::pair<unsigned int, unsigned int>> queue{{1, nd - 1}};
    for (std::size_t k = 0; k < queue.size() && r.valid; ++k) {
      const auto [lo, hi] = queue[k];
      const unsigned int mid = (lo + hi) / 2;
      space->interpolate(s1, s2, static_cast<double>(mid) / nd, test);
      if (!free(test, r.checks)) {
        r.valid = false;
        r.last_valid = 0.0;  // not known in this order
      }
      if (lo < mid) queue.emplace_back(lo, mid - 1);
      if (hi > mid) queue.emplace_back(mid + 1, hi);
    }
  }
  si_->freeState(test);
  return r;
}

MotionResult MotionValidator::check(const ob::State* s1, const ob::State* s2, bool need_last_valid) const {
  MotionResult r;
  if (mode_ == MotionCheck::discrete) {
    r = discrete(s1, s2, need_last_valid);
  } else {
    const double resolution = si_->getStateValidityCheckingResolution() * si_->getMaximumExtent();
    r = problem_.motion_valid(to_state(problem_, s1), to_state(problem_, s2), mode_, resolution);
  }
  ++motions_;
  states_ += r.checks;
  if (r.valid) ++valid_;
  else ++invalid_;
  return r;
}

bool MotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const { return check(s1, s2, false).valid; }

bool MotionValidator::checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const {
  const MotionResult r = check(s1, s2, true);
  if (!r.valid) {
    last_valid.second = r.last_valid;
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, r.last_valid, last_valid.first);
  }
  return r.valid;
}

void use_cspace_checks(const ob::SpaceInformationPtr& si, const Problem& problem, MotionCheck mode, double resolution) {
  if (!(resolution > 0 && resolution <= 1)) throw InvalidArgument("the motion resolution is a fraction of the space's extent, in (0, 1]");
  si->setStateValidityChecker(std::make_shared<ValidityChecker>(si, problem));
  si->setMotionValidator(std::make_shared<MotionValidator>(si, problem, mode));
  si->setStateValidityCheckingResolution(resolution);
}

// --- RTP ---------------------------------------------------------------------------------

RTP::RTP(const ob::SpaceInformationPtr& si) : ob::Planner(si, "RTP") {
  specs_.approximateSolutions = true;
  specs_.directed = true;
  declareParam<double>("goal_bias", this, &RTP::setGoalBias, &RTP::getGoalBias, "0.:.05:1.");
  addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_); });
  addPlannerProgressProperty("tree size INTEGER", [this] { return std::to_string(tree_.size()); });
}

RTP::~RTP() { free_tree(); }

void RTP::setGoalBias(double bias) {
  if (!(bias >= 0 && bias <= 1)) throw InvalidArgument("RTP's goal_bias must be in [0, 1]");
  goal_bias_ = bias;
}

void RTP::free_tree() {
  for (Vertex& v : tree_) si_->freeState(v.state);
  tree_.clear();
  roots_ = 0;
  goal_vertex_.reset();
}

void RTP::clear() {
  ob::Planner::clear();
  free_tree();
  sampler_.reset();
  iterations_ = 0;
}

void RTP::setup() { ob::Planner::setup(); }

ob::PlannerStatus RTP::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  ob::Goal* goal = pdef_->getGoal().get();
  auto* sampleable = dynamic_cast<ob::GoalSampleableRegion*>(goal);
  while (const ob::State* start = pis_.nextStart()) {
    tree_.push_back({si_->cloneState(start), tree_.size()});
    ++roots_;
  }
  if (tree_.empty()) return ob::PlannerStatus::INVALID_START;
  if (!sampler_) sampler_ = si_->allocStateSampler();
  ompl::RNG& rng = rng_;
  // The vertex nearest the goal so far (by the goal's distance), for an approximate answer.
  std::size_t best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < tree_.size(); ++i) {
    double d = 0;
    if (goal->isSatisfied(tree_[i].state, &d)) {
      best = i;
      best_distance = 0;
      break;
    }
    if (d < best_distance) {
      best = i;
      best_distance = d;
    }
  }
  bool solved = best_distance == 0;
  ob::State* sample = si_->allocState();
  while (!solved && !ptc) {
    ++iterations_;
    const std::size_t from = static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(tree_.size()) - 1));
    if (sampleable && sampleable->canSample() && rng.uniform01() < goal_bias_) {
      sampleable->sampleGoal(sample);
    } else {
      sampler_->sampleUniform(sample);
    }
    // The motion validator checks the whole motion, its end state included.
    if (!si_->checkMotion(tree_[from].state, sample)) continue;
    tree_.push_back({si_->cloneState(sample), from});
    double d = 0;
    if (goal->isSatisfied(sample, &d)) {
      best = tree_.size() - 1;
      best_distance = 0;
      solved = true;
    } else if (d < best_distance) {
      best = tree_.size() - 1;
      best_distance = d;
    }
  }
  si_->freeState(sample);
  goal_vertex_ = solved ? std::optional<std::size_t>(best) : std::nullopt;
  // The path from the root to `best`.
  std::vector<const ob::State*> states;
  for (std::size_t v = best;; v = tree_[v].parent) {
    states.push_back(tree_[v].state);
    if (tree_[v].parent == v) break;
  }
  auto path = std::make_shared<og::PathGeometric>(si_);
  for (auto it = states.rbegin(); it != states.rend(); ++it) path->append(*it);
  pdef_->addSolutionPath(path, !solved, solved ? 0.0 : best_distance, getName());
  return {true, !solved};
}

void RTP::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  if (goal_vertex_) data.addGoalVertex(ob::PlannerDataVertex(tree_[*goal_vertex_].state));
  for (std::size_t i = 0; i < tree_.size(); ++i) {
    if (tree_[i].parent == i) {
      data.addStartVertex(ob::PlannerDataVertex(tree_[i].state));
    } else {
      data.addEdge(ob::PlannerDataVertex(tree_[tree_[i].parent].state), ob::PlannerDataVertex(tree_[i].state));
    }
  }
}

// --- planners by name --------------------------------------------------------------------

namespace {

using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class P>
Factory make() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

// Every geometric planner of OMPL 1.5.2 that solves these problems, but three: SST (no exact
// solution on env1 in 2 s: it reaches the goal only approximately), LazyLBTRRT (fails an
// assertion in OMPL's LPAstarOnGraph::removeEdge and aborts, on env1) and SORRTstar (ignores
// the time limit and runs on when the straight line from start to goal is free). Not the multi-threaded
// ones (pRRT, pSBL), CForest, the quotient-space, experience and XXL planners (they need set-up
// beyond a state space), nor the control-based ones.
const std::vector<std::pair<std::string, Factory>>& factories() {
  static const std::vector<std::pair<std::string, Factory>> all{
      {"ABITstar", make<og::ABITstar>()},
      {"AITstar", make<og::AITstar>()},
      {"BFMT", make<og::BFMT>()},
      {"BiEST", make<og::BiEST>()},
      {"BiTRRT", make<og::BiTRRT>()},
      {"BITstar", make<og::BITstar>()},
      {"BKPIECE1", make<og::BKPIECE1>()},
      {"EST", make<og::EST>()},
      {"FMT", make<og::FMT>()},
      {"InformedRRTstar", make<og::InformedRRTstar>()},
      {"KPIECE1", make<og::KPIECE1>()},
      {"LazyPRM", make<og::LazyPRM>()},
      {"LazyPRMstar", make<og::LazyPRMstar>()},
      {"LazyRRT", make<og::LazyRRT>()},
      {"LBKPIECE1", make<og::LBKPIECE1>()},
      {"LBTRRT", make<og::LBTRRT>()},
      {"PDST", make<og::PDST>()},
      {"PRM", make<og::PRM>()},
      {"PRMstar", make<og::PRMstar>()},
      {"ProjEST", make<og::ProjEST>()},
      {"RRT", make<og::RRT>()},
      {"RRTConnect", make<og::RRTConnect>()},
      {"RRTsharp", make<og::RRTsharp>()},
      {"RRTstar", make<og::RRTstar>()},
      {"RRTXstatic", make<og::RRTXstatic>()},
      {"RTP", make<RTP>()},
      {"SBL", make<og::SBL>()},
      {"SPARS", make<og::SPARS>()},
      {"SPARStwo", make<og::SPARStwo>()},
      {"STRIDE", make<og::STRIDE>()},
      {"TRRT", make<og::TRRT>()},
  };
  return all;
}

}  // namespace

std::vector<std::string> planner_names() {
  std::vector<std::string> out;
  for (const auto& [name, f] : factories()) out.push_back(name);
  return out;
}

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si) {
  for (const auto& [known, f] : factories()) {
    if (known == name) return f(si);
  }
  std::string list;
  for (const auto& [known, f] : factories()) list += (list.empty() ? "" : ", ") + known;
  throw InvalidArgument("unknown planner '" + name + "'; known planners: " + list);
}

}  // namespace cspace::planning
