// SPDX-License-Identifier: MIT
// Exact visibility predicates, the naive O(n) test and Lee's rotational sweep.
#include "visibility/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

namespace cspace::detail::vis {
namespace {

constexpr double kU = 1.1102230246251565e-16;  // unit roundoff, 2^-53

}  // namespace

Geometry::Geometry(const std::vector<Node>& base, const std::vector<Edge>& edges, const std::vector<Node>& extra,
                   bool closed_pinches)
    : base_(base), edges_(edges), extra_(extra), base_data_(base.data()), extra_data_(extra.data()),
      base_count_(static_cast<int>(base.size())), closed_pinches_(closed_pinches) {
  // A static filter: with every |coordinate| <= m and every coordinate error <= err, each
  // difference is within e = 2 err + 4 u m of its exact value and at most 2 m + e in size, so
  // the determinant is within 4 e (2 m + e) + 8 u (2 m + e)² of the exact one.
  double m = 0, err = 0;
  xy_.reserve(base.size() + extra.size());
  for (const auto* nodes : {&base, &extra}) {
    for (const Node& n : *nodes) {
      m = std::max({m, std::fabs(n.x), std::fabs(n.y)});
      err = std::max(err, n.err);
      xy_.push_back({n.x, n.y});
    }
  }
  edge_xy_.reserve(edges.size());
  for (const Edge& edge : edges) {
    edge_xy_.push_back({xy_[static_cast<std::size_t>(edge.a)].x, xy_[static_cast<std::size_t>(edge.a)].y,
                        xy_[static_cast<std::size_t>(edge.b)].x, xy_[static_cast<std::size_t>(edge.b)].y});
  }
  // A geometry without edges (compute_turns needs only the points) has no incidences.
  incidence_start_.assign(1, 0);
  for (int v = 0; v < static_cast<int>(xy_.size()); ++v) {
    if (!edges.empty()) {
      for (int e : node(v).edges) {
        const Edge& edge = edges[static_cast<std::size_t>(e)];
        incidence_.push_back({e, edge.a == v ? edge.b : edge.a});
      }
    }
    incidence_start_.push_back(incidence_.size());
  }
  const double e = 2 * err + 4 * kU * m;
  const double d = 2 * m + e;
  orientation_bound_ = 2 * (4 * e * d + 8 * kU * d * d);  // twice, for safety
  coordinate_bound_ = 2 * err;
  // Compact copies of what the sweeps read per target (the nodes themselves are large and
  // scattered: at a few thousand vertices they no longer fit in cache).
  doubles_exact_.reserve(xy_.size());
  wedge_start_.assign(1, 0);
  for (int v = 0; v < static_cast<int>(xy_.size()); ++v) {
    const Node& n = node(v);
    doubles_exact_.push_back(n.doubles_exact ? 1 : 0);
    for (std::size_t i = 0; i < n.wedges.size(); ++i) {
      const auto [prev, next] = n.wedges[i];
      const int turn = n.turns.size() == n.wedges.size() ? n.turns[i] : orientation(v, prev, next);
      wedge_.push_back({prev, next, turn});
    }
    wedge_start_.push_back(wedge_.size());
  }
}

int Geometry::exact_orientation_of(int i, int j, int k, const XY& a, const XY& b, const XY& c) const {
  const bool doubles = doubles_exact_[static_cast<std::size_t>(i)] && doubles_exact_[static_cast<std::size_t>(j)] &&
                       doubles_exact_[static_cast<std::size_t>(k)];
  const bool same_x = a.x == b.x && b.x == c.x, same_y = a.y == b.y && b.y == c.y;
  if (doubles && (same_x || same_y)) return 0;
  const Node& na = node(i);
  const Node& nb = node(j);
  const Node& nc = node(k);
  if (same_x || same_y) {
    thread_local ExactNode scratch[3];
    const ExactNode& ra = with_rationals(na, scratch[0]);
    const ExactNode& rb = with_rationals(nb, scratch[1]);
    const ExactNode& rc = with_rationals(nc, scratch[2]);
    if (same_x && ra.qx == rb.qx && rb.qx == rc.qx) return 0;
    if (same_y && ra.qy == rb.qy && rb.qy == rc.qy) return 0;
  }
  return exact_orientation(na, nb, nc);
}

int Geometry::compare_xy(int i, int j) const {
  if (i == j) return 0;
  const XY& a = xy_[static_cast<std::size_t>(i)];
  const XY& b = xy_[static_cast<std::size_t>(j)];
  if (a.x + coordinate_bound_ < b.x) return -1;
  if (a.x > b.x + coordinate_bound_) return 1;
  return exact_compare_xy(node(i), node(j));
}

bool Geometry::strictly_between(int p, int v, int q) const {
  if (orientation(p, v, q) != 0) return false;
  const int pv = compare_xy(p, v);
  return pv != 0 && pv == compare_xy(v, q);
}

bool Geometry::enters_exterior(int v, int toward) const {
  for (const Wedge* w = wedges_begin(v); w != wedges_end(v); ++w) {
    const int prev = w->prev, next = w->next;
    // The exterior wedge at v runs counter-clockwise from A = prev - v to B = next - v.
    const int ab = w->turn;
    const int ad = orientation(v, prev, toward);
    const int db = orientation(v, toward, next);
    const bool inside = ab > 0 ? (ad > 0 && db > 0)                   // convex exterior corner
                        : ab < 0 ? (ad > 0 || db > 0)                 // reflex exterior corner
                                 : ad > 0;                            // straight: a half-plane
    if (inside) return true;
  }
  return false;
}

bool Geometry::crosses_pinch(int v, int a, int b) const {
  if (wedges_end(v) - wedges_begin(v) < 2) return false;
  int sides = 0;  // bit 0: a wedge on the left of a -> b, bit 1: one on the right
  auto side = [&](int p) { return orientation(a, b, p); };
  auto ahead = [&](int p) { return compare_xy(v, p) != compare_xy(v, a); };  // not on a's side of v
  for (const Wedge* w = wedges_begin(v); w != wedges_end(v); ++w) sides |= wedge_side(w->prev, w->next, side, ahead) > 0 ? 1 : 2;
  return sides == 3;
}

int Geometry::sector_of(int v, int u) const {
  const Wedge* first = wedges_begin(v);
  const std::ptrdiff_t count = wedges_end(v) - first;
  if (count < 2) return 0;
  // Clockwise angle from the direction v -> u, as (class, ray): 0 for the direction itself,
  // 1 right of it, 2 opposite, 3 left of it; within a class, a ray clockwise of another is later.
  auto cls = [&](int r) {
    const int o = orientation(v, u, r);
    if (o < 0) return 1;
    if (o > 0) return 3;
    return compare_xy(v, u) == compare_xy(v, r) ? 0 : 2;
  };
  int best = 0;
  int best_cls = cls(first[0].next);
  for (std::ptrdiff_t i = 1; i < count; ++i) {
    const int c = cls(first[i].next);
    if (c < best_cls || (c == best_cls && (c == 1 || c == 3) && orientation(v, first[best].next, first[i].next) > 0)) {
      best = static_cast<int>(i);
      best_cls = c;
    }
  }
  return best;
}

bool Geometry::is_convex_corner(int v) const {
  for (const Wedge* w = wedges_begin(v); w != wedges_end(v); ++w) {
    if (w->turn > 0) return true;
  }
  return false;
}

bool Geometry::tangent_at(int v, int u) const {
  for (const Wedge* w = wedges_begin(v); w != wedges_end(v); ++w) {
    if (w->turn <= 0) continue;
    if (orientation(u, v, w->prev) * orientation(u, v, w->next) >= 0) return true;
  }
  return false;
}

bool visible_naive(const Geometry& g, int p, int q) {
  if (g.compare_xy(p, q) == 0) return true;
  if (g.enters_exterior(p, q) || g.enters_exterior(q, p)) return false;
  // Boundary vertices inside the segment: the segment must not turn into the exterior there.
  for (int v = 0; v < g.base_size(); ++v) {
    if (!g.strictly_between(p, v, q)) continue;
    if (g.enters_exterior(v, p) || g.enters_exterior(v, q)) return false;
    if (g.closed_pinches() && g.crosses_pinch(v, p, q)) return false;
  }
  for (const Edge& e : g.edges()) {
    // Edges touching the segment only at a vertex are settled by that vertex's wedges.
    if (g.compare_xy(e.a, p) == 0 || g.compare_xy(e.b, p) == 0 || g.compare_xy(e.a, q) == 0 ||
        g.compare_xy(e.b, q) == 0) {
      continue;
    }
    if (g.strictly_between(p, e.a, q) || g.strictly_between(p, e.b, q)) continue;
    // An edge containing p or q inside it is p's or q's own wedge.
    if (g.strictly_between(e.a, p, e.b) || g.strictly_between(e.a, q, e.b)) continue;
    // What is left can meet the segment only by crossing it.
    const int s1 = g.orientation(p, q, e.a), s2 = g.orientation(p, q, e.b);
    const int t1 = g.orientation(e.a, e.b, p), t2 = g.orientation(e.a, e.b, q);
    if (s1 * s2 < 0 && t1 * t2 < 0) return false;
  }
  return true;
}

std::vector<char> edges_through(const Geometry& g, int p) {
  std::vector<char> excluded(g.edges().size(), 0);
  if (p < g.base_size()) {
    // A boundary vertex: the region's boundary has no vertex inside another edge (the
    // arrangement behind the union splits edges at every vertex), so only its own edges.
    for (int e : g.node(p).edges) excluded[static_cast<std::size_t>(e)] = 1;
    return excluded;
  }
  for (std::size_t i = 0; i < g.edges().size(); ++i) {
    const Edge& e = g.edges()[i];
    excluded[i] = g.compare_xy(e.a, p) == 0 || g.compare_xy(e.b, p) == 0 || g.strictly_between(e.a, p, e.b);
  }
  return excluded;
}

namespace {

// A direction at the source p: towards `node` (sign +1) or away from it (sign -1).
struct Direction {
  int node;
  int sign;
};

class ArcSweep;

// An active edge in the sweep's balanced tree, nearest to p first. The edge id is mutable: when
// one edge ends where the next begins (a boundary chain going on), the new edge takes the old
// one's place, which keeps the order.
struct Slot {
  mutable int edge;
};
// A point on the current ray, as a search key: edges that meet the ray before it or pass through
// it come first.
struct RayPoint {
  int node;
};
// An edge starting at `node` on the current ray, as a search key for its insertion.
struct Insertion {
  int node, edge;
};
inline int edge_of(int e) { return e; }
inline int edge_of(const Slot& s) { return s.edge; }

// The order of the active edges along the current ray (Lee's sweep keeps them in a balanced
// search tree, so every event costs O(log n) however many edges cross the ray).
struct ActiveOrder {
  using is_transparent = void;
  ArcSweep* sweep;
  bool operator()(const Slot& a, const Slot& b) const;
  bool operator()(const Slot& a, const RayPoint& x) const;
  bool operator()(const Slot& a, const Insertion& x) const;
};
// Tree nodes come from a free list kept per thread: the sweep inserts and erases millions of
// them, and a general-purpose allocator (even a pool resource) costs more than the tree itself.
class NodeFreeList {
 public:
  void* get(std::size_t bytes) {
    if (slot_ == 0) slot_ = std::max(bytes, sizeof(void*));
    if (bytes > slot_) return ::operator new(bytes);
    if (free_.empty()) {
      blocks_.emplace_back(new char[kBlock * slot_]);
      for (std::size_t i = 0; i < kBlock; ++i) free_.push_back(blocks_.back().get() + i * slot_);
    }
    void* p = free_.back();
    free_.pop_back();
    return p;
  }
  void put(void* p, std::size_t bytes) {
    if (bytes > slot_) ::operator delete(p);
    else free_.push_back(p);
  }

 private:
  static constexpr std::size_t kBlock = 1024;
  std::size_t slot_ = 0;
  std::vector<void*> free_;
  std::vector<std::unique_ptr<char[]>> blocks_;
};

template <class T>
struct NodeAllocator {
  using value_type = T;
  NodeFreeList* list;
  explicit NodeAllocator(NodeFreeList* l) : list(l) {}
  template <class U>
  NodeAllocator(const NodeAllocator<U>& o) : list(o.list) {}  // NOLINT(google-explicit-constructor): rebinding
  T* allocate(std::size_t n) {
    return static_cast<T*>(n == 1 ? list->get(sizeof(T)) : ::operator new(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) {
    if (n == 1) list->put(p, sizeof(T));
    else ::operator delete(p);
  }
  template <class U>
  bool operator==(const NodeAllocator<U>& o) const { return list == o.list; }
  template <class U>
  bool operator!=(const NodeAllocator<U>& o) const { return list != o.list; }
};

using ActiveSet = std::set<Slot, ActiveOrder, NodeAllocator<Slot>>;

// Buffers reused from one sweep to the next on the same thread (no allocation per source).
struct Scratch {
  std::vector<int> targets, order, small;
  struct Keyed {
    double key;
    float distance;  // ties of the key by distance (a float suffices: the exact pass repairs)
    int node;
    bool operator<(const Keyed& o) const { return key < o.key || (key == o.key && distance < o.distance); }
  };
  std::vector<Keyed> keyed;
  std::vector<char> half, is_active;
  std::vector<signed char> side_of_p;
  std::vector<ActiveSet::iterator> where;  // per edge, its slot while active
  NodeFreeList nodes;  // tree nodes, reused from sweep to sweep
  std::vector<std::pair<double, int>> crossing;  // edges across the start ray, by distance
};

// One sweep over the closed arc from `from` counter-clockwise to `to` (the whole circle when
// `full`), deciding visibility for the targets in it.
class ArcSweep {
 public:
  ArcSweep(const Geometry& g, int p, const std::vector<char>& excluded, std::vector<char>& visible,
           const std::vector<int>& targets, Scratch& scratch)
      : g_(g), p_(p), excluded_(excluded), visible_(visible), targets_(targets), half_(scratch.half),
        side_of_p_(scratch.side_of_p), is_active_(scratch.is_active), where_(scratch.where),
        small_(scratch.small), tree_(ActiveOrder{this}, NodeAllocator<Slot>(&scratch.nodes)), crossing_(scratch.crossing), order_(scratch.order), keyed_(scratch.keyed) {
    side_of_p_.assign(g.edges().size(), 2);
    is_active_.assign(g.edges().size(), 0);
    where_.resize(g.edges().size());
  }

  // Sweeps the closed arc from `from` counter-clockwise to `to` (or the whole circle). With
  // `reuse_opposite`, the previous run started at the opposite direction, so each point's half
  // is simply the other one (the halves of d and -d are complements), and no arithmetic is
  // needed to classify the points again. `in_free_directions`: the arc lies inside p's free
  // directions, so no target there can point into p's own obstacle.
  void run(Direction from, Direction to, bool full, bool reuse_opposite = false, bool in_free_directions = false) {
    from_ = from;
    in_free_directions_ = in_free_directions;
    if (!reuse_opposite) half_.assign(static_cast<std::size_t>(g_.size()), 0);
    std::vector<int>& order = order_;
    order.clear();
    const int to_half = half_of(to);
    for (int w : targets_) {
      const int h = reuse_opposite ? 1 - half_[static_cast<std::size_t>(w)] : half_of({w, 1});
      half_[static_cast<std::size_t>(w)] = static_cast<char>(h);
      // Keep w unless its direction is strictly after `to`.
      if (full || h < to_half || (h == to_half && turn(to, {w, 1}) <= 0)) order.push_back(w);
    }
    sort_by_angle(order);
    small_.clear();
    tree_.clear();
    use_tree_ = false;
    std::fill(is_active_.begin(), is_active_.end(), 0);
    // Active at the start: edges whose counter-clockwise span runs across the start ray.
    crossing_.clear();
    const Geometry::XY& o = g_.xy(p_);
    const Geometry::XY& r = g_.xy(from_.node);
    const double rx = from_.sign * (r.x - o.x), ry = from_.sign * (r.y - o.y);
    for (std::size_t i = 0; i < g_.edges().size(); ++i) {
      if (excluded_[i]) continue;
      const Edge& e = g_.edges()[i];
      // Both ends in one half: the edge cannot cross the start ray (most edges, no arithmetic).
      if (half_[static_cast<std::size_t>(e.a)] == half_[static_cast<std::size_t>(e.b)]) continue;
      const int turn = g_.orientation(p_, e.a, e.b);
      if (turn == 0) continue;  // radial: never crosses a ray
      const int cw = turn > 0 ? e.a : e.b, ccw = turn > 0 ? e.b : e.a;
      if (half_[static_cast<std::size_t>(cw)] == 1 && half_[static_cast<std::size_t>(ccw)] == 0) {
        // Where the edge meets the ray p + t r, in doubles: only a guess at the order.
        const Geometry::XY& a = g_.xy(e.a);
        const Geometry::XY& b = g_.xy(e.b);
        const double ex = b.x - a.x, ey = b.y - a.y;
        const double t = ((a.x - o.x) * ey - (a.y - o.y) * ex) / (rx * ey - ry * ex);
        crossing_.emplace_back(std::isfinite(t) ? t : 0.0, static_cast<int>(i));
      }
    }
    // Inserted nearest first, each hinted at the end: where the guess is right (almost always)
    // an insertion costs one exact comparison, and where it is wrong the tree still puts the
    // edge in its exact place, so the order is exact either way.
    std::sort(crossing_.begin(), crossing_.end());
    if (crossing_.size() > kSmallActive) use_tree_ = true;
    for (const auto& [t, e] : crossing_) {
      is_active_[static_cast<std::size_t>(e)] = 1;
      if (use_tree_) where_[static_cast<std::size_t>(e)] = tree_.emplace_hint(tree_.end(), Slot{e});
      else insert_small(e);
    }
    int previous = -1;
    for (int w : order) {
      decide(w, previous);
      advance_past(w);
      previous = w;
    }
  }

 private:
  // Orientation of direction d against direction e at p.
  int turn(Direction d, Direction e) const { return d.sign * e.sign * g_.orientation(p_, d.node, e.node); }
  // Do two collinear directions point the same way?
  bool same_way(Direction d, Direction e) const {
    const bool same_side = g_.compare_xy(p_, d.node) == g_.compare_xy(p_, e.node);
    return (d.sign * e.sign > 0) == same_side;
  }
  // 0 for directions in [from, from + 180°), 1 for the rest.
  int half_of(Direction d) const {
    const int o = turn(from_, d);
    return o > 0 || (o == 0 && same_way(from_, d)) ? 0 : 1;
  }
  bool before(int a, int b) const {
    const char ha = half_[static_cast<std::size_t>(a)], hb = half_[static_cast<std::size_t>(b)];
    if (ha != hb) return ha < hb;
    const int o = g_.orientation(p_, a, b);
    if (o != 0) return o > 0;
    return g_.compare_xy(p_, a) == g_.compare_xy(a, b);  // same ray: the nearer one first
  }

  // Sort by a double pseudo-angle measured from `from` (ties by distance, so points on one ray
  // come nearly in order), then let an exact insertion pass repair the near-ties the doubles got
  // wrong: O(n log n) double work plus O(n + inversions) exact.
  void sort_by_angle(std::vector<int>& order) {
    const Geometry::XY& o = g_.xy(p_);
    const Geometry::XY& r = g_.xy(from_.node);
    const double rx = from_.sign * (r.x - o.x), ry = from_.sign * (r.y - o.y);
    std::vector<Scratch::Keyed>& keyed = keyed_;
    keyed.clear();
    for (int w : order) {
      const double dx = g_.xy(w).x - o.x, dy = g_.xy(w).y - o.y;
      const double x = dx * rx + dy * ry, y = dy * rx - dx * ry;  // rotated so `from` is +x
      double key = y >= 0 ? (x >= 0 ? y / (x + y) : 1 - x / (y - x)) : (x < 0 ? 2 - y / (-x - y) : 3 + x / (x - y));
      if (!std::isfinite(key)) key = 0;
      const bool first_half = half_[static_cast<std::size_t>(w)] == 0;
      if (first_half && key > 3) key -= 4;
      if (!first_half && key < 1) key += 4;
      keyed.push_back({key, static_cast<float>(dx * dx + dy * dy), w});
    }
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].node;
    for (std::size_t i = 1; i < order.size(); ++i) {
      const int w = order[i];
      std::size_t j = i;
      while (j > 0 && before(w, order[j - 1])) {
        order[j] = order[j - 1];
        --j;
      }
      order[j] = w;
    }
  }

  int p_side(int e) {
    signed char& s = side_of_p_[static_cast<std::size_t>(e)];
    if (s == 2) s = static_cast<signed char>(g_.side(e, p_));
    return s;
  }

  // Edges that do not cross keep one order along every ray that meets both, decided by which
  // side of one edge's line the other and p lie on (the painter's test).
  bool in_front(int e1, int e2) {
    if (e1 == e2) return false;
    const Edge& s = g_.edges()[static_cast<std::size_t>(e1)];
    const Edge& t = g_.edges()[static_cast<std::size_t>(e2)];
    const int ta = g_.side(e1, t.a), tb = g_.side(e1, t.b);
    if (ta == 0 && tb == 0) return e1 < e2;  // collinear edges are never active together
    if (ta * tb >= 0) return (ta != 0 ? ta : tb) != p_side(e1);  // t beyond s's line
    const int sa = g_.side(e2, s.a), sb = g_.side(e2, s.b);
    return (sa != 0 ? sa : sb) == p_side(e2);  // s on p's side of t's line
  }

  // The active edges, nearest first. While few edges cross the ray (the usual case) they sit in
  // a sorted vector, which beats a tree at that size; once more than kSmallActive are active the
  // sweep moves them into a balanced tree for the rest of the arc, so an event never costs more
  // than O(log n), however many edges cross every ray (combs, spirals).
  static constexpr std::size_t kSmallActive = 32;

  void to_tree() {
    for (int e : small_) where_[static_cast<std::size_t>(e)] = tree_.emplace_hint(tree_.end(), Slot{e});
    small_.clear();
    use_tree_ = true;
  }
  void insert_small(int e) {
    small_.insert(std::lower_bound(small_.begin(), small_.end(), e, [&](int a, int b) { return in_front(a, b); }), e);
  }
  // Inserting an edge that starts at w on the current ray: edges meeting the ray before w come
  // first; only edges through w (starting there in the same event) need the painter's test.
  void insert_at(int e, int w) {
    is_active_[static_cast<std::size_t>(e)] = 1;
    if (!use_tree_ && small_.size() >= kSmallActive) to_tree();
    const Insertion key{w, e};
    if (use_tree_) {
      where_[static_cast<std::size_t>(e)] = tree_.emplace_hint(tree_.lower_bound(key), Slot{e});
      return;
    }
    small_.insert(std::partition_point(small_.begin(), small_.end(), [&](int f) { return edge_before_insertion(f, key); }), e);
  }
  void erase(int e) {
    is_active_[static_cast<std::size_t>(e)] = 0;
    if (use_tree_) tree_.erase(where_[static_cast<std::size_t>(e)]);
    else small_.erase(std::find(small_.begin(), small_.end(), e));
  }
  // `starting` takes the place of `ending` (they meet where the ray is now).
  void replace(int ending, int starting) {
    is_active_[static_cast<std::size_t>(ending)] = 0;
    is_active_[static_cast<std::size_t>(starting)] = 1;
    if (use_tree_) {
      const auto slot = where_[static_cast<std::size_t>(ending)];
      slot->edge = starting;
      where_[static_cast<std::size_t>(starting)] = slot;
    } else {
      *std::find(small_.begin(), small_.end(), ending) = starting;
    }
  }

 public:
  // The orders ActiveOrder compares by.
  bool edge_before_edge(int a, int b) { return in_front(a, b); }
  // Does edge f meet the current ray (through x) before x, or pass through x?
  bool edge_before_point(int f, int x) {
    const int o = g_.side(f, x);
    return o == 0 || o != p_side(f);
  }
  bool edge_before_insertion(int f, const Insertion& x) {
    const int o = g_.side(f, x.node);
    return o == 0 ? in_front(f, x.edge) : o != p_side(f);
  }

 private:
  void decide(int w, int previous) {
    visible_[static_cast<std::size_t>(w)] = sees(w, previous);
  }

  // The tests are independent, so the cheap one that rejects most targets (an active edge in
  // front of w) runs before the wedge tests.
  bool sees(int w, int previous) {
    // A query point at a boundary vertex is a second target at the same point, right after it
    // in the order: the same segment, so the same answer (the events at the point have already
    // moved the active edges past it).
    if (previous >= 0 && g_.compare_xy(previous, w) == 0) return visible_[static_cast<std::size_t>(previous)] != 0;
    // The segment starts at p, or at the previous point when that lies on the segment.
    const bool after_previous = previous >= 0 && g_.strictly_between(p_, previous, w);
    if (after_previous && !visible_[static_cast<std::size_t>(previous)]) return false;
    // Edges meeting the ray up to the previous point were settled when it was seen (they do
    // not block it, and those through it are its wedges' business): start after them, so a ray
    // with many points on it costs O(log n) per point, not the number of edges before them.
    bool blocked = false;
    auto scan = [&](auto it, auto end) {
      for (; it != end; ++it) {
        const int e = edge_of(*it);
        const int side_w = g_.side(e, w);
        if (side_w == 0) continue;                  // passes through w: w's wedges decide
        if (side_w != p_side(e)) blocked = true;    // crosses the segment before w
        return;                                     // else it meets the ray beyond w, as do all later
      }
    };
    if (use_tree_) {
      scan(after_previous ? tree_.lower_bound(RayPoint{previous}) : tree_.begin(), tree_.end());
    } else {
      auto first = small_.begin();
      if (after_previous) {
        first = std::partition_point(small_.begin(), small_.end(), [&](int f) { return edge_before_point(f, previous); });
      }
      scan(first, small_.end());
    }
    if (blocked) return false;
    if (exterior_toward_p(w)) return false;
    if (!in_free_directions_ && g_.enters_exterior(p_, w)) return false;
    if (!after_previous) return true;
    if (g_.enters_exterior(previous, w)) return false;
    return !g_.closed_pinches() || !g_.crosses_pinch(previous, p_, w);
  }

  // The ray moves past w: edges ending at w leave, then edges starting at w enter. Only edges
  // with w as an endpoint pass through w, so when one edge ends and one starts there (a chain
  // of the boundary going on), the new edge takes the old one's place in the order.
  // orientation(p, w, x) for the current target w: each is computed once per event and shared
  // by the wedge test at w and the event handling.
  int turn_at(int w, int x) {
    if (turn_of_ != w) turn_of_ = w, turn_count_ = 0;
    for (int i = 0; i < turn_count_; ++i) {
      if (turn_cache_[i].other == x) return turn_cache_[i].sign;
    }
    const int o = g_.orientation(p_, w, x);
    if (turn_count_ < kTurnCache) turn_cache_[turn_count_++] = {x, o};
    return o;
  }
  // enters_exterior(w, p) from those turns: orientation(w, prev, p) = orientation(p, w, prev)
  // and orientation(w, p, next) = −orientation(p, w, next).
  bool exterior_toward_p(int w) {
    for (const Geometry::Wedge* wedge = g_.wedges_begin(w); wedge != g_.wedges_end(w); ++wedge) {
      const int ab = wedge->turn;
      const int ad = turn_at(w, wedge->prev), db = -turn_at(w, wedge->next);
      const bool inside = ab > 0 ? (ad > 0 && db > 0) : ab < 0 ? (ad > 0 || db > 0) : ad > 0;
      if (inside) return true;
    }
    return false;
  }

  void advance_past(int w) {
    const Geometry::Incidence* begin = g_.incident_begin(w);
    const Geometry::Incidence* end = g_.incident_end(w);
    int turns[8];
    const std::ptrdiff_t count = end - begin;
    const bool cached = count <= 8;
    int ending = -1, starting = -1, ends = 0, starts = 0;
    for (std::ptrdiff_t k = 0; k < count; ++k) {
      const int e = begin[k].edge;
      if (excluded_[static_cast<std::size_t>(e)]) continue;
      const int o = turn_at(w, begin[k].other);
      if (cached) turns[k] = o;
      if (o < 0 && is_active_[static_cast<std::size_t>(e)]) ending = e, ++ends;
      if (o > 0 && !is_active_[static_cast<std::size_t>(e)]) starting = e, ++starts;
    }
    if (ends == 1 && starts == 1) {
      replace(ending, starting);
      return;
    }
    for (std::ptrdiff_t k = 0; k < count; ++k) {
      const int e = begin[k].edge;
      if (excluded_[static_cast<std::size_t>(e)]) continue;
      const int o = cached ? turns[k] : g_.orientation(p_, w, begin[k].other);
      if (o < 0 && is_active_[static_cast<std::size_t>(e)]) erase(e);
    }
    if (starts == 2 && use_tree_) {
      // Two edges begin here (an obstacle's corner nearest p): one search places both.
      int pair[2], found = 0;
      for (std::ptrdiff_t k = 0; k < count && found < 2; ++k) {
        const int e = begin[k].edge;
        if (excluded_[static_cast<std::size_t>(e)]) continue;
        const int o = cached ? turns[k] : g_.orientation(p_, w, begin[k].other);
        if (o > 0 && !is_active_[static_cast<std::size_t>(e)]) pair[found++] = e;
      }
      if (!in_front(pair[0], pair[1])) std::swap(pair[0], pair[1]);
      const auto at = tree_.lower_bound(Insertion{w, pair[0]});
      const auto first = tree_.emplace_hint(at, Slot{pair[0]});
      where_[static_cast<std::size_t>(pair[0])] = first;
      where_[static_cast<std::size_t>(pair[1])] = tree_.emplace_hint(std::next(first), Slot{pair[1]});
      is_active_[static_cast<std::size_t>(pair[0])] = is_active_[static_cast<std::size_t>(pair[1])] = 1;
      return;
    }
    for (std::ptrdiff_t k = 0; k < count; ++k) {
      const int e = begin[k].edge;
      if (excluded_[static_cast<std::size_t>(e)]) continue;
      const int o = cached ? turns[k] : g_.orientation(p_, w, begin[k].other);
      if (o > 0 && !is_active_[static_cast<std::size_t>(e)]) insert_at(e, w);
    }
  }

  const Geometry& g_;
  const int p_;
  const std::vector<char>& excluded_;
  std::vector<char>& visible_;
  const std::vector<int>& targets_;
  static constexpr int kTurnCache = 8;
  struct Turn {
    int other, sign;
  };
  Turn turn_cache_[kTurnCache];
  int turn_count_ = 0, turn_of_ = -1;
  Direction from_{0, 1};
  bool in_free_directions_ = false;
  std::vector<char>& half_;
  std::vector<signed char>& side_of_p_;
  std::vector<char>& is_active_;
  std::vector<ActiveSet::iterator>& where_;
  std::vector<int>& small_;
  ActiveSet tree_;
  std::vector<std::pair<double, int>>& crossing_;
  bool use_tree_ = false;
  std::vector<int>& order_;
  std::vector<Scratch::Keyed>& keyed_;
};

bool ActiveOrder::operator()(const Slot& a, const Slot& b) const { return sweep->edge_before_edge(a.edge, b.edge); }
bool ActiveOrder::operator()(const Slot& a, const RayPoint& x) const { return sweep->edge_before_point(a.edge, x.node); }
bool ActiveOrder::operator()(const Slot& a, const Insertion& x) const { return sweep->edge_before_insertion(a.edge, x); }

}  // namespace

void sweep_visibility(const Geometry& g, int p, const std::vector<char>& excluded, std::vector<char>& visible,
                      bool tangent_only) {
  const int n = g.size();
  thread_local Scratch scratch;
  std::vector<int>& targets = scratch.targets;
  targets.clear();
  // Boundary vertices are distinct points, so only query points can coincide with p.
  const bool may_coincide = p >= g.base_size() || g.size() > g.base_size();
  for (int w = 0; w < n; ++w) {
    visible[static_cast<std::size_t>(w)] = 0;
    if (w == p || (may_coincide && g.compare_xy(w, p) == 0)) {
      visible[static_cast<std::size_t>(w)] = w != p;  // the same point sees itself
      continue;
    }
    targets.push_back(w);
  }
  if (targets.empty()) return;
  ArcSweep sweep(g, p, excluded, visible, targets, scratch);
  const Node& source = g.node(p);
  if (source.wedges.size() != 1) {
    // Inside the region, or where the boundary passes more than once: every direction.
    sweep.run({targets.front(), 1}, {targets.front(), 1}, true);
    return;
  }
  // One wedge (prev, next): the free directions run from next counter-clockwise to prev.
  const auto [prev, next] = source.wedges.front();
  if (!tangent_only || g.orientation(p, prev, next) <= 0) {
    sweep.run({next, 1}, {prev, 1}, false, false, true);
    return;
  }
  // Tangent directions at a convex corner: the free directions minus the cone opposite the
  // obstacle's corner, i.e. from next to the extension of prev, and from the extension of next
  // to prev. (Two short sweeps cost less than one that passes over the cone.)
  sweep.run({next, 1}, {prev, -1}, false, false, true);
  sweep.run({next, -1}, {prev, 1}, false, true, true);
}

}  // namespace cspace::detail::vis
