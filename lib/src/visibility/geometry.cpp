// SPDX-License-Identifier: MIT
// Exact visibility predicates, the naive O(n) test and Lee's rotational sweep.
#include "detail/visibility.hpp"

#include <algorithm>
#include <numeric>
#include <set>

namespace cspace::detail::vis {
namespace {

int sign_of(CGAL::Sign s) { return s == CGAL::POSITIVE ? 1 : (s == CGAL::NEGATIVE ? -1 : 0); }

}  // namespace

int Geometry::orientation(int i, int j, int k) const {
  const Node& a = node(i);
  const Node& b = node(j);
  const Node& c = node(k);
  const Interval d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (d.inf() > 0) return 1;
  if (d.sup() < 0) return -1;
  return sign_of(CGAL::orientation(a.exact, b.exact, c.exact));
}

int Geometry::compare_xy(int i, int j) const {
  const Node& a = node(i);
  const Node& b = node(j);
  if (a.x.sup() < b.x.inf()) return -1;
  if (a.x.inf() > b.x.sup()) return 1;
  return sign_of(CGAL::compare_xy(a.exact, b.exact));
}

bool Geometry::strictly_between(int p, int v, int q) const {
  if (orientation(p, v, q) != 0) return false;
  const int pv = compare_xy(p, v);
  return pv != 0 && pv == compare_xy(v, q);
}

bool Geometry::enters_exterior(int v, int toward) const {
  for (const auto& [prev, next] : node(v).wedges) {
    // The exterior wedge at v runs counter-clockwise from A = prev - v to B = next - v.
    const int ab = orientation(v, prev, next);
    const int ad = orientation(v, prev, toward);
    const int db = orientation(v, toward, next);
    const bool inside = ab > 0 ? (ad > 0 && db > 0)                   // convex exterior corner
                        : ab < 0 ? (ad > 0 || db > 0)                 // reflex exterior corner
                                 : ad > 0;                            // straight: a half-plane
    if (inside) return true;
  }
  return false;
}

bool Geometry::is_convex_corner(int v) const {
  for (const auto& [prev, next] : node(v).wedges) {
    if (orientation(v, prev, next) > 0) return true;
  }
  return false;
}

bool Geometry::tangent_at(int v, int u) const {
  for (const auto& [prev, next] : node(v).wedges) {
    if (orientation(v, prev, next) <= 0) continue;
    if (orientation(u, v, prev) * orientation(u, v, next) >= 0) return true;
  }
  return false;
}

bool visible_naive(const Geometry& g, int p, int q) {
  if (g.compare_xy(p, q) == 0) return true;
  if (g.enters_exterior(p, q) || g.enters_exterior(q, p)) return false;
  // Boundary vertices inside the segment: the segment must not turn into the exterior there.
  for (int v = 0; v < g.base_size(); ++v) {
    if (g.strictly_between(p, v, q) && (g.enters_exterior(v, p) || g.enters_exterior(v, q))) return false;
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
  for (std::size_t i = 0; i < g.edges().size(); ++i) {
    const Edge& e = g.edges()[i];
    excluded[i] = g.compare_xy(e.a, p) == 0 || g.compare_xy(e.b, p) == 0 || g.strictly_between(e.a, p, e.b);
  }
  return excluded;
}

void sweep_visibility(const Geometry& g, int p, const std::vector<char>& excluded, std::vector<char>& visible) {
  const int n = g.size();
  // Targets: every other point, sorted counter-clockwise by angle from the +x direction,
  // nearer first on a common ray.
  std::vector<int> order;
  std::vector<char> upper(static_cast<std::size_t>(n), 0);
  order.reserve(static_cast<std::size_t>(n));
  for (int w = 0; w < n; ++w) {
    if (g.compare_xy(w, p) == 0) {
      visible[static_cast<std::size_t>(w)] = w != p;  // the same point sees itself
      continue;
    }
    const Node& a = g.node(w);
    const Node& o = g.node(p);
    int dy;
    if (a.y.sup() < o.y.inf()) dy = -1;
    else if (a.y.inf() > o.y.sup()) dy = 1;
    else dy = sign_of(CGAL::compare_y(a.exact, o.exact));
    upper[static_cast<std::size_t>(w)] = dy > 0 || (dy == 0 && g.compare_xy(w, p) > 0);
    order.push_back(w);
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const char ua = upper[static_cast<std::size_t>(a)], ub = upper[static_cast<std::size_t>(b)];
    if (ua != ub) return ua > ub;
    const int o = g.orientation(p, a, b);
    if (o != 0) return o > 0;
    // Same ray: the nearer one first.
    return g.compare_xy(p, a) == g.compare_xy(a, b);
  });

  // Active edges, nearest to p first. Edges that do not cross each other keep one order along
  // every ray that meets both, and that order is decided by which side of one edge's line the
  // other and p lie on (the painter's test), so the set needs no notion of the current angle.
  auto in_front = [&](int e1, int e2) {
    if (e1 == e2) return false;
    const Edge& s = g.edges()[static_cast<std::size_t>(e1)];
    const Edge& t = g.edges()[static_cast<std::size_t>(e2)];
    const int ta = g.orientation(s.a, s.b, t.a), tb = g.orientation(s.a, s.b, t.b);
    if (ta == 0 && tb == 0) return e1 < e2;  // collinear edges are never active together
    if (ta * tb >= 0) {
      const int side = ta != 0 ? ta : tb;
      return side != g.orientation(s.a, s.b, p);  // t beyond s's line: s is in front
    }
    const int sa = g.orientation(t.a, t.b, s.a), sb = g.orientation(t.a, t.b, s.b);
    const int side = sa != 0 ? sa : sb;
    return side == g.orientation(t.a, t.b, p);  // s on p's side of t's line: s is in front
  };
  std::set<int, decltype(in_front)> active(in_front);
  std::vector<std::set<int, decltype(in_front)>::iterator> where(g.edges().size(), active.end());

  auto endpoints_by_angle = [&](const Edge& e, int& cw, int& ccw) {
    const int o = g.orientation(p, e.a, e.b);
    if (o == 0) return false;  // radial: never crosses a ray
    cw = o > 0 ? e.a : e.b;
    ccw = o > 0 ? e.b : e.a;
    return true;
  };
  // Initially active: edges that a ray just below +x meets, i.e. whose counter-clockwise span
  // runs from the lower half-plane into the upper one.
  for (std::size_t i = 0; i < g.edges().size(); ++i) {
    if (excluded[i]) continue;
    int cw, ccw;
    if (!endpoints_by_angle(g.edges()[i], cw, ccw)) continue;
    auto half = [&](int v) {
      return g.compare_xy(v, p) == 0 ? 0 : static_cast<int>(upper[static_cast<std::size_t>(v)]);
    };
    if (half(cw) == 0 && half(ccw) == 1) where[i] = active.insert(static_cast<int>(i)).first;
  }

  int previous = -1;
  for (int w : order) {
    bool seen = !g.enters_exterior(p, w) && !g.enters_exterior(w, p);
    // The segment starts at p, or at the previous point when that lies on the segment.
    int from = p;
    if (seen && previous >= 0 && g.strictly_between(p, previous, w)) {
      from = previous;
      seen = visible[static_cast<std::size_t>(previous)] && !g.enters_exterior(previous, w);
    }
    if (seen) {
      for (int e : active) {
        const Edge& edge = g.edges()[static_cast<std::size_t>(e)];
        const int side_p = g.orientation(edge.a, edge.b, p);
        const int side_w = g.orientation(edge.a, edge.b, w);
        if (side_w == side_p) break;  // meets the ray beyond w, and so does every later edge
        if (side_w == 0) continue;    // passes through w
        if (from == p || g.orientation(edge.a, edge.b, from) == side_p) {
          seen = false;  // crosses the segment between `from` and w
          break;
        }
      }
    }
    visible[static_cast<std::size_t>(w)] = seen;
    // The ray moves past w: edges ending at w leave, edges starting at w enter.
    for (int e : g.node(w).edges) {
      if (excluded[static_cast<std::size_t>(e)]) continue;
      const Edge& edge = g.edges()[static_cast<std::size_t>(e)];
      const int other = edge.a == w ? edge.b : edge.a;
      const int o = g.orientation(p, w, other);
      if (o < 0 && where[static_cast<std::size_t>(e)] != active.end()) {
        active.erase(where[static_cast<std::size_t>(e)]);
        where[static_cast<std::size_t>(e)] = active.end();
      }
    }
    for (int e : g.node(w).edges) {
      if (excluded[static_cast<std::size_t>(e)]) continue;
      const Edge& edge = g.edges()[static_cast<std::size_t>(e)];
      const int other = edge.a == w ? edge.b : edge.a;
      if (g.orientation(p, w, other) > 0 && where[static_cast<std::size_t>(e)] == active.end()) {
        where[static_cast<std::size_t>(e)] = active.insert(e).first;
      }
    }
    previous = w;
  }
}

}  // namespace cspace::detail::vis
