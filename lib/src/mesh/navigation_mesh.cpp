// SPDX-License-Identifier: MIT
// NavigationMesh: the free region's constrained Delaunay triangulation (CGAL) as flat arrays,
// query placement, and the search (polyanya.cpp).
#include <cspace/error.hpp>
#include <cspace/navigation_mesh.hpp>

#include "detail/assert.hpp"
#include "detail/rational.hpp"
#include "mesh/mesh.hpp"
#include "visibility/query_region.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <limits>
#include <utility>

namespace cspace {

namespace mesh = detail::mesh;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Finds a triangle near a point (a hint for exact placement): the triangulation's own walk,
// in doubles. Kept behind an interface so the mesh holds whichever kernel built it.
class Locator {
 public:
  virtual ~Locator() = default;
  /// A free triangle at or near (x, y), or -1.
  virtual int near(double x, double y) const = 0;
};

template <class K>
class Cdt final : public Locator {
 public:
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<K, CGAL::Triangulation_face_base_with_info_2<int, K>>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Triangulation = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;
  using Point = typename K::Point_2;

  // Triangulates the boundary's nodes with its edges as constraints and fills `out` with the
  // free triangles: those left of a boundary edge, and those reached from them without
  // crossing one.
  Cdt(const detail::Boundary& boundary, const std::vector<Point>& points, mesh::Mesh& out) {
    // Boundary nodes where the boundary runs straight on (one wedge, turn 0: where two of the
    // union's pieces met along a line) are left out, and the edges through them joined into one
    // constraint: a path never bends there, and fewer vertices mean fewer triangles to search.
    const auto& nodes = boundary.nodes();
    const int n = static_cast<int>(nodes.size());
    std::vector<char> keep(static_cast<std::size_t>(n), 1);
    for (int i = 0; i < n; ++i) {
      const auto& node = nodes[static_cast<std::size_t>(i)];
      keep[static_cast<std::size_t>(i)] = !(node.wedges.size() == 1 && node.turns.size() == 1 && node.turns[0] == 0);
    }
    std::vector<std::pair<Point, int>> with_ids;
    with_ids.reserve(points.size());
    for (int i = 0; i < n; ++i) {
      if (keep[static_cast<std::size_t>(i)]) with_ids.emplace_back(points[static_cast<std::size_t>(i)], i);
    }
    cdt_.insert(with_ids.begin(), with_ids.end());
    std::vector<typename Triangulation::Vertex_handle> handle(static_cast<std::size_t>(n));
    for (auto v : cdt_.finite_vertex_handles()) handle[static_cast<std::size_t>(v->info())] = v;
    // The constraints, each from a kept node to the next kept node along its ring.
    std::vector<std::pair<int, int>> constraints;
    for (const auto& ring : boundary.rings()) {
      std::size_t first = 0;
      while (first < ring.size() && !keep[static_cast<std::size_t>(ring.nodes[first])]) ++first;
      CSPACE_ASSERT(first < ring.size(), "a boundary ring has a corner");
      int from = ring.nodes[first];
      for (std::size_t k = 1; k <= ring.size(); ++k) {
        const int v = ring.nodes[(first + k) % ring.size()];
        if (!keep[static_cast<std::size_t>(v)]) continue;
        constraints.emplace_back(from, v);
        from = v;
      }
    }
    for (const auto& [a, b] : constraints) cdt_.insert_constraint(handle[static_cast<std::size_t>(a)], handle[static_cast<std::size_t>(b)]);
    for (auto f : cdt_.all_face_handles()) f->info() = -1;
    std::vector<typename Triangulation::Face_handle> stack;
    int count = 0;
    for (const auto& [a, b] : constraints) {
      typename Triangulation::Face_handle f;
      int i;
      const bool found = cdt_.is_edge(handle[static_cast<std::size_t>(a)], handle[static_cast<std::size_t>(b)], f, i);
      CSPACE_ASSERT(found, "every boundary constraint is an edge of the triangulation");
      if (f->vertex(cdt_.ccw(i)) != handle[static_cast<std::size_t>(a)]) {
        const auto g = f->neighbor(i);
        i = cdt_.mirror_index(f, i);
        f = g;
      }
      if (f->info() >= 0) continue;
      f->info() = count++;
      stack.push_back(f);
      while (!stack.empty()) {
        const auto h = stack.back();
        stack.pop_back();
        CSPACE_ASSERT(!cdt_.is_infinite(h), "the free region is closed by its boundary");
        for (int k = 0; k < 3; ++k) {
          if (h->is_constrained(k)) continue;
          const auto g = h->neighbor(k);
          if (g->info() >= 0) continue;
          g->info() = count++;
          stack.push_back(g);
        }
      }
    }
    out.tris.assign(static_cast<std::size_t>(count), {});
    for (auto f : cdt_.all_face_handles()) {
      if (f->info() < 0) continue;
      mesh::Triangle& t = out.tris[static_cast<std::size_t>(f->info())];
      for (int k = 0; k < 3; ++k) {
        t.v[k] = f->vertex(k)->info();
        const auto g = f->neighbor(k);
        const bool open = !f->is_constrained(k) && g->info() >= 0;
        t.nb[k] = open ? g->info() : -1;
        t.nb_edge[k] = static_cast<signed char>(open ? cdt_.mirror_index(f, k) : -1);
      }
    }
  }

  int near(double x, double y) const override {
    // The last face found on this thread, as the next walk's start (queries on one thread tend
    // to be near one another); only when it is this triangulation's.
    thread_local Hint hint;
    typename Triangulation::Face_handle start;
    if (hint.owner == id_) start = hint.face;
    const auto f = cdt_.locate(Point(x, y), start);
    if (f == typename Triangulation::Face_handle()) return -1;
    hint = {id_, f};
    if (!cdt_.is_infinite(f) && f->info() >= 0) return f->info();
    // In an obstacle's face (a point on the boundary, or a rounding off it): a free neighbour.
    for (int k = 0; k < 3; ++k) {
      const auto g = f->neighbor(k);
      if (!cdt_.is_infinite(g) && g->info() >= 0) return g->info();
    }
    return -1;
  }

 private:
  struct Hint {
    std::uint64_t owner = 0;
    typename Triangulation::Face_handle face;
  };
  Triangulation cdt_;
  std::uint64_t id_ = next_id();  // tells this triangulation's hints from another's
  static std::uint64_t next_id() {
    static std::atomic<std::uint64_t> ids{0};
    return ++ids;
  }
};

// The decimal as a double when it is one exactly (at most 2^53 in units of its last binary
// digit, and not tiny), without GMP; nothing otherwise.
std::optional<double> exact_double(const Decimal& d) {
  if (d.sign() == 0) return 0.0;
  const std::string& digits = d.digits();
  if (digits.size() > 17) return std::nullopt;
  std::uint64_t m = 0;
  for (char c : digits) m = m * 10 + static_cast<std::uint64_t>(c - '0');
  constexpr std::uint64_t kLimit = std::uint64_t{1} << 53;
  const int e = d.exponent();
  double v;
  if (e >= 0) {
    if (e > 15) return std::nullopt;
    for (int i = 0; i < e; ++i) {
      if (m > kLimit) return std::nullopt;
      m *= 10;
    }
    if (m >= kLimit) return std::nullopt;
    v = static_cast<double>(m);
  } else {
    // m / 10^k = (m / 5^k) / 2^k: a double exactly when 5^k divides m.
    const int k = -e;
    if (k > 22) return std::nullopt;
    std::uint64_t five = 1;
    for (int i = 0; i < k; ++i) five *= 5;
    if (m % five != 0) return std::nullopt;
    m /= five;
    if (m >= kLimit) return std::nullopt;
    v = std::ldexp(static_cast<double>(m), -k);
  }
  if (v < 1e-100) return std::nullopt;
  return d.sign() < 0 ? -v : v;
}

// The exact nodes of a query's start and goal, written into `s` and `t` (a thread's own, reused
// query after query: an ExactNode's GMP numbers cost allocations to make and to free). In a mesh
// whose vertices are all doubles exactly, a start and goal that are doubles too (cell centres,
// integers) skip the rationals: every predicate and distance then reads the doubles only, and
// exact_length() takes the rationals from the doubles. Otherwise both points get rationals: the
// exact stages would compute a doubles-only point's rationals (with_rationals) at every call
// that pairs it with a rational one.
void query_nodes(const ExactPoint2& start, const ExactPoint2& goal, bool doubles_mesh, detail::ExactNode& s, detail::ExactNode& t) {
  const std::optional<double> c[4] = {exact_double(start.x), exact_double(start.y), exact_double(goal.x), exact_double(goal.y)};
  if (!(doubles_mesh && c[0] && c[1] && c[2] && c[3])) {
    s = detail::make_node(detail::to_mpq(start.x), detail::to_mpq(start.y));
    t = detail::make_node(detail::to_mpq(goal.x), detail::to_mpq(goal.y));
    return;
  }
  auto set = [](detail::ExactNode& n, double x, double y) {
    n.x = x;
    n.y = y;
    n.err = 0.0;
    n.doubles_exact = true;
    n.rationals = false;  // qx, qy, X, Y, D are stale and never read (see above)
  };
  set(s, *c[0], *c[1]);
  set(t, *c[2], *c[3]);
}

}  // namespace

struct NavigationMesh::Impl {
  std::unique_ptr<detail::QueryRegion> region;
  Pinches pinches = Pinches::open;
  bool line_of_sight = true;
  mesh::Mesh mesh;
  std::unique_ptr<Locator> locator;
  bool doubles = false;  // every vertex's coordinates are doubles exactly
  double build_seconds = 0, mesh_seconds = 0;
  // Buckets over the mesh's bounding box, each with a free triangle at or near its centre: where
  // a query point's walk starts (CGAL's locate from the last point found cost more than the
  // rest of a short query).
  struct Buckets {
    double x0 = 0, y0 = 0, sx = 1, sy = 1;  // lower left corner, buckets per unit
    int nx = 0, ny = 0;
    std::vector<int> seed;  // per bucket, row by row: a free triangle, or -1
    int at(double x, double y) const {
      // Clamped in doubles first: a point far outside (or a huge coordinate) must not overflow.
      double fx = (x - x0) * sx, fy = (y - y0) * sy;
      fx = fx >= 0 ? std::min(fx, nx - 1.0) : 0.0;
      fy = fy >= 0 ? std::min(fy, ny - 1.0) : 0.0;
      return static_cast<int>(fy) * nx + static_cast<int>(fx);
    }
  } buckets;

  void build_buckets() {
    const auto& nodes = *mesh.nodes;
    if (mesh.tris.empty()) return;
    double x0 = nodes[0].x, y0 = nodes[0].y, x1 = x0, y1 = y0;
    for (const auto& n : nodes) {
      x0 = std::min(x0, n.x), y0 = std::min(y0, n.y), x1 = std::max(x1, n.x), y1 = std::max(y1, n.y);
    }
    const double w = x1 - x0, h = y1 - y0;
    if (!(w > 0 && h > 0 && std::isfinite(w) && std::isfinite(h))) return;
    // About one bucket for two triangles, shaped like the box.
    const double cells = std::clamp(static_cast<double>(mesh.tris.size()) / 2, 1.0, 1048576.0);
    const int nx = static_cast<int>(std::clamp(std::round(std::sqrt(cells * w / h)), 1.0, cells));
    const int ny = static_cast<int>(std::clamp(std::round(cells / nx), 1.0, cells));
    buckets.x0 = x0, buckets.y0 = y0, buckets.nx = nx, buckets.ny = ny;
    buckets.sx = nx / w, buckets.sy = ny / h;
    buckets.seed.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), -1);
    // Row by row, snaking, so each locate walks from the last one's face.
    for (int iy = 0; iy < ny; ++iy) {
      for (int k = 0; k < nx; ++k) {
        const int ix = iy % 2 ? nx - 1 - k : k;
        const double x = x0 + (ix + 0.5) * w / nx, y = y0 + (iy + 0.5) * h / ny;
        buckets.seed[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(ix)] = locator->near(x, y);
      }
    }
  }

  // Walks from the point's bucket's triangle towards it, across any edge it lies strictly
  // beyond (exact orientations), to a triangle that holds it: the place, or tri -1 when the
  // walk meets the boundary or goes on too long (the point may still be free: the caller looks
  // further).
  mesh::Place walk(const mesh::Points& points, int p) const {
    if (buckets.seed.empty()) return {};
    const detail::ExactNode& q = points[p];
    int t = buckets.seed[static_cast<std::size_t>(buckets.at(q.x, q.y))];
    int from = -1;  // the triangle just left: not straight back
    for (int step = 0; t >= 0 && step < 256; ++step) {
      const mesh::Triangle& tr = mesh.tris[static_cast<std::size_t>(t)];
      int beyond = -1;
      for (int j = 0; j < 3; ++j) {
        const int k = (j + step) % 3;  // the first edge tried turns round: no cycling on one pattern
        if (tr.nb[k] == from && from >= 0) continue;
        if (points.orient(tr.v[(k + 1) % 3], tr.v[(k + 2) % 3], p) < 0) {
          beyond = k;
          break;
        }
      }
      if (beyond < 0) return mesh::place_in(mesh, points, t, p);
      from = t;
      t = tr.nb[beyond];
    }
    return {};
  }

  // The exact place of point id `p` of `points` in the mesh, or kind face with tri -1 when it
  // is not in the closed free region.
  mesh::Place place(const mesh::Points& points, int p) const {
    if (const mesh::Place at = walk(points, p); at.tri >= 0) return at;
    const detail::ExactNode& q = points[p];
    const int hint = locator->near(q.x, q.y);
    if (hint >= 0) {
      // The walk in doubles lands in the right triangle or next to it (the point may be a
      // rounding away from where its double is): try it and its neighbours' neighbours.
      const mesh::Place at = mesh::place_in(mesh, points, hint, p);
      if (at.tri >= 0) return at;
      const mesh::Triangle& t = mesh.tris[static_cast<std::size_t>(hint)];
      for (int v : t.v) {
        for (int i = mesh.fan_start[static_cast<std::size_t>(v)]; i < mesh.fan_start[static_cast<std::size_t>(v) + 1]; ++i) {
          const mesh::Place near = mesh::place_in(mesh, points, mesh.fan[static_cast<std::size_t>(i)].tri, p);
          if (near.tri >= 0) return near;
        }
      }
    }
    // Not found near the hint: every triangle (points outside the free region end here, and
    // the caller then finds out why).
    for (int t = 0; t < static_cast<int>(mesh.tris.size()); ++t) {
      const mesh::Place at = mesh::place_in(mesh, points, t, p);
      if (at.tri >= 0) return at;
    }
    return {};
  }
};

NavigationMesh::NavigationMesh(const Scene& scene, const NavigationMeshOptions& options) : impl_(std::make_unique<Impl>()) {
  const auto t0 = Clock::now();
  Impl& m = *impl_;
  m.pinches = options.pinches;
  m.line_of_sight = options.line_of_sight;
  m.region = std::make_unique<detail::QueryRegion>(scene, options.robot, options.theta_degrees);
  const auto t1 = Clock::now();
  const detail::Boundary& outline = m.region->outline();
  const auto& nodes = outline.nodes();
  if (nodes.size() >= static_cast<std::size_t>(std::numeric_limits<int>::max() / 4)) throw InvalidArgument("too many vertices for a navigation mesh");
  m.mesh.nodes = &nodes;
  if (!nodes.empty()) {
    // Coordinates that are doubles exactly are triangulated with CGAL's filtered double kernel
    // (its predicates are exact); others with the exact-construction kernel.
    const bool doubles = std::all_of(nodes.begin(), nodes.end(), [](const detail::BoundaryNode& n) { return n.doubles_exact; });
    m.doubles = doubles;
    if (doubles) {
      using K = CGAL::Exact_predicates_inexact_constructions_kernel;
      std::vector<K::Point_2> points;
      points.reserve(nodes.size());
      for (const auto& n : nodes) points.emplace_back(n.x, n.y);
      m.locator = std::make_unique<Cdt<K>>(outline, points, m.mesh);
    } else {
      using K = detail::Kernel;
      std::vector<K::Point_2> points;
      points.reserve(nodes.size());
      for (const auto& n : nodes) points.push_back(n.exact);
      m.locator = std::make_unique<Cdt<K>>(outline, points, m.mesh);
    }
  }
  m.mesh.finish();
  m.mesh.label_components(m.pinches == Pinches::open);
  m.build_buckets();
  m.mesh_seconds = seconds_since(t1);
  m.build_seconds = seconds_since(t0);
}

NavigationMesh::~NavigationMesh() = default;
NavigationMesh::NavigationMesh(NavigationMesh&&) noexcept = default;
NavigationMesh& NavigationMesh::operator=(NavigationMesh&&) noexcept = default;

std::size_t NavigationMesh::vertex_count() const { return static_cast<std::size_t>(impl_->mesh.used_vertices); }
std::size_t NavigationMesh::triangle_count() const { return impl_->mesh.tris.size(); }
std::vector<std::array<Point2, 3>> NavigationMesh::triangles() const {
  const Impl& m = *impl_;
  std::vector<std::array<Point2, 3>> out;
  out.reserve(m.mesh.tris.size());
  for (const mesh::Triangle& t : m.mesh.tris) {
    std::array<Point2, 3> tri;
    for (int k = 0; k < 3; ++k) {
      const auto& n = (*m.mesh.nodes)[static_cast<std::size_t>(t.v[k])];
      tri[static_cast<std::size_t>(k)] = Point2(n.x, n.y);
    }
    out.push_back(tri);
  }
  return out;
}
const Region& NavigationMesh::free_region() const { return impl_->region->free(); }
double NavigationMesh::build_seconds() const { return impl_->build_seconds; }
double NavigationMesh::mesh_seconds() const { return impl_->mesh_seconds; }
Pinches NavigationMesh::pinches() const { return impl_->pinches; }

ShortestPath NavigationMesh::shortest_path(const ExactPoint2& start, const ExactPoint2& goal) const {
  const Impl& m = *impl_;
  ShortestPath result;
  const auto t0 = Clock::now();
  thread_local detail::ExactNode s, t;
  query_nodes(start, goal, m.doubles, s, t);
  const mesh::Points points(m.mesh, s, t);
  const mesh::Place from = m.mesh.tris.empty() ? mesh::Place{} : m.place(points, points.start());
  const mesh::Place to = m.mesh.tris.empty() ? mesh::Place{} : m.place(points, points.goal());
  for (const auto& [place, at, is_start] : {std::tuple{from, &start, true}, std::tuple{to, &goal, false}}) {
    if (place.tri >= 0) continue;
    const detail::QueryRegion::Placed refused = m.region->refuse(*at, is_start);
    result.status = refused.status;
    result.reason = refused.reason;
    result.obstacle = refused.obstacle;
    return result;
  }
  result.connect_seconds = seconds_since(t0);
  if (start == goal) {
    result.status = PathStatus::found;
    result.points = {start.approx(), goal.approx()};
    return result;
  }
  const auto t1 = Clock::now();
  // Different connected parts: no path, without a search (which would sweep the whole part).
  thread_local mesh::Found found;  // its points buffer reused query after query
  found.reached = false;
  found.points.clear();
  found.expanded = found.generated = 0;
  if (mesh::connected(m.mesh, from, to)) {
    std::size_t crossed = 0;
    if (m.line_of_sight && mesh::line_of_sight(m.mesh, points, from, crossed) > 0) {
      found.reached = true;
      found.points.push_back(points.start());
      found.points.push_back(points.goal());
      found.generated = crossed;
    } else {
      mesh::search(m.mesh, points, from, to, m.pinches == Pinches::open, found);
    }
  }
  result.search_seconds = seconds_since(t1);
  result.settled = found.expanded;
  result.query_edges = found.generated;
  if (!found.reached) {
    result.status = PathStatus::no_path;
    result.reason = m.pinches == Pinches::closed ? "start and goal are in different components of the free region (pinches closed)"
                                                 : "start and goal are in different components of the free region";
    return result;
  }
  result.status = PathStatus::found;
  // The reported length is the nearest double of the exact sum, as the visibility graph's. A
  // start or goal at a corner is listed once.
  thread_local std::vector<const detail::ExactNode*> path;
  path.clear();
  result.points.reserve(found.points.size() + 1);
  for (int id : found.points) {
    const detail::ExactNode& at = points[id];
    if (!path.empty() && detail::same_point(at, *path.back())) continue;
    path.push_back(&at);
    result.points.emplace_back(at.x, at.y);
  }
  if (result.points.size() == 1) result.points.push_back(result.points.front());
  result.length = detail::exact_length(path);
  return result;
}

}  // namespace cspace
