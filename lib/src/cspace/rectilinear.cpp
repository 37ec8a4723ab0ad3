// SPDX-License-Identifier: MIT
// The free space of a box minus axis-aligned rectangles without a Boolean operation: the
// rectangles' coordinates compressed to a grid of cells, the cells covered counted with a
// two-dimensional difference array, and the free cells' outline traced into CGAL's form of a
// polygon set.
#include "detail/cobstacle.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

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
// Nothing when the grid would have more than 256 (n + 64) cells (2^26 at most): linear in the
// rectangles for maps made of cells (a grid map's runs), up to quadratic for rectangles with
// distinct coordinates, which are left to the general Boolean operations.
template <class T>
std::optional<std::vector<std::array<int, 4>>> compress(const std::array<T, 4>& box, const std::vector<std::array<T, 4>>& rects,
                                                        std::vector<T>& xs, std::vector<T>& ys) {
  xs = {box[0], box[2]};
  ys = {box[1], box[3]};
  for (const auto& [x0, y0, x1, y1] : rects) {
    xs.push_back(x0), xs.push_back(x1);
    ys.push_back(y0), ys.push_back(y1);
  }
  xs = distinct(std::move(xs));
  ys = distinct(std::move(ys));
  const std::int64_t W = static_cast<std::int64_t>(xs.size()) - 1, H = static_cast<std::int64_t>(ys.size()) - 1;
  const std::int64_t limit = std::min<std::int64_t>(std::int64_t{1} << 26, 256 * (static_cast<std::int64_t>(rects.size()) + 64));
  if (W * H > limit) return std::nullopt;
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

// The free cells' outline of the compressed grid with sorted distinct coordinates xs, ys (the box
// from the first to the last) and rectangles given as index ranges [i0, i1) x [j0, j1).
Region trace_free_cells(const std::vector<FT>& xs, const std::vector<FT>& ys, const std::vector<std::array<int, 4>>& rects) {
  const std::int64_t W = static_cast<std::int64_t>(xs.size()) - 1, H = static_cast<std::int64_t>(ys.size()) - 1;
  const int w = static_cast<int>(W), h = static_cast<int>(H);
  auto cell = [w](int i, int j) { return static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i); };

  // Coverage: +1 at each rectangle's lower-left cell, -1 past its right and top, +1 past both;
  // prefix sums count the rectangles over every cell. Then a cell's label: -1 covered, else its
  // polygon: CGAL's Boolean operations give free cells that meet only at a corner one polygon
  // (its boundary passing the corner twice), so polygons are the 8-connected free cells.
  std::vector<std::int32_t> label(static_cast<std::size_t>(W * H), 0);
  {
    std::vector<std::int32_t> diff(static_cast<std::size_t>((W + 1) * (H + 1)), 0);
    auto at = [w](int i, int j) { return static_cast<std::size_t>(j) * static_cast<std::size_t>(w + 1) + static_cast<std::size_t>(i); };
    for (const auto& [i0, j0, i1, j1] : rects) {
      ++diff[at(i0, j0)], --diff[at(i1, j0)], --diff[at(i0, j1)], ++diff[at(i1, j1)];
    }
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        std::int32_t v = diff[at(i, j)];
        if (i > 0) v += diff[at(i - 1, j)];
        if (j > 0) v += diff[at(i, j - 1)];
        if (i > 0 && j > 0) v -= diff[at(i - 1, j - 1)];
        diff[at(i, j)] = v;
        label[cell(i, j)] = v > 0 ? -1 : std::numeric_limits<std::int32_t>::max();
      }
    }
  }
  const std::int32_t unlabelled = std::numeric_limits<std::int32_t>::max();
  int faces = 0;
  std::vector<int> first_cell;  // per face, its lowest (then leftmost) cell
  {
    std::vector<std::size_t> stack;
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        if (label[cell(i, j)] != unlabelled) continue;
        const int f = faces++;
        first_cell.push_back(static_cast<int>(cell(i, j)));
        label[cell(i, j)] = f;
        stack.push_back(cell(i, j));
        while (!stack.empty()) {
          const std::size_t c = stack.back();
          stack.pop_back();
          const int ci = static_cast<int>(c % static_cast<std::size_t>(w)), cj = static_cast<int>(c / static_cast<std::size_t>(w));
          const int ni[8] = {ci + 1, ci + 1, ci, ci - 1, ci - 1, ci - 1, ci, ci + 1};
          const int nj[8] = {cj, cj + 1, cj + 1, cj + 1, cj, cj - 1, cj - 1, cj - 1};
          for (int k = 0; k < 8; ++k) {
            if (ni[k] < 0 || nj[k] < 0 || ni[k] >= w || nj[k] >= h) continue;
            std::int32_t& l = label[cell(ni[k], nj[k])];
            if (l != unlabelled) continue;
            l = f;
            stack.push_back(cell(ni[k], nj[k]));
          }
        }
      }
    }
  }
  if (faces == 0) return Region();

  // The face of cell (i, j), or -1 for a covered cell or one beyond the grid.
  auto face = [&](int i, int j) -> int { return i < 0 || j < 0 || i >= w || j >= h ? -1 : label[cell(i, j)]; };
  // Directed boundary edges from lattice point (i, j) (x index i, y index j) one step in
  // direction d (0 east, 1 north, 2 west, 3 south), with a free cell on the left and none on
  // the right: the face on the left, or -1 when there is no such edge.
  constexpr int di[4] = {1, 0, -1, 0}, dj[4] = {0, 1, 0, -1};
  auto left_face = [&](int i, int j, int d) -> int {
    int l, r;
    switch (d) {
      case 0: l = face(i, j), r = face(i, j - 1); break;
      case 1: l = face(i - 1, j), r = face(i, j); break;
      case 2: l = face(i - 1, j - 1), r = face(i - 1, j); break;
      default: l = face(i, j - 1), r = face(i - 1, j - 1); break;
    }
    return l >= 0 && r < 0 ? l : -1;
  };
  const std::size_t points = static_cast<std::size_t>((W + 1) * (H + 1));
  std::vector<std::uint8_t> visited(points, 0);  // bit d: the edge from the point in direction d traced
  auto point = [w](int i, int j) { return static_cast<std::size_t>(j) * static_cast<std::size_t>(w + 1) + static_cast<std::size_t>(i); };

  // The rings as CGAL gives them, keeping the obstacle on the right: at a point where two free
  // cells meet diagonally the ring turns right, so each pass through the point bounds one of the
  // two obstacle quadrants (the boundary's wedges are those quadrants).
  std::vector<CPolygon> outer(static_cast<std::size_t>(faces));
  std::vector<std::vector<CPolygon>> holes(static_cast<std::size_t>(faces));
  for (int j0 = 0; j0 <= h; ++j0) {
    for (int i0 = 0; i0 <= w; ++i0) {
      for (int d0 = 0; d0 < 4; ++d0) {
        if (visited[point(i0, j0)] & (1u << d0)) continue;
        const int f = left_face(i0, j0, d0);
        if (f < 0) continue;
        std::vector<CPoint> ring;
        bool is_outer = false;
        const int first = first_cell[static_cast<std::size_t>(f)];
        const int fi = first % w, fj = first / w;
        int i = i0, j = j0, d = d0;
        do {
          visited[point(i, j)] |= static_cast<std::uint8_t>(1u << d);
          // The lowest cell's bottom edge lies on the face's outer boundary.
          if (d == 0 && i == fi && j == fj) is_outer = true;
          i += di[d], j += dj[d];
          const int turn_left = (d + 1) % 4, turn_right = (d + 3) % 4;
          const bool left = left_face(i, j, turn_left) >= 0, right = left_face(i, j, turn_right) >= 0;
          const int next = right ? turn_right : left ? turn_left : d;
          if (next != d) ring.emplace_back(xs[static_cast<std::size_t>(i)], ys[static_cast<std::size_t>(j)]);
          d = next;
        } while (!(i == i0 && j == j0 && d == d0));
        // The ring starts at its first corner (the walk started mid-edge or at one).
        CPolygon polygon(ring.begin(), ring.end());
        if (is_outer) {
          outer[static_cast<std::size_t>(f)] = std::move(polygon);
        } else {
          holes[static_cast<std::size_t>(f)].push_back(std::move(polygon));
        }
      }
    }
  }
  std::vector<CPolygonWithHoles> polygons;
  polygons.reserve(static_cast<std::size_t>(faces));
  for (int f = 0; f < faces; ++f) {
    polygons.emplace_back(std::move(outer[static_cast<std::size_t>(f)]), holes[static_cast<std::size_t>(f)].begin(),
                          holes[static_cast<std::size_t>(f)].end());
  }
  return make_region(std::move(polygons));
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
  const auto cells = compress(*box, rects, xs, ys);
  if (!cells) return std::nullopt;
  return trace_free_cells(xs, ys, *cells);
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
  const auto cells = compress(*box, rects, dx, dy);
  if (!cells) return std::nullopt;
  // Exact numbers for the distinct coordinates only.
  std::vector<FT> xs, ys;
  xs.reserve(dx.size());
  ys.reserve(dy.size());
  for (const Decimal& d : dx) xs.push_back(to_ft(d));
  for (const Decimal& d : dy) ys.push_back(to_ft(d));
  return trace_free_cells(xs, ys, *cells);
}

}  // namespace cspace::detail
