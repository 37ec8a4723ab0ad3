// SPDX-License-Identifier: MIT
// Polyanya's interval search (Cui, Harabor, Grastien, IJCAI 2017) on the triangulated free
// region, with exact predicates.
//
// A search node is a root (the start, or a corner the path bends at) and a cone of directions
// from it that crosses one triangle edge into the triangle beyond (Polyanya's interval is the
// cone's cut through that edge). Expanding the node splits the cone at the triangle's third
// vertex into the parts that leave through its other two edges (the observable successors).
// Polyanya's non-observable successors (the regions behind a corner, turned into from there)
// are generated here when the corner itself is expanded: a corner on a side of a cone (or, with
// open pinches, a pinch anywhere in it) becomes a candidate root with g = g(root) +
// |root corner|, kept only when the path can bend there and no better g is known for it
// (Polyanya's root-level pruning), and expanding it sends cones into the part
// of its sector that is hidden behind it: from the straight continuation of the incoming
// direction round to the sector's boundary edge, on each side where that edge comes before the
// direction back to the root (a bend elsewhere would not be taut). With open pinches, a corner
// at a pinch also sends cones into every other sector (a path may go through it).
#include "mesh/mesh.hpp"

#include "detail/assert.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace cspace::detail::mesh {

int Points::filtered_orient(int a, int b, int c) const {
  if (a == b || b == c || a == c) return 0;
  const ExactNode& p = (*this)[a];
  const ExactNode& q = (*this)[b];
  const ExactNode& r = (*this)[c];
  const double bx = q.x - p.x, by = q.y - p.y, cx = r.x - p.x, cy = r.y - p.y;
  const double t1 = bx * cy, t2 = by * cx;
  const double d = t1 - t2;
  // Shewchuk's bound for exact double inputs (3u + 16u^2 of the products' magnitudes, here
  // doubled), plus the effect of coordinates that are only within `err` of the exact values:
  // each difference moves by at most 2 err, so the determinant by at most
  // 2 err (|bx| + |by| + |cx| + |cy|) + 8 err^2 (here doubled as well).
  const double err = std::max({p.err, q.err, r.err});
  double bound = 6.7e-16 * (std::fabs(t1) + std::fabs(t2));
  if (err > 0) bound += 4 * err * (std::fabs(bx) + std::fabs(by) + std::fabs(cx) + std::fabs(cy) + 4 * err);
  bound = std::max(bound, 1e-290);  // below this the products may have underflowed
  if (d > bound) return 1;
  if (d < -bound) return -1;
  return exact_orientation(p, q, r);
}

namespace {

int next(int i) { return i == 2 ? 0 : i + 1; }
int prev(int i) { return i == 0 ? 2 : i - 1; }

int corner_of(const Triangle& t, int v) {
  for (int k = 0; k < 3; ++k) {
    if (t.v[k] == v) return k;
  }
  return -1;
}

}  // namespace

void Mesh::finish() {
  const int n = static_cast<int>(nodes->size());
  std::vector<int> count(static_cast<std::size_t>(n) + 1, 0);
  for (const Triangle& t : tris) {
    for (int v : t.v) ++count[static_cast<std::size_t>(v) + 1];
  }
  std::vector<int> unordered_start(count.size(), 0);
  for (int v = 0; v < n; ++v) unordered_start[static_cast<std::size_t>(v) + 1] = unordered_start[static_cast<std::size_t>(v)] + count[static_cast<std::size_t>(v) + 1];
  std::vector<FanEntry> unordered(static_cast<std::size_t>(unordered_start.back()));
  std::vector<int> fill(unordered_start.begin(), unordered_start.end() - 1);
  for (int t = 0; t < static_cast<int>(tris.size()); ++t) {
    for (int k = 0; k < 3; ++k) unordered[static_cast<std::size_t>(fill[static_cast<std::size_t>(tris[static_cast<std::size_t>(t)].v[k])]++)] = {t, k};
  }
  fan_start = unordered_start;
  fan.assign(unordered.size(), {});
  sector_start.assign(static_cast<std::size_t>(n) + 1, 0);
  sector_first.clear();
  used_vertices = 0;
  corner.assign(static_cast<std::size_t>(n), 0);
  pinch.assign(static_cast<std::size_t>(n), 0);
  halves.assign(static_cast<std::size_t>(n), 0);
  xy.resize(2 * static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    xy[2 * static_cast<std::size_t>(v)] = (*nodes)[static_cast<std::size_t>(v)].x;
    xy[2 * static_cast<std::size_t>(v) + 1] = (*nodes)[static_cast<std::size_t>(v)].y;
  }
  for (int v = 0; v < n; ++v) halves[static_cast<std::size_t>(v)] = small_halves((*nodes)[static_cast<std::size_t>(v)]);
  all_halves = std::all_of(halves.begin(), halves.end(), [](char h) { return h != 0; });
  for (int v = 0; v < n; ++v) {
    int out = fan_start[static_cast<std::size_t>(v)];
    const int end = fan_start[static_cast<std::size_t>(v) + 1];
    sector_start[static_cast<std::size_t>(v)] = static_cast<int>(sector_first.size());
    // A sector begins at a triangle whose clockwise side (the edge v -> v[k+1]) is a boundary
    // edge, and runs counter-clockwise (across v[k+2] -> v) to a triangle whose other side is.
    for (int i = fan_start[static_cast<std::size_t>(v)]; i < end; ++i) {
      FanEntry e = unordered[static_cast<std::size_t>(i)];
      if (tris[static_cast<std::size_t>(e.tri)].nb[prev(e.corner)] >= 0) continue;
      sector_first.push_back(out);
      for (;;) {
        CSPACE_ASSERT(out < end, "a vertex's fan runs round more triangles than it has");
        fan[static_cast<std::size_t>(out++)] = e;
        const Triangle& t = tris[static_cast<std::size_t>(e.tri)];
        const int nb = t.nb[next(e.corner)];
        if (nb < 0) break;
        e = {nb, corner_of(tris[static_cast<std::size_t>(nb)], v)};
      }
    }
    CSPACE_ASSERT(out == end, "a mesh vertex has triangles all round it (every vertex is on the boundary)");
    if (fan_start[static_cast<std::size_t>(v)] == end) continue;  // not a mesh vertex (a straight boundary node)
    ++used_vertices;
    const BoundaryNode& node = (*nodes)[static_cast<std::size_t>(v)];
    const bool convex = std::any_of(node.turns.begin(), node.turns.end(), [](signed char t) { return t > 0; });
    const bool is_pinch = static_cast<int>(sector_first.size()) - sector_start[static_cast<std::size_t>(v)] >= 2;
    corner[static_cast<std::size_t>(v)] = convex || is_pinch;
    pinch[static_cast<std::size_t>(v)] = is_pinch;
  }
  sector_start[static_cast<std::size_t>(n)] = static_cast<int>(sector_first.size());
}

void Mesh::label_components(bool open_pinches) {
  component.assign(tris.size(), -1);
  std::vector<int> stack;
  int count = 0;
  for (int seed = 0; seed < static_cast<int>(tris.size()); ++seed) {
    if (component[static_cast<std::size_t>(seed)] >= 0) continue;
    component[static_cast<std::size_t>(seed)] = count;
    stack.push_back(seed);
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      auto reach = [&](int u) {
        if (u < 0 || component[static_cast<std::size_t>(u)] >= 0) return;
        component[static_cast<std::size_t>(u)] = count;
        stack.push_back(u);
      };
      for (int k = 0; k < 3; ++k) reach(tris[static_cast<std::size_t>(t)].nb[k]);
      if (!open_pinches) continue;
      for (int v : tris[static_cast<std::size_t>(t)].v) {
        if (!pinch[static_cast<std::size_t>(v)]) continue;
        for (int i = fan_start[static_cast<std::size_t>(v)]; i < fan_start[static_cast<std::size_t>(v) + 1]; ++i) reach(fan[static_cast<std::size_t>(i)].tri);
      }
    }
    ++count;
  }
}

bool connected(const Mesh& mesh, const Place& a, const Place& b) {
  // The triangles a place can start in: its own, or at a vertex every one round it.
  auto each = [&](const Place& p, auto&& f) {
    if (p.kind != Place::Kind::vertex) return f(mesh.component[static_cast<std::size_t>(p.tri)]);
    for (int i = mesh.fan_start[static_cast<std::size_t>(p.vertex)]; i < mesh.fan_start[static_cast<std::size_t>(p.vertex) + 1]; ++i) {
      if (f(mesh.component[static_cast<std::size_t>(mesh.fan[static_cast<std::size_t>(i)].tri)])) return true;
    }
    return false;
  };
  return each(a, [&](int ca) { return each(b, [&](int cb) { return ca == cb; }); });
}

Place place_in(const Mesh& mesh, const Points& points, int t, int p) {
  const Triangle& tri = mesh.tris[static_cast<std::size_t>(t)];
  int side[3];
  int zeros = 0;
  for (int k = 0; k < 3; ++k) {
    side[k] = points.orient(tri.v[next(k)], tri.v[prev(k)], p);  // against edge k
    if (side[k] < 0) return {};
    zeros += side[k] == 0;
  }
  Place place;
  place.tri = t;
  if (zeros == 0) {
    place.kind = Place::Kind::face;
  } else if (zeros == 1) {
    place.kind = Place::Kind::edge;
    place.index = side[0] == 0 ? 0 : side[1] == 0 ? 1 : 2;
  } else {
    // On two edges: at the vertex they share, the one opposite the third.
    place.kind = Place::Kind::vertex;
    place.index = side[0] != 0 ? 0 : side[1] != 0 ? 1 : 2;
    place.vertex = tri.v[place.index];
  }
  return place;
}

int line_of_sight(const Mesh& mesh, const Points& points, const Place& start, std::size_t& crossed) {
  const int s = points.start(), g = points.goal();
  crossed = 0;
  if (start.kind == Place::Kind::vertex) return -1;
  auto tri = [&](int t) -> const Triangle& { return mesh.tris[static_cast<std::size_t>(t)]; };
  // The walk holds a triangle t and the edge it leaves t through, `exit`: the segment's line
  // crosses that edge's interior with the edge's first end (v[exit + 1]) on its right and the
  // second on its left. The goal lies in the closed t unless it is strictly beyond that edge.
  // Where the line meets a vertex, the goal may still lie in t before it: then the segment is
  // in t (closed, convex) all the same.
  auto goal_in = [&](int t) {
    const Triangle& tr = tri(t);
    for (int k = 0; k < 3; ++k) {
      if (points.orient(tr.v[next(k)], tr.v[prev(k)], g) < 0) return false;
    }
    return true;
  };
  // `entry`: the edge t was entered through (its first end on the segment's left), or -1 in
  // the start's triangle when `exit` is known already.
  int t = start.tri, exit = -1, entry = -1;
  if (start.kind == Place::Kind::face) {
    int o[3];
    for (int k = 0; k < 3; ++k) o[k] = points.orient(s, g, tri(t).v[k]);
    for (int k = 0; k < 3; ++k) {
      if (o[next(k)] < 0 && o[prev(k)] > 0) exit = k;
    }
    if (exit < 0) {  // the line meets a vertex
      crossed = 1;
      return goal_in(t) ? 1 : -1;
    }
  } else {
    // Inside edge `index` of t: the goal's side of it names the triangle the segment enters,
    // which it enters as through that edge (its first end then lies on the segment's left).
    entry = start.index;
    const Triangle& tr = tri(t);
    const int side = points.orient(tr.v[next(entry)], tr.v[prev(entry)], g);
    if (side == 0) {  // along the edge's line: seen when the goal is on the edge itself
      crossed = 1;
      return goal_in(t) ? 1 : -1;
    }
    if (side < 0) {
      if (tr.nb[entry] < 0) return 0;  // straight into the obstacle behind a boundary edge
      t = tr.nb[entry];
      entry = tr.nb_edge[entry];
    }
  }
  for (;;) {
    ++crossed;
    const Triangle& tr = tri(t);
    if (entry >= 0) {
      // The third vertex's side picks the edge to leave by.
      const int so = points.orient(s, g, tr.v[entry]);
      if (so == 0) return goal_in(t) ? 1 : -1;
      exit = so > 0 ? next(entry) : prev(entry);
    }
    if (points.orient(tr.v[next(exit)], tr.v[prev(exit)], g) >= 0) return 1;  // the goal is in t
    if (tr.nb[exit] < 0) return 0;  // the segment leaves the free region through a boundary edge
    entry = tr.nb_edge[exit];
    t = tr.nb[exit];
  }
}

namespace {

// A direction from a root: towards point p (sign +1) or away from it (sign -1).
struct Dir {
  int p;
  int sign;
};

struct Root {
  int point;
  int parent;  // root index, -1 for the start
  double g;
  double goal_dx, goal_dy;  // the goal minus the point, exact_delta()'s doubles (the heuristic's)
};

struct Cone {
  int root;
  int tri;    // the triangle the cone enters
  int entry;  // through its edge `entry`
  Dir left, right;
};

struct Entry {
  double f, g;
  int kind;  // 0 cone, 1 corner, 2 goal
  int id;    // cone index, vertex, root index
  bool operator<(const Entry& o) const { return f > o.f || (f == o.f && g < o.g); }  // a min-heap on f, deeper first
};

// A cone from a corner through the far edge of one of its triangles.
struct Pending {
  FanEntry e;
  Dir left, right;
};

// Per-thread buffers, reused from query to query: the best g known per corner.
struct Scratch {
  std::vector<int> goal_tris;
  std::vector<Pending> regions;
  // Per vertex, valid when its stamp is the current query's (one record: one cache line).
  struct Corner {
    std::uint32_t stamp;
    int best_parent;   // the root the best g came from
    int best_bends;    // turn_sides() from there
    int checked_root;  // the last root judged for this corner
    double best_g, done_g;
  };
  std::vector<Corner> corners;
  std::uint32_t current = 0;
  std::vector<Root> roots;
  std::vector<Cone> cones;
  std::vector<Entry> heap;
};

constexpr double kInf = std::numeric_limits<double>::infinity();
// A length for the heuristic (coordinates are within 1e100, so the squares cannot overflow).
inline double norm(double x, double y) { return std::sqrt(x * x + y * y); }
// The heuristic is shrunk by this factor so rounding in its doubles never makes it exceed the
// true distance (the search would then risk popping the goal through a longer path first).
constexpr double kShrink = 1.0 - 0x1p-40;

class Search {
 public:
  Search(const Mesh& mesh, const Points& points, const Place& goal, bool open_pinches, Scratch& s)
      : m_(mesh), pts_(points), open_(open_pinches), s_(s), goal_tris_(s.goal_tris), regions_(s.regions) {
    goal_tris_.clear();
    const std::size_t n = static_cast<std::size_t>(mesh.vertices());
    if (s_.corners.size() != n) {
      s_.corners.assign(n, Scratch::Corner{0, -1, 0, -1, kInf, kInf});
      s_.current = 0;
    }
    if (++s_.current == 0) {  // the stamps wrapped round: start afresh
      for (Scratch::Corner& c : s_.corners) c.stamp = 0;
      s_.current = 1;
    }
    s_.roots.clear();
    s_.cones.clear();
    s_.heap.clear();
    // The triangles that hold the goal (closed): one, the two at an edge, or a vertex's fan.
    if (goal.kind == Place::Kind::vertex) {
      for (int i = m_.fan_start[static_cast<std::size_t>(goal.vertex)]; i < m_.fan_start[static_cast<std::size_t>(goal.vertex) + 1]; ++i) {
        goal_tris_.push_back(m_.fan[static_cast<std::size_t>(i)].tri);
      }
    } else {
      goal_tris_.push_back(goal.tri);
      if (goal.kind == Place::Kind::edge) {
        const int nb = m_.tris[static_cast<std::size_t>(goal.tri)].nb[goal.index];
        if (nb >= 0) goal_tris_.push_back(nb);
      }
    }
  }

  void run(const Place& start, Found& found) {
    found.reached = false;
    found.points.clear();
    expanded_ = 1;  // the start's own expansion, into its first cones
    const int root = add_root(start.kind == Place::Kind::vertex ? start.vertex : pts_.start(), -1, 0.0);
    if (start.kind == Place::Kind::vertex) {
      const int c = start.vertex;
      Scratch::Corner& k = touch(c);
      k.best_g = 0.0;
      k.done_g = 0.0;
      // From a vertex (a pinch too) the start may leave into every sector.
      for (int i = m_.fan_start[static_cast<std::size_t>(c)]; i < m_.fan_start[static_cast<std::size_t>(c) + 1]; ++i) {
        emit_fan(root, m_.fan[static_cast<std::size_t>(i)]);
      }
    } else if (start.kind == Place::Kind::face) {
      const Triangle& t = tri(start.tri);
      for (int k = 0; k < 3; ++k) emit(root, start.tri, k, {t.v[prev(k)], 1}, {t.v[next(k)], 1});
    } else {
      // Inside an edge: through the other two edges of each triangle at it.
      int t = start.tri, k = start.index;
      for (int side = 0; side < 2 && t >= 0; ++side) {
        const Triangle& tr = tri(t);
        for (int j : {next(k), prev(k)}) emit(root, t, j, {tr.v[prev(j)], 1}, {tr.v[next(j)], 1});
        const int nb = tr.nb[k];
        k = tr.nb_edge[k];
        t = nb;
      }
    }
    while (!s_.heap.empty()) {
      std::pop_heap(s_.heap.begin(), s_.heap.end());
      const Entry e = s_.heap.back();
      s_.heap.pop_back();
      if (e.kind == 2) {
        found.reached = true;
        found.points.push_back(pts_.goal());
        for (int r = e.id; r >= 0; r = s_.roots[static_cast<std::size_t>(r)].parent) found.points.push_back(s_.roots[static_cast<std::size_t>(r)].point);
        if (start.kind != Place::Kind::vertex) CSPACE_ASSERT(found.points.back() == pts_.start(), "a path begins at the start");
        std::reverse(found.points.begin(), found.points.end());
        break;
      }
      if (e.kind == 1) {
        Scratch::Corner& c = s_.corners[static_cast<std::size_t>(e.id)];
        if (e.g > c.best_g || c.done_g == e.g) continue;  // a better root, or done
        c.done_g = e.g;
        ++expanded_;
        expand_corner(e.id, e.g, c.best_parent, c.best_bends);
        continue;
      }
      const Cone cone = s_.cones[static_cast<std::size_t>(e.id)];
      const Root& r = s_.roots[static_cast<std::size_t>(cone.root)];
      if (r.point < m_.vertices() && s_.corners[static_cast<std::size_t>(r.point)].best_g < r.g) continue;  // root since improved
      ++expanded_;
      expand(cone);
    }
    found.expanded = expanded_;
    found.generated = generated_;
  }

 private:
  const Triangle& tri(int t) const { return m_.tris[static_cast<std::size_t>(t)]; }
  // Side of point q against the ray from root point r in direction d: +1 left, -1 right.
  int side(int r, Dir d, int q) const { return d.sign * pts_.orient(r, d.p, q); }
  bool on_ray(int r, Dir d, int q) const { return (d.sign > 0 && d.p == q) || side(r, d, q) == 0; }
  bool in_cone(int r, Dir left, Dir right, int q) const { return side(r, left, q) <= 0 && side(r, right, q) >= 0; }
  // Is direction d from c inside the closed angle from ray c->x counter-clockwise to c->y?
  bool contains(int c, int x, int y, Dir d) const {
    return d.sign * pts_.orient(c, x, d.p) >= 0 && d.sign * pts_.orient(c, d.p, y) >= 0;
  }
  double dist(int a, int b) const { return pts_.distance(a, b); }
  bool is_goal_tri(int t) const { return std::find(goal_tris_.begin(), goal_tris_.end(), t) != goal_tris_.end(); }

  Scratch::Corner& touch(int c) {
    Scratch::Corner& k = s_.corners[static_cast<std::size_t>(c)];
    if (k.stamp != s_.current) k = {s_.current, -1, 0, -1, kInf, kInf};
    return k;
  }
  int add_root(int point, int parent, double g) {
    double dx, dy;
    pts_.delta(pts_.goal(), point, dx, dy);
    s_.roots.push_back({point, parent, g, dx, dy});
    return static_cast<int>(s_.roots.size()) - 1;
  }
  void push(Entry e) {
    ++generated_;
    s_.heap.push_back(e);
    std::push_heap(s_.heap.begin(), s_.heap.end());
  }

  // A corner c seen from root `root`: a candidate root for the regions behind it, when there
  // are any (most corners a cone passes hide nothing from its root).
  void candidate(int root, int c) {
    if (!m_.corner[static_cast<std::size_t>(c)]) return;
    const Root& r = s_.roots[static_cast<std::size_t>(root)];
    if (r.point == c) return;
    Scratch::Corner& k = touch(c);
    // A cone's side stays at a vertex for several triangles: judge each (root, corner) once.
    if (k.checked_root == root) return;
    k.checked_root = root;
    const double g = r.g + dist(r.point, c);
    if (!(g < k.best_g)) return;
    const int bends = turn_sides(c, r.point);
    if (bends == 0 && !(open_ && m_.pinch[static_cast<std::size_t>(c)])) return;
    k.best_g = g;
    k.best_parent = root;
    k.best_bends = bends;
    push({g + kShrink * dist(c, pts_.goal()), g, 1, c});
  }

  void goal_seen(int root) {
    const Root& r = s_.roots[static_cast<std::size_t>(root)];
    const double g = r.g + dist(r.point, pts_.goal());
    push({g, g, 2, root});
  }

  // From a root inside the closed triangle t (or at its vertex), the cone (left, right) through
  // edge k: the corners at the edge's ends on the cone's sides, the goal in t, and the cone
  // into the triangle beyond.
  void emit(int root, int t, int k, Dir left, Dir right) {
    const Triangle& tr = tri(t);
    const int r = s_.roots[static_cast<std::size_t>(root)].point;
    const int x = tr.v[next(k)], y = tr.v[prev(k)];  // right and left end, seen from the root
    if (on_ray(r, right, x)) candidate(root, x);
    if (on_ray(r, left, y)) candidate(root, y);
    if (is_goal_tri(t) && in_cone(r, left, right, pts_.goal())) goal_seen(root);
    if (tr.nb[k] >= 0) push_cone(root, tr.nb[k], tr.nb_edge[k], left, right);
  }
  // The whole far edge of a triangle at a root vertex.
  void emit_fan(int root, FanEntry e) {
    const Triangle& tr = tri(e.tri);
    emit(root, e.tri, e.corner, {tr.v[prev(e.corner)], 1}, {tr.v[next(e.corner)], 1});
  }

  void push_cone(int root, int t, int entry, Dir left, Dir right) { push_cone(Cone{root, t, entry, left, right}); }
  void push_cone(const Cone& c) {
    s_.cones.push_back(c);
    const Root& r = s_.roots[static_cast<std::size_t>(c.root)];
    push({r.g + kShrink * heuristic(s_.cones.back()), r.g, 0, static_cast<int>(s_.cones.size()) - 1});
  }

  // Polyanya's h: the shortest distance from the root through the interval to the goal (the
  // goal mirrored across the edge's line when it is on the root's side), in doubles, in
  // coordinates relative to the root taken from exact differences (so points far from the origin
  // with small features keep their shapes). Where the doubles cannot tell (the goal on a side
  // of the cone, a side nearly parallel to the edge) it falls back to a smaller admissible value:
  // the distance to the mirrored goal, or the straight distance to the goal.
  double heuristic(const Cone& c) const {
    const Triangle& t = tri(c.tri);
    const int a = t.v[next(c.entry)], b = t.v[prev(c.entry)];  // left and right end of the edge
    const Root& root = s_.roots[static_cast<std::size_t>(c.root)];
    const int r = root.point;
    double ax, ay, bx, by, tx = root.goal_dx, ty = root.goal_dy;
    pts_.delta(a, r, ax, ay);
    pts_.delta(b, r, bx, by);
    // Below 2^-450 the squares and products here could underflow (an edge's squared length to
    // 0, and the mirror's division to a NaN, which would break the heap's order): such
    // differences are scaled by a power of two first, exactly, and the result scaled back.
    // (Half-integer points differ by 0 or at least 1/2.)
    int k = 0;
    const double big = pts_.all_halves() ? 1.0 : std::max({std::fabs(ax), std::fabs(ay), std::fabs(bx), std::fabs(by), std::fabs(tx), std::fabs(ty)});
    if (big < 0x1p-450) {
      if (!(big > 0)) return 0.0;
      k = -std::ilogb(big);
      for (double* v : {&ax, &ay, &bx, &by, &tx, &ty}) *v = std::ldexp(*v, k);
    }
    const double h = shaped(c, r, a, b, ax, ay, bx, by, tx, ty, k);
    const double out = k > 0 ? std::ldexp(h, -k) : h;
    // A NaN or infinity (an edge too short or too long for its squares even so), or a value
    // scaled back below the normal doubles (rounded), gives 0: a smaller bound is admissible.
    if (!(out >= 0 && out < kInf) || (k > 0 && out < 0x1p-1000)) return 0.0;
    return out;
  }
  // The heuristic from the differences to the root (scaled by 2^k).
  [[gnu::always_inline]] double shaped(const Cone& c, int r, int a, int b, double ax, double ay, double bx, double by, double tx, double ty, int k) const {
    const double gx = tx, gy = ty;  // the goal before any mirroring
    const double ex = bx - ax, ey = by - ay;
    // The triangle entered lies left of a -> b and the root right of it (a cone enters through
    // the edge from the root's side), so the goal is on the root's side exactly when it is
    // right of a -> b: an exact test (the root can lie within rounding of the edge's line,
    // where a side computed in doubles is noise).
    if (pts_.orient(a, b, pts_.goal()) < 0) {
      // Mirror the goal across the edge's line.
      const double len2 = ex * ex + ey * ey;
      const double u = ((tx - ax) * ex + (ty - ay) * ey) / len2;
      const double fx = ax + u * ex, fy = ay + u * ey;
      tx = 2 * fx - tx;
      ty = 2 * fy - ty;
    }
    double lx, ly, rx, ry;
    if (!endpoint(r, c.left, a, ax, ay, ax, ay, ex, ey, k, lx, ly) || !endpoint(r, c.right, b, bx, by, ax, ay, ex, ey, k, rx, ry)) {
      return norm(gx, gy);  // the straight distance
    }
    const double through = norm(tx, ty);
    const double cl = lx * ty - ly * tx, cr = rx * ty - ry * tx;
    // Within this tolerance of a side the goal counts as inside (the straight distance is the
    // smaller bound, so either answer is admissible); 1-norms bound the lengths without roots.
    const double tl = 0x1p-40 * (std::fabs(lx) + std::fabs(ly)) * through, tr = 0x1p-40 * (std::fabs(rx) + std::fabs(ry)) * through;
    if (cl <= tl && cr >= -tr) return through;
    if (cl > 0) return norm(lx, ly) + norm(tx - lx, ty - ly);
    return norm(rx, ry) + norm(tx - rx, ty - ry);
  }
  // Where the ray from the root in direction d meets the edge's line (the edge from (ax, ay)
  // along (ex, ey), relative to the root, all scaled by 2^k), or false when the doubles cannot
  // place it; a ray through the edge's end `end` (at (end_x, end_y) from the root) meets it there.
  bool endpoint(int r, Dir d, int end, double end_x, double end_y, double ax, double ay, double ex, double ey, int k, double& x,
                double& y) const {
    if (d.sign > 0 && d.p == end) {
      x = end_x;
      y = end_y;
      return true;
    }
    double dx, dy;
    pts_.delta(d.p, r, dx, dy);
    if (k > 0) {
      dx = std::ldexp(dx, k);
      dy = std::ldexp(dy, k);
    }
    dx *= d.sign;
    dy *= d.sign;
    const double den = dx * ey - dy * ex;
    if (!(std::fabs(den) > 0x1p-30 * (std::fabs(dx) + std::fabs(dy)) * (std::fabs(ex) + std::fabs(ey)))) return false;
    const double s = (ax * ey - ay * ex) / den;
    if (!(std::isfinite(s) && s > 0)) return false;
    x = s * dx;
    y = s * dy;
    return true;
  }

  // The cone enters triangle t through edge `entry`: split it at the third vertex o into the
  // parts that leave through the left edge (a, o) and the right edge (o, b). A cone that goes
  // on through one edge only, with nothing to report in t, is followed at once instead of
  // through the heap (Polyanya's intermediate pruning; its f can only grow, so the order of
  // expansion does not change which goal entry is popped first).
  void expand(Cone c) {
    for (;;) {
      const Triangle& t = tri(c.tri);
      const int r = s_.roots[static_cast<std::size_t>(c.root)].point;
      const int o = t.v[c.entry];
      const int sl = side(r, c.left, o), sr = side(r, c.right, o);
      // Corners the path may bend at: where a side of the cone passes a vertex (Polyanya's
      // interval endpoints), and, with open pinches, a pinch anywhere in the cone.
      if (sl <= 0 && sr >= 0 && (sl == 0 || sr == 0 || (open_ && m_.pinch[static_cast<std::size_t>(o)]))) candidate(c.root, o);
      {
        const int a = t.v[next(c.entry)], b = t.v[prev(c.entry)];
        if (m_.corner[static_cast<std::size_t>(a)] && on_ray(r, c.left, a)) candidate(c.root, a);
        if (m_.corner[static_cast<std::size_t>(b)] && on_ray(r, c.right, b)) candidate(c.root, b);
      }
      bool stop = false;
      if (is_goal_tri(c.tri) && in_cone(r, c.left, c.right, pts_.goal())) {
        goal_seen(c.root);
        stop = true;
      }
      const int left_edge = prev(c.entry), right_edge = next(c.entry);  // opposite b, opposite a
      Cone out[2];
      int count = 0;
      if (t.nb[left_edge] >= 0 && sl <= 0) {
        if (sr < 0) out[count++] = {c.root, t.nb[left_edge], t.nb_edge[left_edge], c.left, c.right};
        else if (sl < 0) out[count++] = {c.root, t.nb[left_edge], t.nb_edge[left_edge], c.left, {o, 1}};
      }
      if (t.nb[right_edge] >= 0 && sr >= 0) {
        if (sl > 0) out[count++] = {c.root, t.nb[right_edge], t.nb_edge[right_edge], c.left, c.right};
        else if (sr > 0) out[count++] = {c.root, t.nb[right_edge], t.nb_edge[right_edge], {o, 1}, c.right};
      }
      if (count == 1 && !stop) {
        c = out[0];
        ++expanded_;
        continue;
      }
      for (int i = 0; i < count; ++i) push_cone(out[i]);
      return;
    }
  }

  // Corner c, reached with g from root `parent`, bending to `bends` (turn_sides()): cones into
  // the regions hidden behind it.
  void expand_corner(int c, double g, int parent, int bends) {
    const int r = s_.roots[static_cast<std::size_t>(parent)].point;
    const int root = add_root(c, parent, g);
    regions_.clear();
    hidden_regions(c, r, bends, regions_);
    for (const Pending& p : regions_) emit(root, p.e.tri, p.e.corner, p.left, p.right);
  }

  // Where a path from root point r bends at corner c, from c's obstacle wedges: 1 to the right
  // (the wedges all lie right of the line r -> c, so walking clockwise from the straight
  // continuation meets one before the way back to r), 2 to the left, 0 nowhere (the
  // continuation runs into a wedge, or wedges on both sides put it in another sector).
  int turn_sides(int c, int r) const {
    const BoundaryNode& n = (*m_.nodes)[static_cast<std::size_t>(c)];
    int sides = 0;
    for (std::size_t i = 0; i < n.wedges.size(); ++i) {
      const auto [prev, next] = n.wedges[i];
      const int turn = n.turns[i];
      // Does the continuation (direction c - r) point strictly into the wedge?
      const int ad = -pts_.orient(c, prev, r), db = -pts_.orient(c, r, next);
      const bool inside = turn > 0 ? (ad > 0 && db > 0) : turn < 0 ? (ad > 0 || db > 0) : ad > 0;
      if (inside) return 0;
      const int side = wedge_side(
          prev, next, [&](int p) { return pts_.orient(r, c, p); },
          [&](int p) { return exact_compare_xy(pts_[c], pts_[p]) == exact_compare_xy(pts_[r], pts_[c]); });
      sides |= side > 0 ? 2 : 1;
    }
    return sides == 3 ? 0 : sides;
  }

  // The cones from corner c into what it hides from root point r: from the straight
  // continuation of r -> c round to the arrival sector's boundary edge, on each side `bends`
  // names where that edge comes before the direction back to r (elsewhere a bend at c would not
  // be taut); with open pinches, every other sector whole. Appends them to `out`.
  void hidden_regions(int c, int r, int bends, std::vector<Pending>& out) const {
    const Dir toward{r, 1}, ahead{r, -1};
    const int first_sector = m_.sector_start[static_cast<std::size_t>(c)];
    const int sectors = m_.sector_start[static_cast<std::size_t>(c) + 1] - first_sector;
    auto sector_begin = [&](int s) { return m_.sector_first[static_cast<std::size_t>(first_sector + s)]; };
    auto sector_end = [&](int s) {
      return s + 1 < sectors ? m_.sector_first[static_cast<std::size_t>(first_sector + s + 1)] : m_.fan_start[static_cast<std::size_t>(c) + 1];
    };
    auto ends = [&](int i, int& x, int& y) {
      const FanEntry e = m_.fan[static_cast<std::size_t>(i)];
      const Triangle& tr = tri(e.tri);
      x = tr.v[next(e.corner)];  // clockwise side
      y = tr.v[prev(e.corner)];  // counter-clockwise side
    };
    // The fan triangle of sector s whose angle at c holds direction d, or -1.
    auto find = [&](int s, Dir d) {
      for (int i = sector_begin(s); i < sector_end(s); ++i) {
        int x, y;
        ends(i, x, y);
        if (contains(c, x, y, d)) return i;
      }
      return -1;
    };
    // The sector the path arrives through (the direction back to the root lies in it), and
    // the fan triangle in it that holds the straight continuation, if any.
    int arrival = 0;
    while (arrival < sectors && find(arrival, toward) < 0) ++arrival;
    CSPACE_ASSERT(arrival < sectors, "a corner is reached through one of its sectors");
    const int ahead_at = find(arrival, ahead);
    for (const int step : {-1, 1}) {
      // Clockwise from the continuation (a right turn), or counter-clockwise (a left turn).
      if (ahead_at < 0 || !(bends & (step < 0 ? 1 : 2))) continue;
      const std::size_t mark = out.size();
      bool hidden = false, nonempty = false;
      for (int i = ahead_at;; i += step) {
        int x, y;
        ends(i, x, y);
        if (i != ahead_at && contains(c, x, y, toward)) break;  // round to the root: not hidden
        Pending p{m_.fan[static_cast<std::size_t>(i)], {y, 1}, {x, 1}};
        bool keep = true;
        if (i == ahead_at) {
          keep = side(c, ahead, step < 0 ? x : y) != 0;  // the continuation's own triangle, cut at it
          if (step < 0) p.left = ahead;
          else p.right = ahead;
        }
        if (keep) {
          nonempty = true;
          out.push_back(p);
        }
        if (i == (step < 0 ? sector_begin(arrival) : sector_end(arrival) - 1)) {
          hidden = true;  // reached the sector's boundary edge
          break;
        }
      }
      if (!(hidden && nonempty)) out.resize(mark);
    }
    if (open_ && sectors >= 2) {
      // Through the pinch into every other sector.
      for (int s = 0; s < sectors; ++s) {
        if (s == arrival) continue;
        for (int i = sector_begin(s); i < sector_end(s); ++i) {
          const FanEntry e = m_.fan[static_cast<std::size_t>(i)];
          const Triangle& tr = tri(e.tri);
          out.push_back({e, {tr.v[prev(e.corner)], 1}, {tr.v[next(e.corner)], 1}});
        }
      }
    }
  }

  const Mesh& m_;
  const Points& pts_;
  const bool open_;
  Scratch& s_;
  std::vector<int>& goal_tris_;    // the triangles holding the goal (the scratch's buffer)
  std::vector<Pending>& regions_;  // a corner's cones (the scratch's buffer)
  std::size_t expanded_ = 0, generated_ = 0;
};

}  // namespace

void search(const Mesh& mesh, const Points& points, const Place& start, const Place& goal, bool open_pinches, Found& found) {
  thread_local Scratch scratch;
  Search s(mesh, points, goal, open_pinches, scratch);
  s.run(start, found);
}

}  // namespace cspace::detail::mesh
