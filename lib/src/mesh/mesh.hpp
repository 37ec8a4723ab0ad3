// SPDX-License-Identifier: MIT
// Private (mesh module): the triangulated free region as flat arrays, exact predicates over its
// vertices and two query points, and Polyanya's interval search on it. No CGAL type here: the
// triangulation is built in navigation_mesh.cpp and handed over as indices.
#pragma once

#include "boundary/boundary.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace cspace::detail::mesh {

/// A free triangle: vertices (node ids of the boundary) counter-clockwise; nb[i] is the free
/// triangle across the edge opposite v[i] (edge i runs v[i+1] -> v[i+2]), or -1 where that edge
/// is on the boundary; nb_edge[i] is the same edge's index in nb[i].
struct Triangle {
  int v[3];
  int nb[3];
  signed char nb_edge[3];
};

/// A free triangle at a vertex: v[corner] is the vertex.
struct FanEntry {
  int tri;
  int corner;
};

/// The triangulated free region. Every vertex is a boundary node, so every vertex has boundary
/// edges, and its free triangles fall into sectors: maximal counter-clockwise runs between two
/// boundary edges. A vertex with two or more sectors is a pinch.
struct Mesh {
  const std::vector<BoundaryNode>* nodes = nullptr;
  std::vector<Triangle> tris;
  std::vector<int> fan_start;     // per vertex, into fan (vertices + 1 entries)
  std::vector<FanEntry> fan;      // per vertex, its triangles counter-clockwise, sector by sector
  std::vector<int> sector_start;  // per vertex, into sector_first (vertices + 1 entries)
  std::vector<int> sector_first;  // fan index where each sector begins (it ends where the next does)
  std::vector<char> corner;       // per vertex: a path may bend here (a convex corner, or a pinch)
  std::vector<double> xy;         // per vertex its doubles x, y, side by side (the predicates' fast path reads these)
  std::vector<char> halves;       // per vertex: small_halves() of its coordinates
  bool all_halves = false;        // every vertex has small_halves() coordinates
  std::vector<char> pinch;        // per vertex: two or more sectors
  std::vector<int> component;      // per triangle: its connected part of the free region (set by label_components)
  int used_vertices = 0;           // vertices with triangles (straight boundary nodes are left out)
  int vertices() const { return static_cast<int>(fan_start.size()) - 1; }
  /// Builds the fans, sectors and corner flags from `tris` (counter-clockwise runs; throws
  /// InternalError when a vertex has no boundary edge).
  void finish();
  /// Labels the triangles' connected parts: across shared edges, and with open pinches also
  /// through pinch vertices (from one sector into another).
  void label_components(bool open_pinches);
};

/// The mesh vertices plus the two query points, ids vertices() and vertices() + 1, with exact
/// orientation (a floating-point filter with an error bound, then the exact stage).
class Points {
 public:
  Points(const Mesh& mesh, const ExactNode& start, const ExactNode& goal)
      : nodes_(mesh.nodes->data()), xy_(mesh.xy.data()), halves_(mesh.halves.data()), n_(mesh.vertices()), start_(start), goal_(goal),
        q_{start.x, start.y, goal.x, goal.y}, start_halves_(small_halves(start)), goal_halves_(small_halves(goal)),
        all_halves_(mesh.all_halves && start_halves_ && goal_halves_) {}
  const ExactNode& operator[](int i) const { return i < n_ ? nodes_[i] : (i == n_ ? start_ : goal_); }
  int start() const { return n_; }
  int goal() const { return n_ + 1; }
  /// Every point has small_halves() coordinates (so every nonzero difference is at least 1/2).
  bool all_halves() const { return all_halves_; }
  /// Point i's doubles x, y.
  const double* xy(int i) const { return i < n_ ? xy_ + 2 * static_cast<std::ptrdiff_t>(i) : q_ + 2 * (i - n_); }
  /// Sign of the turn a -> b -> c: +1 left, -1 right, 0 collinear (exact).
  [[gnu::always_inline]] int orient(int a, int b, int c) const {
    if (all_halves_ || (halves(a) && halves(b) && halves(c))) {
      // Exact as computed (see small_halves()).
      const double* p = xy(a);
      const double* q = xy(b);
      const double* r = xy(c);
      const double d = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
      return d > 0 ? 1 : (d < 0 ? -1 : 0);
    }
    return filtered_orient(a, b, c);
  }
  /// a - b as exact_delta() gives it (for half-integer points the doubles' difference is exact).
  [[gnu::always_inline]] void delta(int a, int b, double& dx, double& dy) const {
    if (all_halves_ || (halves(a) && halves(b))) {
      const double* p = xy(a);
      const double* q = xy(b);
      dx = p[0] - q[0];
      dy = p[1] - q[1];
      return;
    }
    exact_delta((*this)[a], (*this)[b], dx, dy);
  }
  /// |a - b| as exact_distance() gives it.
  double distance(int a, int b) const {
    if (all_halves_ || (halves(a) && halves(b))) {
      // Differences are multiples of 1/2 below 2^26: the squares neither under- nor overflow,
      // as exact_distance() requires of this formula.
      double dx, dy;
      delta(a, b, dx, dy);
      return std::sqrt(dx * dx + dy * dy);
    }
    return exact_distance((*this)[a], (*this)[b]);
  }

 private:
  int filtered_orient(int a, int b, int c) const;
  bool halves(int i) const { return i < n_ ? halves_[i] != 0 : (i == n_ ? start_halves_ : goal_halves_); }
  const BoundaryNode* nodes_;
  const double* xy_;
  const char* halves_;
  int n_;
  const ExactNode& start_;
  const ExactNode& goal_;
  double q_[4];  // the start's and the goal's doubles
  bool start_halves_, goal_halves_;
  bool all_halves_;  // every point has small_halves() coordinates: no per-point check
};

/// Where a query point lies in the mesh: in a triangle, inside one of its edges, or at a vertex.
struct Place {
  enum class Kind { face, edge, vertex } kind = Kind::face;
  int tri = -1;     // a triangle containing the point
  int index = -1;   // edge: the edge's index in tri; vertex: the vertex's corner in tri
  int vertex = -1;  // vertex: its id
};

/// The closed triangle t's relation to point p: the place, or kind face with tri -1 when p is
/// outside it.
Place place_in(const Mesh& mesh, const Points& points, int t, int p);

/// Do two query places share a connected part? A place's parts are its triangle's, or at a
/// vertex every sector's (a start or goal at a pinch may use any of them).
bool connected(const Mesh& mesh, const Place& a, const Place& b);

/// Does the segment from the start to the goal of `points` lie in the closed free region, seen
/// by walking the triangles it crosses? +1 yes (it is the shortest path), 0 no (it crosses a
/// boundary edge), -1 undecided: the segment meets a mesh vertex or runs along an edge line
/// before the goal's triangle, or the start is at a vertex (the search decides those, under
/// either pinch model). Every
/// decision is an exact orientation; the walk visits the triangles in the segment's order, so
/// it costs the triangles crossed. `crossed` counts them.
int line_of_sight(const Mesh& mesh, const Points& points, const Place& start, std::size_t& crossed);

/// What one search found.
struct Found {
  bool reached = false;
  std::vector<int> points;  // point ids from start to goal: the start, the corners, the goal
  std::size_t expanded = 0, generated = 0;
};

/// Polyanya's search from the start to the goal of `points`, placed at `start` and `goal`, into
/// `found` (its points buffer reused). `open_pinches`: a path may go through a pinch from one
/// sector into another.
void search(const Mesh& mesh, const Points& points, const Place& start, const Place& goal, bool open_pinches, Found& found);

}  // namespace cspace::detail::mesh
