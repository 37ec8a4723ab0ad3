// SPDX-License-Identifier: MIT
// Bug 1 and Bug 2 on the exact boundary of the free region.
#include <cspace/bug.hpp>
#include <cspace/error.hpp>
#include <cspace/minkowski.hpp>

#include "bug/walker.hpp"
#include "bug/world.hpp"
#include "detail/assert.hpp"
#include "detail/region_impl.hpp"
#include "detail/scene_checks.hpp"

#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace cspace {
namespace {

using detail::CPoint;
using detail::CPolygon;
using detail::CPolygonWithHoles;
using detail::CSegment;
using detail::FT;

// A guard on the number of boundary contacts: both algorithms end long before (each obstacle
// is left at most once per m-line crossing), so reaching it is a broken invariant.
constexpr std::size_t kMaxEvents = 100000;

// For the walk's decisions (which way round is shorter); the reported lengths are exact sums.
double length(const CPoint& a, const CPoint& b) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))); }
mpq_class squared_length(const CPoint& a, const CPoint& b) { return mpq_class(CGAL::exact(CGAL::squared_distance(a, b))); }
Point2 approx(const CPoint& p) { return detail::to_point2(p); }

using detail::BugWedge;
using detail::BugWorld;
using Ring = detail::BugRing;
using Wedge = detail::BugWedge;
using World = detail::BugWorld;

// A position while following a ring: on edge `edge` (from v[edge] to v[edge + 1]) at `at`,
// moving forward (towards v[edge + 1]) or backward.
struct Cursor {
  std::size_t ring;
  std::size_t edge;
  CPoint at;
  bool forward;
};

class Run {
 public:
  Run(const World& world, const CPoint& start, const CPoint& goal, const BugOptions& options)
      : w_(world), start_(start), goal_(goal), options_(options) {}

  BugResult go() {
    result_.distance = detail::nearest_root_sum({{1, squared_length(start_, goal_)}});
    count_crossings();
    CPoint q = start_;
    add_point(q);
    for (std::size_t events = 0;; ++events) {
      CSPACE_ASSERT(events <= kMaxEvents, "Bug met the boundary more often than any run can");
      const std::optional<CPoint> hit = move_to_goal(q);
      if (!hit) {
        result_.status = PathStatus::found;
        break;
      }
      const CPoint h = *hit;
      result_.hits.push_back(approx(h));
      const std::optional<Cursor> c = start_following(h);
      CSPACE_ASSERT(c.has_value(), "a hit point lies on a boundary edge the goal direction enters");
      met(w_.rings()[c->ring].obstacle);
      const std::optional<CPoint> leave = options_.algorithm == BugAlgorithm::bug1 ? bug1(*c, h) : bug2(*c, h);
      if (!leave) break;  // failure already recorded
      result_.leaves.push_back(approx(*leave));
      q = *leave;
    }
    finish();
    return result_;
  }

 private:
  // Lengths and the bound as the doubles nearest their exact values (sums of square roots).
  void finish() {
    result_.length = detail::nearest_root_sum(trace_terms_);
    std::vector<detail::RootTerm> bound{{1, squared_length(start_, goal_)}};
    for (std::size_t k = 0; k < met_.size(); ++k) {
      result_.perimeters.push_back(w_.obstacle_perimeter(met_[k]));
      const int n = crossings_.count(met_[k]) ? crossings_.at(met_[k]) : 0;
      result_.crossings.push_back(n);
      const mpq_class weight = options_.algorithm == BugAlgorithm::bug1 ? mpq_class(3, 2) : mpq_class(n, 2);
      w_.add_perimeter_terms(met_[k], weight, bound);
    }
    result_.bound = detail::nearest_root_sum(bound);
    result_.bound_holds = result_.length <= result_.bound * (1 + 1e-12) + 1e-12;
  }

  void add_point(const CPoint& p) {
    if (!exact_trace_.empty()) {
      if (exact_trace_.back() == p) return;
      trace_terms_.push_back({1, squared_length(exact_trace_.back(), p)});
    }
    exact_trace_.push_back(p);
    result_.trace.push_back(approx(p));
  }

  void met(std::size_t obstacle) {
    if (std::find(met_.begin(), met_.end(), obstacle) == met_.end()) met_.push_back(obstacle);
  }

  // n_i: how often the m-line passes between the free region and obstacle i's outside.
  // Start and goal are free, so an m-line whose first or last piece runs through an obstacle
  // crosses its boundary there too (a goal on an obstacle's edge, reached from inside it).
  void count_crossings() {
    const std::vector<CPoint> pts = w_.breakpoints(start_, goal_);
    auto outside = [&](std::size_t k) { return !w_.contains(CGAL::midpoint(pts[k], pts[k + 1])); };
    auto count_at = [&](const CPoint& p) {
      const std::vector<Wedge> ws = w_.wedges(p);
      if (!ws.empty()) ++crossings_[w_.rings()[ws.front().ring].obstacle];
    };
    for (std::size_t k = 1; k + 1 < pts.size(); ++k) {
      if (outside(k - 1) != outside(k)) count_at(pts[k]);
    }
    if (pts.size() >= 2 && outside(0)) count_at(pts.front());
    if (pts.size() >= 2 && outside(pts.size() - 2)) count_at(pts.back());
  }

  // Straight towards the goal from q: the point where the robot first meets the outside of the
  // free region, or nothing when it reaches the goal (the trace is extended either way).
  std::optional<CPoint> move_to_goal(const CPoint& q) {
    const std::vector<CPoint> pts = w_.breakpoints(q, goal_);
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      if (!w_.contains(CGAL::midpoint(pts[k], pts[k + 1]))) {
        add_point(pts[k]);
        return pts[k];
      }
    }
    add_point(goal_);
    return std::nullopt;
  }

  // The ring and edge to follow from a hit at h: the wedge the goal direction enters.
  std::optional<Cursor> start_following(const CPoint& h) const {
    const bool forward = options_.side == FollowSide::right;
    for (const Wedge& wedge : w_.wedges(h)) {
      if (!World::into_outside(h, wedge, goal_)) continue;
      const Ring& ring = w_.rings()[wedge.ring];
      const std::size_t n = ring.size();
      if (wedge.on_edge) return Cursor{wedge.ring, wedge.index, h, forward};
      // At a vertex: forward leaves along edge index, backward along edge index - 1.
      return Cursor{wedge.ring, forward ? wedge.index : (wedge.index + n - 1) % n, h, forward};
    }
    return std::nullopt;
  }

  // The end of the current edge in the direction of travel, and the step to the next edge.
  const CPoint& edge_end(const Cursor& c) const {
    const Ring& ring = w_.rings()[c.ring];
    return c.forward ? ring.at(c.edge + 1) : ring.v[c.edge];
  }
  void next_edge(Cursor& c) const {
    const Ring& ring = w_.rings()[c.ring];
    const std::size_t n = ring.size();
    const CPoint from = c.forward ? ring.v[c.edge] : ring.at(c.edge + 1);
    c.at = edge_end(c);
    c.edge = c.forward ? (c.edge + 1) % n : (c.edge + n - 1) % n;
    go_on_at_vertex(c, from);
  }
  // The next edge, noting the obstacle whose boundary it is.
  void step(Cursor& c) {
    next_edge(c);
    met(w_.rings()[c.ring].obstacle);
  }

  // At a vertex where the boundary passes more than once, the ring's own next edge may lead
  // into another free wedge through the vertex, off the boundary being followed. The edge that
  // goes on along the free wedge the robot is in is the first one leaving the vertex clockwise
  // from the way back (to `from`) when the free region is on the left (forward), or
  // counter-clockwise when it is on the right.
  void go_on_at_vertex(Cursor& c, const CPoint& from) const {
    const auto* here = w_.occurrences(c.at);
    if (!here) return;
    bool found = false;
    CPoint best_to;
    for (const auto& [r, i] : *here) {
      const Ring& ring = w_.rings()[r];
      const std::size_t n = ring.size();
      const CPoint& to = c.forward ? ring.at(i + 1) : ring.at(i + n - 1);
      if (!found || sooner(c.at, from, to, best_to, c.forward)) {
        found = true;
        best_to = to;
        c.ring = r;
        c.edge = c.forward ? i : (i + n - 1) % n;
      }
    }
  }
  // Sweeping round v from the direction of `from` (clockwise when cw): 0 for directions strictly
  // within the first half turn, 1 for the opposite direction, 2 within the second half, 3 for
  // the direction of `from` itself.
  static int sector(const CPoint& v, const CPoint& from, const CPoint& w, bool cw) {
    const CGAL::Orientation o = CGAL::orientation(v, from, w);
    if (o == CGAL::COLLINEAR) return CGAL::collinear_are_ordered_along_line(from, v, w) ? 1 : 3;
    return o == (cw ? CGAL::RIGHT_TURN : CGAL::LEFT_TURN) ? 0 : 2;
  }
  // Does the direction v -> a come before v -> b in that sweep?
  static bool sooner(const CPoint& v, const CPoint& from, const CPoint& a, const CPoint& b, bool cw) {
    const int sa = sector(v, from, a, cw), sb = sector(v, from, b, cw);
    if (sa != sb) return sa < sb;
    if (sa == 1 || sa == 3) return false;
    return CGAL::orientation(v, a, b) == (cw ? CGAL::RIGHT_TURN : CGAL::LEFT_TURN);
  }

  // Is x on the piece (from, end], the start excluded?
  static bool on_piece(const CPoint& from, const CPoint& end, const CPoint& x) {
    if (x == from) return false;
    return x == end || (CGAL::collinear(from, x, end) && CGAL::collinear_are_strictly_ordered_along_line(from, x, end));
  }

  // Bug 1: once round the obstacle back to h, noting the boundary point closest to the goal;
  // then the shorter way to it, and leave if the goal direction is free there.
  std::optional<CPoint> bug1(Cursor c, const CPoint& h) {
    CPoint best = h;
    FT best_d = CGAL::squared_distance(h, goal_);
    double travelled = 0, best_at = 0;
    const Cursor from_h = c;
    for (std::size_t steps = 0;; ++steps) {
      CSPACE_ASSERT(steps <= 4 * w_.vertex_count() + 4, "Bug 1 comes back to its hit point within one loop");
      const CPoint end = edge_end(c);
      // Never on the first piece: it starts at h.
      const bool closes = on_piece(c.at, end, h) && back_at_hit(c, end, h, from_h);
      const CPoint stop = closes ? h : end;
      // The point of this piece closest to the goal (it may lie inside the edge).
      const CSegment piece(c.at, stop);
      if (!piece.is_degenerate()) {
        const CPoint near = closest_on(piece, goal_);
        const FT d = CGAL::squared_distance(near, goal_);
        if (d < best_d) {
          best_d = d;
          best = near;
          best_at = travelled + length(c.at, near);
        }
      }
      travelled += length(c.at, stop);
      add_point(stop);
      if (closes) break;
      step(c);
    }
    // The shorter way from h to the closest point.
    const double perimeter = travelled;
    Cursor back = from_h;
    if (best_at > perimeter - best_at) back = reverse(from_h, h);
    CSPACE_ASSERT(walk_to(back, best), "the boundary point closest to the goal lies on the loop just walked");
    if (w_.blocked(best, goal_)) {
      return fail_leave("the goal direction is blocked at the boundary point closest to the goal");
    }
    return best;
  }

  // Bug 2: along the boundary until an m-line point closer to the goal than h with the goal
  // direction free; failure on coming back to h.
  std::optional<CPoint> bug2(Cursor c, const CPoint& h) {
    const Cursor from_h = c;
    const FT hd = CGAL::squared_distance(h, goal_);
    const CSegment mline(start_, goal_);
    for (std::size_t steps = 0;; ++steps) {
      CSPACE_ASSERT(steps <= 4 * w_.vertex_count() + 4, "Bug 2 leaves or comes back to its hit point within one loop");
      const CPoint end = edge_end(c);
      const CSegment piece(c.at, end);
      // Candidates on this piece, in travel order: the hit point itself (a full loop) and the
      // m-line points on it.
      std::vector<std::pair<CPoint, bool>> events;  // (point, is the hit point)
      if (on_piece(c.at, end, h) && back_at_hit(c, end, h, from_h)) events.emplace_back(h, true);
      if (!piece.is_degenerate() && CGAL::do_intersect(piece, mline)) {
        const auto x = CGAL::intersection(piece, mline);
        if (const CPoint* p = boost::get<CPoint>(&*x)) events.emplace_back(*p, false);
        else if (const CSegment* s = boost::get<CSegment>(&*x)) {
          events.emplace_back(s->source(), false);
          events.emplace_back(s->target(), false);
        }
      }
      std::sort(events.begin(), events.end(), [&](const auto& a, const auto& b) {
        return CGAL::compare_distance_to_point(c.at, a.first, b.first) == CGAL::SMALLER;
      });
      for (const auto& [x, is_hit] : events) {
        if (x == c.at) continue;  // handled as the end of the previous piece (or it is h)
        if (is_hit) {
          add_point(h);
          return fail_leave("back at the hit point without a way to leave");
        }
        if (CGAL::squared_distance(x, goal_) < hd && !w_.blocked(x, goal_)) {
          add_point(x);
          return x;
        }
      }
      add_point(end);
      step(c);
    }
  }

  static CPoint closest_on(const CSegment& s, const CPoint& p) {
    const auto v = s.target() - s.source();
    const FT t = ((p - s.source()) * v) / v.squared_length();
    if (t <= 0) return s.source();
    if (t >= 1) return s.target();
    return s.source() + t * v;
  }

  // The cursor at h travelling the other way round.
  Cursor reverse(const Cursor& c, const CPoint& h) const {
    const std::size_t n = w_.rings()[c.ring].size();
    Cursor r = c;
    r.forward = !c.forward;
    r.at = h;
    const Ring& ring = w_.rings()[c.ring];
    // At a vertex the reversed travel uses the other edge there (of the same free wedge).
    if (h == (c.forward ? ring.v[c.edge] : ring.at(c.edge + 1))) {
      r.edge = c.forward ? (c.edge + n - 1) % n : (c.edge + 1) % n;
      go_on_at_vertex(r, edge_end(c));
    }
    return r;
  }

  // Along the ring from the cursor to the point x on it.
  // False when x is not met within one loop of the boundary (a broken invariant: x was found
  // on this boundary).
  bool walk_to(Cursor c, const CPoint& x) {
    if (c.at == x) return true;
    for (std::size_t steps = 0; steps <= 2 * w_.vertex_count() + 2; ++steps) {
      const CPoint end = edge_end(c);
      if (on_piece(c.at, end, x)) {
        add_point(x);
        return true;
      }
      add_point(end);
      step(c);
    }
    return false;
  }

  // Coming to the hit point h along a piece ending at `end`: is this the way round back to
  // where the walk left h? Where obstacles meet at h the walk passes h once per free wedge
  // there, and only the pass that goes on along the edge it started with closes the loop.
  bool back_at_hit(const Cursor& c, const CPoint& end, const CPoint& h, const Cursor& from_h) const {
    if (end != h || !w_.occurrences(h)) return true;
    Cursor next = c;
    next_edge(next);
    return next.ring == from_h.ring && next.edge == from_h.edge;
  }

  std::optional<CPoint> fail_leave(const std::string& why) {
    result_.status = PathStatus::no_path;
    result_.reason = why;
    return std::nullopt;
  }

  const World& w_;
  const CPoint start_, goal_;
  const BugOptions options_;
  BugResult result_;
  std::vector<CPoint> exact_trace_;
  std::vector<detail::RootTerm> trace_terms_;  // the exact squared length of every trace segment
  std::vector<std::size_t> met_;  // obstacles met, in order
  std::map<std::size_t, int> crossings_;
};

}  // namespace

BugResult detail::walk_bug(const BugWorld& world, const CPoint& start, const CPoint& goal, const BugOptions& options) {
  return Run(world, start, goal, options).go();
}

BugResult run_bug(const Scene& scene_in, const ExactPoint2& start, const ExactPoint2& goal, const BugOptions& options) {
  Scene scene = scene_in;
  scene.start = Placement{start, {}};
  scene.goal = Placement{goal, {}};
  scene = detail::with_workspace(scene);
  BugResult refused;
  refused.distance = std::hypot(goal.approx().x() - start.approx().x(), goal.approx().y() - start.approx().y());
  for (const auto& [p, is_start] : {std::pair{&start, true}, std::pair{&goal, false}}) {
    std::size_t index = 0;
    const PlacementProblem problem = check_placement(scene, *p, &index);
    if (problem == PlacementProblem::none) continue;
    refused.status = problem == PlacementProblem::inside_obstacle ? (is_start ? PathStatus::start_blocked : PathStatus::goal_blocked)
                                                                  : (is_start ? PathStatus::start_outside : PathStatus::goal_outside);
    refused.reason = *detail::placement_error(scene, Placement{*p, {}}, is_start ? "start" : "goal");
    return refused;
  }
  const Region free = free_space(scene, Polygon{});
  const detail::Boundary boundary(free);
  // Free of every obstacle's interior, yet inside the union of obstacles that share an edge
  // there (the robot would be in the solid).
  for (const auto& [p, is_start] : {std::pair{&start, true}, std::pair{&goal, false}}) {
    if (boundary.locate(detail::to_cgal(*p)).free()) continue;
    refused.status = is_start ? PathStatus::start_blocked : PathStatus::goal_blocked;
    refused.reason = std::string(is_start ? "start" : "goal") + " (" + p->x.to_string() + ", " + p->y.to_string() +
                     ") is where obstacles meet along an edge, inside their union";
    return refused;
  }
  const World world(boundary, free);
  return detail::walk_bug(world, detail::to_cgal(start), detail::to_cgal(goal), options);
}

}  // namespace cspace
