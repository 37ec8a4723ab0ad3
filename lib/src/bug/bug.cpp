// SPDX-License-Identifier: MIT
// Bug 1 and Bug 2 on the exact boundary of the free region.
#include <cspace/bug.hpp>
#include <cspace/error.hpp>
#include <cspace/minkowski.hpp>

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

constexpr std::size_t kMaxEvents = 100000;  // a guard: both algorithms end long before

double length(const CPoint& a, const CPoint& b) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))); }
Point2 approx(const CPoint& p) { return detail::to_point2(p); }

// A boundary loop of the free region, the region on its left going forward.
struct Ring {
  std::vector<CPoint> v;
  double perimeter = 0;
  std::size_t obstacle = 0;  // the connected piece of the outside it bounds
  std::size_t size() const { return v.size(); }
  const CPoint& at(std::size_t i) const { return v[i % v.size()]; }
};

// Where the boundary passes through a point: the neighbours before and after it on a ring
// (for a point inside an edge, that edge's ends).
struct Wedge {
  std::size_t ring;
  std::size_t index;  // vertex index, or the edge's first vertex
  bool on_edge;
  CPoint prev, next;
};

class World {
 public:
  explicit World(const Region& free) : free_(free) {
    for (const auto& p : free.impl().polygons) {
      add(p.outer_boundary());
      for (auto h = p.holes_begin(); h != p.holes_end(); ++h) add(*h);
    }
    find_shared_points();
    // Obstacles, for the bounds: the connected pieces of the outside of the free region (an
    // obstacle touching the bounds is one piece with everything beyond them). Each ring bounds
    // exactly one piece; its perimeter is the length of all its rings.
    if (rings_.empty() || rings_apart()) return;
    CGAL::Bbox_2 box = rings_.front().v.front().bbox();
    for (const Ring& r : rings_) {
      for (const CPoint& v : r.v) box += v.bbox();
    }
    const ExactBox2 big{{Decimal::from_double(std::floor(box.xmin()) - 1), Decimal::from_double(std::floor(box.ymin()) - 1)},
                        {Decimal::from_double(std::ceil(box.xmax()) + 1), Decimal::from_double(std::ceil(box.ymax()) + 1)}};
    const Region outside = Region::box(big).subtracted(free);
    const auto& pieces = outside.impl().polygons;
    obstacle_perimeters_.assign(pieces.size(), 0.0);
    for (Ring& r : rings_) {
      const CPoint probe = CGAL::midpoint(r.v[0], r.v[1]);
      for (std::size_t k = 0; k < pieces.size(); ++k) {
        bool on = pieces[k].outer_boundary().bounded_side(probe) == CGAL::ON_BOUNDARY;
        for (auto h = pieces[k].holes_begin(); h != pieces[k].holes_end() && !on; ++h) {
          on = h->bounded_side(probe) == CGAL::ON_BOUNDARY;
        }
        if (on) {
          r.obstacle = k;
          obstacle_perimeters_[k] += r.perimeter;
          break;
        }
      }
    }
  }

  const std::vector<Ring>& rings() const { return rings_; }

  // The common case without a Boolean operation (CGAL's difference is slow for a hole with very
  // many concavities): a free region of one polygon whose rings share no point. The rings of a
  // region meet only at vertices of both (its polygons come from an arrangement, or have disjoint
  // holes), so then the outside has one piece beyond the outer boundary and one inside each hole.
  bool rings_apart() {
    if (free_.impl().polygons.size() != 1 || !shared_.empty()) return false;
    obstacle_perimeters_.clear();
    for (std::size_t r = 0; r < rings_.size(); ++r) {
      rings_[r].obstacle = r;
      obstacle_perimeters_.push_back(rings_[r].perimeter);
    }
    return true;
  }
  double obstacle_perimeter(std::size_t k) const { return obstacle_perimeters_[k]; }

  // Where the boundary passes through a point more than once (obstacles meeting at a vertex):
  // its occurrences as (ring, vertex index); null at every other point.
  const std::vector<std::pair<std::size_t, std::size_t>>* occurrences(const CPoint& p) const {
    const auto it = shared_.find(p);
    return it == shared_.end() ? nullptr : &it->second;
  }
  std::size_t vertex_count() const { return vertex_count_; }

  // In the closed free region?
  bool contains(const CPoint& q) const {
    for (const auto& p : free_.impl().polygons) {
      if (p.outer_boundary().bounded_side(q) == CGAL::ON_UNBOUNDED_SIDE) continue;
      bool in_hole = false;
      for (auto h = p.holes_begin(); h != p.holes_end() && !in_hole; ++h) {
        in_hole = h->bounded_side(q) == CGAL::ON_BOUNDED_SIDE;
      }
      if (!in_hole) return true;
    }
    return false;
  }

  // The connected piece of the free region holding q (for the reachability oracle), or -1.
  int component(const CPoint& q) const {
    int i = 0;
    for (const auto& p : free_.impl().polygons) {
      bool in = p.outer_boundary().bounded_side(q) != CGAL::ON_UNBOUNDED_SIDE;
      for (auto h = p.holes_begin(); h != p.holes_end() && in; ++h) in = h->bounded_side(q) != CGAL::ON_BOUNDED_SIDE;
      if (in) return i;
      ++i;
    }
    return -1;
  }

  std::vector<Wedge> wedges(const CPoint& q) const {
    std::vector<Wedge> out;
    for (std::size_t r = 0; r < rings_.size(); ++r) {
      const Ring& ring = rings_[r];
      const std::size_t n = ring.size();
      for (std::size_t i = 0; i < n; ++i) {
        const CPoint& a = ring.v[i];
        const CPoint& b = ring.at(i + 1);
        if (a == q) out.push_back({r, i, false, ring.at(i + n - 1), b});
        else if (CGAL::collinear(a, q, b) && CGAL::collinear_are_strictly_ordered_along_line(a, q, b)) {
          out.push_back({r, i, true, a, b});
        }
      }
    }
    return out;
  }

  // Does the direction from q towards `toward` point strictly into the outside of the free
  // region through wedge w? (The outside runs counter-clockwise from prev - q to next - q.)
  static bool into_outside(const CPoint& q, const Wedge& w, const CPoint& toward) {
    const CGAL::Orientation ab = CGAL::orientation(q, w.prev, w.next);
    const bool ad = CGAL::orientation(q, w.prev, toward) == CGAL::LEFT_TURN;
    const bool db = CGAL::orientation(q, toward, w.next) == CGAL::LEFT_TURN;
    if (ab == CGAL::LEFT_TURN) return ad && db;
    if (ab == CGAL::RIGHT_TURN) return ad || db;
    return ad;
  }
  bool blocked(const CPoint& q, const CPoint& toward) const {
    for (const Wedge& w : wedges(q)) {
      if (into_outside(q, w, toward)) return true;
    }
    return false;
  }

  // Points where segment a-b meets the boundary, with a and b, sorted from a.
  std::vector<CPoint> breakpoints(const CPoint& a, const CPoint& b) const {
    std::vector<CPoint> pts{a, b};
    const CSegment s(a, b);
    const CGAL::Bbox_2 box = s.bbox();
    for (const Ring& ring : rings_) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const CSegment e(ring.v[i], ring.at(i + 1));
        if (!CGAL::do_overlap(box, e.bbox()) || !CGAL::do_intersect(s, e)) continue;
        const auto x = CGAL::intersection(s, e);
        if (const CPoint* p = boost::get<CPoint>(&*x)) pts.push_back(*p);
        else if (const CSegment* t = boost::get<CSegment>(&*x)) {
          pts.push_back(t->source());
          pts.push_back(t->target());
        }
      }
    }
    std::sort(pts.begin(), pts.end(), [&](const CPoint& p, const CPoint& q) {
      return CGAL::compare_distance_to_point(a, p, q) == CGAL::SMALLER;
    });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    return pts;
  }

 private:
  void find_shared_points() {
    struct Occurrence {
      const CPoint* p;
      std::size_t ring, index;
    };
    std::vector<Occurrence> all;
    for (std::size_t r = 0; r < rings_.size(); ++r) {
      for (std::size_t i = 0; i < rings_[r].size(); ++i) all.push_back({&rings_[r].v[i], r, i});
    }
    vertex_count_ = all.size();
    std::sort(all.begin(), all.end(), [](const Occurrence& a, const Occurrence& b) {
      return CGAL::compare_xy(*a.p, *b.p) == CGAL::SMALLER;
    });
    for (std::size_t i = 0; i < all.size();) {
      std::size_t j = i + 1;
      while (j < all.size() && *all[j].p == *all[i].p) ++j;
      if (j - i > 1) {
        auto& list = shared_[*all[i].p];
        for (std::size_t k = i; k < j; ++k) list.emplace_back(all[k].ring, all[k].index);
      }
      i = j;
    }
  }

  void add(const CPolygon& p) {
    Ring r;
    r.v.assign(p.vertices_begin(), p.vertices_end());
    for (std::size_t i = 0; i < r.size(); ++i) r.perimeter += length(r.v[i], r.at(i + 1));
    rings_.push_back(std::move(r));
  }

  const Region& free_;
  std::vector<Ring> rings_;
  std::vector<double> obstacle_perimeters_;
  std::map<CPoint, std::vector<std::pair<std::size_t, std::size_t>>, detail::Kernel::Less_xy_2> shared_;
  std::size_t vertex_count_ = 0;
};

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
    result_.distance = length(start_, goal_);
    count_crossings();
    CPoint q = start_;
    add_point(q);
    for (std::size_t events = 0;; ++events) {
      if (events > kMaxEvents) return fail("stopped after " + std::to_string(kMaxEvents) + " boundary contacts");
      const std::optional<CPoint> hit = move_to_goal(q);
      if (!hit) {
        result_.status = PathStatus::found;
        break;
      }
      const CPoint h = *hit;
      result_.hits.push_back(approx(h));
      const std::optional<Cursor> c = start_following(h);
      if (!c) return fail("no boundary to follow at the hit point");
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
  BugResult fail(const std::string& why) {
    result_.status = PathStatus::no_path;
    result_.reason = why;
    finish();
    return result_;
  }

  void finish() {
    double bound = result_.distance;
    for (std::size_t k = 0; k < met_.size(); ++k) {
      const double p = w_.obstacle_perimeter(met_[k]);
      result_.perimeters.push_back(p);
      const int n = crossings_.count(met_[k]) ? crossings_.at(met_[k]) : 0;
      result_.crossings.push_back(n);
      bound += options_.algorithm == BugAlgorithm::bug1 ? 1.5 * p : 0.5 * n * p;
    }
    result_.bound = bound;
    result_.bound_holds = result_.length <= bound * (1 + 1e-12) + 1e-12;
  }

  void add_point(const CPoint& p) {
    if (!exact_trace_.empty()) {
      if (exact_trace_.back() == p) return;
      result_.length += length(exact_trace_.back(), p);
    }
    exact_trace_.push_back(p);
    result_.trace.push_back(approx(p));
  }

  void met(std::size_t obstacle) {
    if (std::find(met_.begin(), met_.end(), obstacle) == met_.end()) met_.push_back(obstacle);
  }

  // n_i: how often the m-line passes between the free region and obstacle i's outside.
  void count_crossings() {
    const std::vector<CPoint> pts = w_.breakpoints(start_, goal_);
    auto outside = [&](std::size_t k) { return !w_.contains(CGAL::midpoint(pts[k], pts[k + 1])); };
    for (std::size_t k = 1; k + 1 < pts.size(); ++k) {
      if (outside(k - 1) == outside(k)) continue;
      const std::vector<Wedge> ws = w_.wedges(pts[k]);
      if (!ws.empty()) ++crossings_[w_.rings()[ws.front().ring].obstacle];
    }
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
      if (steps > 4 * w_.vertex_count() + 4) return fail_leave("lost the way round the obstacle");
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
    if (!walk_to(back, best)) return fail_leave("lost the way back to the boundary point closest to the goal");
    if (w_.blocked(best, goal_)) {
      return fail_leave("Bug 1: the goal direction is blocked at the boundary point closest to the goal");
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
      if (steps > 4 * w_.vertex_count() + 4) return fail_leave("lost the way round the obstacle");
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
          return fail_leave("Bug 2: back at the hit point without a way to leave");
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
  std::vector<std::size_t> met_;  // obstacles met, in order
  std::map<std::size_t, int> crossings_;
};

}  // namespace

BugResult run_bug(const Scene& scene_in, const ExactPoint2& start, const ExactPoint2& goal, const BugOptions& options) {
  Scene scene = scene_in;
  scene.start = Placement{start, {}};
  scene.goal = Placement{goal, {}};
  scene = detail::with_workspace(scene);
  for (const auto& [p, what] : {std::pair{&start, "start"}, std::pair{&goal, "goal"}}) {
    if (auto message = detail::placement_error(scene, Placement{*p, {}}, what)) throw InvalidArgument(*message);
  }
  const Region free = free_space(scene, Polygon{});
  const World world(free);
  return Run(world, detail::to_cgal(start), detail::to_cgal(goal), options).go();
}

}  // namespace cspace
