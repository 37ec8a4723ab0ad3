// SPDX-License-Identifier: MIT
// Rasterising a scene into a grid, exactly: a cell is blocked when its interior meets an
// obstacle's interior.
//
// Every point of a polygon's boundary is a limit of interior points, so a cell's open interior
// meets the obstacle's interior exactly when (1) some boundary edge passes through the open
// cell, or (2) no edge does and the cell's centre lies inside the obstacle. (1) walks each edge
// through the columns it spans; (2) counts boundary crossings left of each cell centre along the
// row's centre line (even-odd rule, holes included). Both work in cell units, where the grid
// lines are the integers, with exact rationals. O(cells of the obstacles' boxes + cells the edges
// pass + crossings of row centre lines), instead of one polygon test per cell.
#include <cspace/error.hpp>
#include <cspace/grid.hpp>

#include "detail/rational.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

namespace cspace {
namespace {

struct CellPoint {
  mpq_class u, v;  // u: columns from the left bound, v: rows down from the top bound
};

int floor_int(const mpq_class& q) {
  mpz_class r;
  mpz_fdiv_q(r.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  return r.fits_sint_p() ? static_cast<int>(r.get_si()) : (sgn(r) < 0 ? INT_MIN / 2 : INT_MAX / 2);
}

int ceil_int(const mpq_class& q) {
  mpz_class r;
  mpz_cdiv_q(r.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  return r.fits_sint_p() ? static_cast<int>(r.get_si()) : (sgn(r) < 0 ? INT_MIN / 2 : INT_MAX / 2);
}

class Rasterizer {
 public:
  Rasterizer(GridMap& map, const ExactBox2& bounds, const Decimal& cell_size)
      : map_(map), x0_(detail::to_mpq(bounds.min.x)), y1_(detail::to_mpq(bounds.max.y)),
        s_(detail::to_mpq(cell_size)) {}

  void add(const PolygonWithHoles& shape) {
    std::vector<std::vector<CellPoint>> rings;
    rings.push_back(to_cells(shape.outer));
    for (const Polygon& h : shape.holes) rings.push_back(to_cells(h));
    // The rows and columns the obstacle's box covers.
    mpq_class umin = rings[0][0].u, umax = umin, vmin = rings[0][0].v, vmax = vmin;
    for (const CellPoint& p : rings[0]) {
      umin = std::min(umin, p.u), umax = std::max(umax, p.u);
      vmin = std::min(vmin, p.v), vmax = std::max(vmax, p.v);
    }
    c0_ = std::max(0, floor_int(umin)), c1_ = std::min(map_.width() - 1, ceil_int(umax) - 1);
    r0_ = std::max(0, floor_int(vmin)), r1_ = std::min(map_.height() - 1, ceil_int(vmax) - 1);
    if (c0_ > c1_ || r0_ > r1_) return;
    crossings_.assign(static_cast<std::size_t>(r1_ - r0_ + 1), {});
    for (const auto& ring : rings) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const CellPoint& a = ring[i];
        const CellPoint& b = ring[(i + 1) % ring.size()];
        mark_cells_passed(a, b);
        record_crossings(a, b);
      }
    }
    for (int r = r0_; r <= r1_; ++r) {
      std::vector<int>& xs = crossings_[static_cast<std::size_t>(r - r0_)];
      std::sort(xs.begin(), xs.end());
      // Cell c's centre is inside when an odd number of crossings lie left of it.
      std::size_t k = 0;
      bool inside = false;
      for (int c = c0_; c <= c1_; ++c) {
        while (k < xs.size() && xs[k] <= c) inside = !inside, ++k;
        if (inside) map_.set_blocked(c, r, true);
      }
    }
  }

 private:
  std::vector<CellPoint> to_cells(const Polygon& ring) const {
    std::vector<CellPoint> out;
    out.reserve(ring.vertices.size());
    for (const ExactPoint2& p : ring.vertices) {
      out.push_back({(detail::to_mpq(p.x) - x0_) / s_, (y1_ - detail::to_mpq(p.y)) / s_});
    }
    return out;
  }

  void block(int c, int r) {
    if (c >= c0_ && c <= c1_ && r >= r0_ && r <= r1_) map_.set_blocked(c, r, true);
  }

  // Blocks the cells whose open interior the closed segment a-b meets.
  void mark_cells_passed(const CellPoint& p, const CellPoint& q) {
    const bool forward = p.u <= q.u;
    const CellPoint& a = forward ? p : q;
    const CellPoint& b = forward ? q : p;
    if (a.u == b.u) {
      // Vertical: on a grid line it meets no open cell; otherwise one column, every row it spans.
      const int c = floor_int(a.u);
      if (c == a.u) return;
      mark_rows(c, std::min(a.v, b.v), std::max(a.v, b.v));
      return;
    }
    const mpq_class slope = (b.v - a.v) / (b.u - a.u);
    const int first = std::max(c0_, floor_int(a.u)), last = std::min(c1_, ceil_int(b.u) - 1);
    for (int c = first; c <= last; ++c) {
      // The part of the segment over the open column (c, c + 1), between u = lo and u = hi.
      const mpq_class lo = std::max(a.u, mpq_class(c)), hi = std::min(b.u, mpq_class(c + 1));
      if (lo >= hi) continue;
      const mpq_class v_lo = a.v + (lo - a.u) * slope, v_hi = a.v + (hi - a.u) * slope;
      if (v_lo == v_hi) {
        // Horizontal: on a grid line it meets no open cell.
        const int r = floor_int(v_lo);
        if (r != v_lo) block(c, r);
        continue;
      }
      mark_rows(c, std::min(v_lo, v_hi), std::max(v_lo, v_hi));
    }
  }

  // Column c, the open rows (r, r + 1) that meet the open interval (lo, hi).
  void mark_rows(int c, const mpq_class& lo, const mpq_class& hi) {
    if (c < c0_ || c > c1_) return;
    const int first = std::max(r0_, floor_int(lo)), last = std::min(r1_, ceil_int(hi) - 1);
    for (int r = first; r <= last; ++r) block(c, r);
  }

  // Where a-b crosses the centre lines v = r + 1/2 of the rows (half-open rule, so a vertex on
  // the line counts once): the number of cell centres at or left of the crossing, i.e. the
  // first column whose centre has it on the left.
  void record_crossings(const CellPoint& a, const CellPoint& b) {
    if (a.v == b.v) return;
    const CellPoint& low = a.v < b.v ? a : b;
    const CellPoint& high = a.v < b.v ? b : a;
    // Rows with low.v <= r + 1/2 < high.v.
    const mpq_class half(1, 2);
    const int first = std::max(r0_, ceil_int(low.v - half)), last = std::min(r1_, ceil_int(high.v - half) - 1);
    const mpq_class slope = (high.u - low.u) / (high.v - low.v);
    for (int r = first; r <= last; ++r) {
      const mpq_class u = low.u + (mpq_class(r) + half - low.v) * slope;
      crossings_[static_cast<std::size_t>(r - r0_)].push_back(floor_int(u - half) + 1);
    }
  }

  GridMap& map_;
  const mpq_class x0_, y1_, s_;
  int c0_ = 0, c1_ = -1, r0_ = 0, r1_ = -1;
  std::vector<std::vector<int>> crossings_;
};

}  // namespace

GridMap GridMap::rasterize(const Scene& scene, const Decimal& cell_size) {
  if (!scene.bounds) throw InvalidArgument("rasterising needs the scene's bounds");
  if (cell_size.sign() <= 0) throw InvalidArgument("the cell size must be positive");
  const ExactBox2& b = *scene.bounds;
  const double columns = std::ceil(((b.max.x - b.min.x).to_double()) / cell_size.to_double());
  const double rows = std::ceil(((b.max.y - b.min.y).to_double()) / cell_size.to_double());
  if (!(columns * rows <= static_cast<double>(std::int64_t{1} << 28))) {
    throw InvalidArgument("cell size " + cell_size.to_string() + " gives more than 2^28 cells");
  }
  // Exact check of the rounding: columns * s must reach xmax and (columns - 1) * s must not.
  auto count = [&](const Decimal& span, double estimate) {
    auto n = static_cast<std::int64_t>(estimate);
    while (n > 1 && Decimal(n - 1) * cell_size >= span) --n;
    while (Decimal(n) * cell_size < span) ++n;
    return static_cast<int>(std::max<std::int64_t>(n, 1));
  };
  GridMap map(count(b.max.x - b.min.x, columns), count(b.max.y - b.min.y, rows));
  Rasterizer rasterizer(map, b, cell_size);
  for (const Obstacle& o : scene.obstacles) rasterizer.add(o.shape);
  return map;
}

}  // namespace cspace
