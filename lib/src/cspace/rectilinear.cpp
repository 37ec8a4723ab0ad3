// SPDX-License-Identifier: MIT
// The free space of a box minus axis-aligned rectangles without a Boolean operation: the
// rectangles' coordinates compressed to indices, the boundary found by two sweeps with cover
// counts in segment trees, and its rings put in CGAL's form of a polygon set.
#include "detail/cobstacle.hpp"

#include "detail/assert.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <tuple>

namespace cspace::detail {
namespace {

// The exact axis-aligned box of a polygon without holes that is one (its vertices all on the
// box's boundary and its area the box's); nothing otherwise.
std::optional<std::array<FT, 4>> as_rectangle(const CPolygonWithHoles& p) {
  if (p.number_of_holes() > 0) return std::nullopt;
  const CPolygon& outer = p.outer_boundary();
  if (outer.size() < 4) return std::nullopt;
  const FT x0 = outer.left_vertex()->x(), x1 = outer.right_vertex()->x();
  const FT y0 = outer.bottom_vertex()->y(), y1 = outer.top_vertex()->y();
  for (const CPoint& v : outer.container()) {
    if (v.x() != x0 && v.x() != x1 && v.y() != y0 && v.y() != y1) return std::nullopt;
  }
  if (CGAL::abs(outer.area()) != (x1 - x0) * (y1 - y0)) return std::nullopt;
  return std::array<FT, 4>{x0, y0, x1, y1};
}

// Sorted distinct values.
template <class T>
std::vector<T> distinct(std::vector<T> values) {
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

template <class T>
int index_of(const std::vector<T>& sorted, const T& v) {
  return static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), v) - sorted.begin());
}

// Rectangles {x0, y0, x1, y1} (already clipped to the box, each with area) as index ranges of
// the compressed grid of their and the box's coordinates; the grid's coordinates in xs, ys.
template <class T>
std::vector<std::array<int, 4>> compress(const std::array<T, 4>& box, const std::vector<std::array<T, 4>>& rects,
                                         std::vector<T>& xs, std::vector<T>& ys) {
  xs = {box[0], box[2]};
  ys = {box[1], box[3]};
  for (const auto& [x0, y0, x1, y1] : rects) {
    xs.push_back(x0), xs.push_back(x1);
    ys.push_back(y0), ys.push_back(y1);
  }
  xs = distinct(std::move(xs));
  ys = distinct(std::move(ys));
  std::vector<std::array<int, 4>> out;
  out.reserve(rects.size());
  for (const auto& [x0, y0, x1, y1] : rects) out.push_back({index_of(xs, x0), index_of(ys, y0), index_of(xs, x1), index_of(ys, y1)});
  return out;
}

// The intersection of two boxes {x0, y0, x1, y1} (empty when x0 >= x1 or y0 >= y1).
template <class T>
std::array<T, 4> intersection(const std::array<T, 4>& a, const std::array<T, 4>& b) {
  return {std::max(a[0], b[0]), std::max(a[1], b[1]), std::min(a[2], b[2]), std::min(a[3], b[3])};
}

template <class T>
bool has_area(const std::array<T, 4>& r) {
  return r[0] < r[2] && r[1] < r[3];
}

// The exact box of a scene polygon that is an axis-aligned rectangle (four vertices, edges along
// the axes), compared as decimals; nothing otherwise.
std::optional<std::array<Decimal, 4>> decimal_rectangle(const Polygon& p) {
  const auto& v = p.vertices;
  if (v.size() != 4) return std::nullopt;
  for (std::size_t k = 0; k < 4; ++k) {
    const ExactPoint2& a = v[k];
    const ExactPoint2& b = v[(k + 1) % 4];
    if ((a.x == b.x) == (a.y == b.y)) return std::nullopt;  // along exactly one axis
  }
  const Decimal x0 = std::min(v[0].x, v[2].x), x1 = std::max(v[0].x, v[2].x);
  const Decimal y0 = std::min(v[0].y, v[2].y), y1 = std::max(v[0].y, v[2].y);
  if (!(x0 < x1 && y0 < y1)) return std::nullopt;
  return std::array<Decimal, 4>{x0, y0, x1, y1};
}

// Cover counts of the elementary intervals [k, k + 1) of 0..n along one axis, for a sweep: how
// many rectangles cover each, and the maximal uncovered runs inside a range.
class CoverTree {
 public:
  explicit CoverTree(int n) : n_(n), count_(4 * static_cast<std::size_t>(n), 0), full_(4 * static_cast<std::size_t>(n), 0), any_(4 * static_cast<std::size_t>(n), 0) {}
  void add(int lo, int hi, int delta) { add(1, 0, n_, lo, hi, delta); }
  /// The uncovered runs [a, b) of [lo, hi), in order, adjacent ones joined.
  void uncovered(int lo, int hi, std::vector<std::pair<int, int>>& out) const { uncovered(1, 0, n_, lo, hi, out); }

 private:
  void add(std::size_t node, int nl, int nr, int lo, int hi, int delta) {
    if (hi <= nl || nr <= lo) return;
    if (lo <= nl && nr <= hi) {
      count_[node] += delta;
    } else {
      const int mid = nl + (nr - nl) / 2;
      add(2 * node, nl, mid, lo, hi, delta);
      add(2 * node + 1, mid, nr, lo, hi, delta);
    }
    const bool leaf = nr - nl == 1;
    full_[node] = count_[node] > 0 || (!leaf && full_[2 * node] && full_[2 * node + 1]);
    any_[node] = count_[node] > 0 || (!leaf && (any_[2 * node] || any_[2 * node + 1]));
  }
  void uncovered(std::size_t node, int nl, int nr, int lo, int hi, std::vector<std::pair<int, int>>& out) const {
    if (hi <= nl || nr <= lo || full_[node]) return;
    if (!any_[node]) {
      const int a = std::max(lo, nl), b = std::min(hi, nr);
      if (!out.empty() && out.back().second == a) out.back().second = b;
      else out.emplace_back(a, b);
      return;
    }
    const int mid = nl + (nr - nl) / 2;
    uncovered(2 * node, nl, mid, lo, hi, out);
    uncovered(2 * node + 1, mid, nr, lo, hi, out);
  }
  int n_;
  std::vector<int> count_;
  std::vector<char> full_, any_;
};

// A directed boundary edge between lattice points of the index grid, the free side on its left.
struct LatticeEdge {
  std::int64_t from, to;  // point keys (see key())
  int dir;                // 0 east, 1 north, 2 west, 3 south
};

// The boundary pieces along one axis: a sweep over the first coordinate of `rects` ({a0, b0, a1,
// b1}: [a0, a1) x [b0, b1)), the cover counts of the second in a tree over 0..m. At each sweep
// position the boundary is where the cover changes from none to some or back; every point of the
// rectangles' sides there is covered on one side at least, so each uncovered run found is boundary.
// `emit(at, lo, hi, entering)`: a piece at `at` from lo to hi, `entering` when it is uncovered
// before the position and covered after it.
template <class Emit>
void sweep_pieces(const std::vector<std::array<int, 4>>& rects, int m, const Emit& emit) {
  struct Event {
    int at, lo, hi, delta;
  };
  std::vector<Event> events;
  events.reserve(2 * rects.size());
  for (const auto& [a0, b0, a1, b1] : rects) {
    events.push_back({a0, b0, b1, +1});
    events.push_back({a1, b0, b1, -1});
  }
  std::sort(events.begin(), events.end(), [](const Event& p, const Event& q) { return std::tie(p.at, p.lo) < std::tie(q.at, q.lo); });
  CoverTree tree(m);
  std::vector<std::pair<int, int>> ranges, runs;
  for (std::size_t i = 0; i < events.size();) {
    std::size_t j = i;
    ranges.clear();
    for (; j < events.size() && events[j].at == events[i].at; ++j) {
      // Sorted by lo: the sides at this position joined into disjoint ranges.
      if (!ranges.empty() && events[j].lo <= ranges.back().second) ranges.back().second = std::max(ranges.back().second, events[j].hi);
      else ranges.emplace_back(events[j].lo, events[j].hi);
    }
    for (bool after : {false, true}) {
      if (after) {
        for (std::size_t k = i; k < j; ++k) tree.add(events[k].lo, events[k].hi, events[k].delta);
      }
      runs.clear();
      for (const auto& [lo, hi] : ranges) tree.uncovered(lo, hi, runs);
      for (const auto& [lo, hi] : runs) emit(events[i].at, lo, hi, !after);
    }
    i = j;
  }
}

// For ray shooting down from points: over the elementary intervals of 0..n, the latest range
// assigned over each (assignments come in increasing height, so the latest is the highest).
class LatestTree {
 public:
  explicit LatestTree(int n) : n_(n), stamp_(4 * static_cast<std::size_t>(n), -1), value_(4 * static_cast<std::size_t>(n), -1) {}
  void assign(int lo, int hi, int value) { assign(1, 0, n_, lo, hi, ++time_, value); }
  /// The value last assigned over [k, k + 1), or -1.
  int at(int k) const {
    std::size_t node = 1;
    int nl = 0, nr = n_, best_stamp = -1, best = -1;
    while (true) {
      if (stamp_[node] > best_stamp) best_stamp = stamp_[node], best = value_[node];
      if (nr - nl == 1) return best;
      const int mid = nl + (nr - nl) / 2;
      if (k < mid) node = 2 * node, nr = mid;
      else node = 2 * node + 1, nl = mid;
    }
  }

 private:
  void assign(std::size_t node, int nl, int nr, int lo, int hi, int stamp, int value) {
    if (hi <= nl || nr <= lo) return;
    if (lo <= nl && nr <= hi) {
      stamp_[node] = stamp;
      value_[node] = value;
      return;
    }
    const int mid = nl + (nr - nl) / 2;
    assign(2 * node, nl, mid, lo, hi, stamp, value);
    assign(2 * node + 1, mid, nr, lo, hi, stamp, value);
  }
  int n_, time_ = 0;
  std::vector<int> stamp_, value_;
};

// The box [xs.front(), xs.back()] x [ys.front(), ys.back()] minus rectangles given as index
// ranges [i0, i1) x [j0, j1) of the sorted distinct coordinates xs, ys: the boundary's vertical
// pieces by a sweep over x with cover counts of y, the horizontal ones by a sweep over y, the
// rings joined at their ends (turning right where two free quadrants meet at a point, so each
// pass through a pinch bounds one obstacle quadrant, as CGAL's rings do), and each hole given to
// the polygon whose boundary a ray down from its lowest point meets first. O((n + b) log n) for
// n rectangles and b boundary pieces.
Region sweep_free_region(const std::vector<FT>& xs, const std::vector<FT>& ys, const std::vector<std::array<int, 4>>& rects) {
  const int w = static_cast<int>(xs.size()) - 1, h = static_cast<int>(ys.size()) - 1;
  // Indices shifted by one, and the outside of the box as four walls one index wide: the box's
  // sides are then boundary like the rectangles'. The walls' own outer ring is dropped below.
  const int nx = w + 2, ny = h + 2;
  std::vector<std::array<int, 4>> all;
  all.reserve(rects.size() + 4);
  for (const auto& [x0, y0, x1, y1] : rects) all.push_back({x0 + 1, y0 + 1, x1 + 1, y1 + 1});
  all.push_back({0, 0, nx, 1});
  all.push_back({0, ny - 1, nx, ny});
  all.push_back({0, 1, 1, ny - 1});
  all.push_back({nx - 1, 1, nx, ny - 1});
  const std::int64_t row = static_cast<std::int64_t>(nx) + 1;
  auto key = [row](int i, int j) { return static_cast<std::int64_t>(j) * row + i; };

  std::vector<LatticeEdge> edges;
  sweep_pieces(all, ny, [&](int x, int lo, int hi, bool entering) {
    // Free on the left: going north along a side free to its west, south along one free to its east.
    if (entering) edges.push_back({key(x, lo), key(x, hi), 1});
    else edges.push_back({key(x, hi), key(x, lo), 3});
  });
  std::vector<std::array<int, 4>> transposed;
  transposed.reserve(all.size());
  for (const auto& [x0, y0, x1, y1] : all) transposed.push_back({y0, x0, y1, x1});
  sweep_pieces(transposed, nx, [&](int y, int lo, int hi, bool entering) {
    // West along a side free below it, east along one free above it.
    if (entering) edges.push_back({key(hi, y), key(lo, y), 2});
    else edges.push_back({key(lo, y), key(hi, y), 0});
  });
  std::sort(edges.begin(), edges.end(), [](const LatticeEdge& a, const LatticeEdge& b) { return std::tie(a.from, a.dir) < std::tie(b.from, b.dir); });

  // Rings: from each edge not yet used, follow the boundary (two ways on at a point where free
  // quadrants meet diagonally: the right turn).
  std::vector<int> ring_of(edges.size(), -1);
  // A ring is its polygon's outer boundary when the free side of its lowest side is above it
  // (the ring leaves its lowest, then leftmost, corner going east), a hole's when it is below.
  // (Not the turning number: where a hole's ring touches the outer one at a point, the two are
  // one ring turning right twice there, and it winds clockwise.)
  struct Ring {
    std::vector<std::int64_t> corners;
    std::int64_t lowest = std::numeric_limits<std::int64_t>::max();  // its lowest, then leftmost, corner
    bool outer = false;
  };
  std::vector<Ring> rings;
  for (std::size_t e0 = 0; e0 < edges.size(); ++e0) {
    if (ring_of[e0] >= 0) continue;
    const int r = static_cast<int>(rings.size());
    Ring ring;
    std::size_t e = e0;
    do {
      ring_of[e] = r;
      const std::int64_t v = edges[e].to;
      const int d = edges[e].dir;
      auto first = std::lower_bound(edges.begin(), edges.end(), v, [](const LatticeEdge& a, std::int64_t k) { return a.from < k; });
      CSPACE_ASSERT(first != edges.end() && first->from == v, "every boundary point has an edge leaving it");
      std::size_t next = static_cast<std::size_t>(first - edges.begin());
      if (next + 1 < edges.size() && edges[next + 1].from == v && edges[next + 1].dir == (d + 3) % 4) ++next;
      const int turn = (edges[next].dir - d + 4) % 4;
      CSPACE_ASSERT(turn == 1 || turn == 3, "pieces are maximal: the boundary turns at each end");
      ring.corners.push_back(v);
      if (v < ring.lowest) {  // keys order by row, then column
        ring.lowest = v;
        ring.outer = edges[next].dir == 0;
      }
      e = next;
    } while (e != e0);
    rings.push_back(std::move(ring));
  }

  // Each hole's polygon: a ray down from just right of its lowest corner meets first a horizontal
  // side of a ring of the same free face, the face's outer ring or another of its holes.
  std::vector<int> owner_edge(rings.size(), -1);
  {
    std::vector<std::pair<std::int64_t, int>> queries;  // (lowest corner, ring)
    for (std::size_t r = 0; r < rings.size(); ++r) {
      if (!rings[r].outer) queries.emplace_back(rings[r].lowest, static_cast<int>(r));
    }
    std::sort(queries.begin(), queries.end());
    std::vector<std::size_t> horizontal;
    for (std::size_t e = 0; e < edges.size(); ++e) {
      if (edges[e].dir % 2 == 0) horizontal.push_back(e);
    }
    std::sort(horizontal.begin(), horizontal.end(), [&](std::size_t a, std::size_t b) { return edges[a].from / row < edges[b].from / row; });
    LatestTree below(nx);
    std::size_t q = 0, k = 0;
    while (q < queries.size()) {
      const std::int64_t level = queries[q].first / row;
      for (; k < horizontal.size() && edges[horizontal[k]].from / row < level; ++k) {
        const LatticeEdge& e = edges[horizontal[k]];
        const int a = static_cast<int>(e.from % row), b = static_cast<int>(e.to % row);
        below.assign(std::min(a, b), std::max(a, b), static_cast<int>(horizontal[k]));
      }
      for (; q < queries.size() && queries[q].first / row == level; ++q) {
        owner_edge[static_cast<std::size_t>(queries[q].second)] = below.at(static_cast<int>(queries[q].first % row));
      }
    }
  }
  // The walls' outer ring (through the corner (0, 0)) bounds nothing free inside the box.
  const std::int64_t outside = key(0, 0);
  std::vector<int> polygon_of(rings.size(), -1);
  std::vector<CPolygonWithHoles> polygons;
  auto polygon = [&](const Ring& ring) {
    std::vector<CPoint> points;
    points.reserve(ring.corners.size());
    for (const std::int64_t v : ring.corners) {
      points.emplace_back(xs[static_cast<std::size_t>(v % row - 1)], ys[static_cast<std::size_t>(v / row - 1)]);
    }
    return CPolygon(points.begin(), points.end());
  };
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (!rings[r].outer || rings[r].lowest == outside) continue;
    polygon_of[r] = static_cast<int>(polygons.size());
    polygons.emplace_back(polygon(rings[r]));
  }
  // A hole's polygon: that of the outer ring its ray meets, or of the hole it meets (whose lowest
  // corner is lower, so the chain ends), followed without recursion.
  auto owner = [&](std::size_t r) {
    std::vector<std::size_t> chain;
    while (polygon_of[r] < 0) {
      chain.push_back(r);
      const int e = owner_edge[r];
      CSPACE_ASSERT(e >= 0, "a hole has a ring below it");
      r = static_cast<std::size_t>(ring_of[static_cast<std::size_t>(e)]);
    }
    for (const std::size_t c : chain) polygon_of[c] = polygon_of[r];
    return polygon_of[r];
  };
  std::vector<std::vector<CPolygon>> holes(polygons.size());
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (rings[r].outer || rings[r].lowest == outside) continue;
    holes[static_cast<std::size_t>(owner(r))].push_back(polygon(rings[r]));
  }
  std::vector<CPolygonWithHoles> out;
  out.reserve(polygons.size());
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    out.emplace_back(polygons[p].outer_boundary(), holes[p].begin(), holes[p].end());
  }
  return make_region(std::move(out));
}

}  // namespace

std::optional<Region> box_minus_rectangles(const Region& workspace, const std::vector<Region>& blocked) {
  if (workspace.impl().polygons.size() != 1) return std::nullopt;
  const std::optional<std::array<FT, 4>> box = as_rectangle(workspace.impl().polygons[0]);
  if (!box) return std::nullopt;
  std::vector<std::array<FT, 4>> rects;
  for (const Region& r : blocked) {
    for (const CPolygonWithHoles& p : r.impl().polygons) {
      auto rect = as_rectangle(p);
      if (!rect) return std::nullopt;
      // Clipped to the box; a rectangle meeting the box in no area blocks nothing (the
      // difference is regularised).
      const auto clipped = intersection(*rect, *box);
      if (has_area(clipped)) rects.push_back(clipped);
    }
  }
  std::vector<FT> xs, ys;
  const auto indexed = compress(*box, rects, xs, ys);
  return sweep_free_region(xs, ys, indexed);
}

std::optional<Region> box_minus_rectangles(const Scene& scene) {
  // The workspace as a decimal box: the bounds, an enclosure that is a rectangle, or both.
  if (scene.enclosures.size() > 1 || (!scene.bounds && scene.enclosures.empty())) return std::nullopt;
  std::optional<std::array<Decimal, 4>> box;
  if (scene.bounds) box = std::array<Decimal, 4>{scene.bounds->min.x, scene.bounds->min.y, scene.bounds->max.x, scene.bounds->max.y};
  if (!scene.enclosures.empty()) {
    const auto e = decimal_rectangle(scene.enclosures[0]);
    if (!e) return std::nullopt;
    box = box ? intersection(*box, *e) : *e;
  }
  if (!has_area(*box)) return std::nullopt;
  std::vector<std::array<Decimal, 4>> rects;
  rects.reserve(scene.obstacles.size());
  for (const Obstacle& o : scene.obstacles) {
    if (!o.shape.holes.empty()) return std::nullopt;
    auto rect = decimal_rectangle(o.shape.outer);
    if (!rect) return std::nullopt;
    const auto clipped = intersection(*rect, *box);
    if (has_area(clipped)) rects.push_back(clipped);
  }
  std::vector<Decimal> dx, dy;
  const auto indexed = compress(*box, rects, dx, dy);
  // Exact numbers for the distinct coordinates only.
  std::vector<FT> xs, ys;
  xs.reserve(dx.size());
  ys.reserve(dy.size());
  for (const Decimal& d : dx) xs.push_back(to_ft(d));
  for (const Decimal& d : dy) ys.push_back(to_ft(d));
  return sweep_free_region(xs, ys, indexed);
}

}  // namespace cspace::detail
