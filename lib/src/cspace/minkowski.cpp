// SPDX-License-Identifier: MIT
// Exact Minkowski sums, exact rotations and C-obstacles.
#include <cspace/error.hpp>
#include <cspace/minkowski.hpp>

#include "detail/cobstacle.hpp"
#include "detail/region_impl.hpp"

#include <CGAL/box_intersection_d.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_triangulation_decomposition_2.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <cmath>
#include <optional>
#include <iterator>

namespace cspace {

using detail::CPoint;
using detail::CPolygon;
using detail::CPolygonWithHoles;
using detail::FT;

namespace detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool is_convex_polygon(const CPolygonWithHoles& p) {
  return p.number_of_holes() == 0 && p.outer_boundary().is_convex();
}

// Sum of two convex polygons: the convex hull of all vertex sums.
CPolygon convex_sum(const CPolygon& a, const CPolygon& b) {
  std::vector<CPoint> sums;
  sums.reserve(a.size() * b.size());
  for (const CPoint& p : a.container()) {
    for (const CPoint& q : b.container()) sums.emplace_back(p.x() + q.x(), p.y() + q.y());
  }
  CPolygon hull;
  CGAL::convex_hull_2(sums.begin(), sums.end(), std::back_inserter(hull.container()));
  return hull;
}

}  // namespace

std::vector<CPolygon> convex_pieces(const CPolygonWithHoles& p) {
  if (is_convex_polygon(p)) return {p.outer_boundary()};
  std::vector<CPolygon> pieces;
  CGAL::Polygon_triangulation_decomposition_2<Kernel> decompose;
  decompose(p, std::back_inserter(pieces));
  return pieces;
}

namespace {

Region sum_of_convex_pieces(const CPolygonWithHoles& a, const CPolygonWithHoles& b) {
  const std::vector<CPolygon> pa = convex_pieces(a);
  const std::vector<CPolygon> pb = convex_pieces(b);
  std::vector<CPolygon> sums;
  sums.reserve(pa.size() * pb.size());
  for (const CPolygon& x : pa) {
    for (const CPolygon& y : pb) sums.push_back(counterclockwise(convex_sum(x, y)));
  }
  CGAL::Polygon_set_2<Kernel> set;
  set.join(sums.begin(), sums.end());
  std::vector<CPolygonWithHoles> out;
  set.polygons_with_holes(std::back_inserter(out));
  return make_region(std::move(out));
}

}  // namespace

Region minkowski_sum_exact(const CPolygonWithHoles& a, const CPolygonWithHoles& b,
                           MinkowskiMethod method) {
  const bool holes = a.number_of_holes() > 0 || b.number_of_holes() > 0;
  if (method == MinkowskiMethod::automatic) {
    if (is_convex_polygon(a) && is_convex_polygon(b)) {
      return make_region({CPolygonWithHoles(counterclockwise(convex_sum(a.outer_boundary(), b.outer_boundary())))});
    }
    method = holes ? MinkowskiMethod::convex_pieces : MinkowskiMethod::reduced_convolution;
  }
  switch (method) {
    case MinkowskiMethod::convex_pieces:
      return sum_of_convex_pieces(a, b);
    case MinkowskiMethod::full_convolution:
      if (holes) throw InvalidArgument("full convolution does not take polygons with holes");
      return make_region({oriented(CGAL::minkowski_sum_by_full_convolution_2(a.outer_boundary(),
                                                                             b.outer_boundary()))});
    case MinkowskiMethod::reduced_convolution:
    case MinkowskiMethod::automatic:
      break;
  }
  CPolygonWithHoles sum;
  if (b.number_of_holes() == 0) {
    sum = CGAL::minkowski_sum_by_reduced_convolution_2(a, b.outer_boundary());
  } else if (a.number_of_holes() == 0) {
    sum = CGAL::minkowski_sum_by_reduced_convolution_2(b, a.outer_boundary());
  } else {
    sum = CGAL::minkowski_sum_by_reduced_convolution_2(a, b);
  }
  return make_region({oriented(std::move(sum))});
}

RationalRotation rational_rotation(double theta_degrees) {
  if (!std::isfinite(theta_degrees)) throw InvalidArgument("heading must be a finite angle");
  RationalRotation r;
  ExactRotation& info = r.info;
  info.requested_degrees = theta_degrees;
  // θ = 90°·quotient + rest with |rest| ≤ 45°; IEEE remainder is exact, and remquo gives the
  // quotient's low bits, which are all a quarter-turn count needs.
  int quotient = 0;
  const double rest = std::remquo(theta_degrees, 90.0, &quotient);
  info.quarter_turns = ((quotient % 4) + 4) % 4;
  // t = tan(rest / 2) in doubles (within a few 1e-16: |rest / 2| ≤ 22.5°, where tan is tame),
  // rounded to a multiple of 2^-40; scaling by a power of two and llround are exact.
  const double t = std::tan(rest * (kPi / 360.0));
  const std::int64_t n = std::llround(std::ldexp(t, 40));
  info.half_tangent = n;
  // sin = 2nM / (M² + n²), cos = (M² − n²) / (M² + n²) with M = 2^40: integers below 2^81.
  const mpz_class m = mpz_class(1) << 40;
  const mpz_class nz = static_cast<long>(n);
  const mpz_class d = m * m + nz * nz;
  FT::ET s(mpz_class(2 * nz * m), d), c(mpz_class(m * m - nz * nz), d);
  s.canonicalize();
  c.canonicalize();
  FT sin_rest(s), cos_rest(c);
  // Then the quarter turns: (sin, cos)(φ + 90°) = (cos φ, −sin φ).
  for (int k = 0; k < info.quarter_turns; ++k) {
    FT next_sin = cos_rest;
    cos_rest = -sin_rest;
    sin_rest = next_sin;
  }
  r.sin = sin_rest;
  r.cos = cos_rest;
  if (n == 0) {
    // Exactly the quarter turns: the rest was 0, or so small that the nearest t is 0.
    info.error_bound = rest == 0.0 ? 0.0 : kRotationTolerance;
    info.actual_degrees = theta_degrees - rest;
    return r;
  }
  // The angle used differs from the request by 2 atan(t') − rest (radians), t' = n / M: tiny, so
  // report it as the requested angle plus that difference (in doubles: a description, the bound
  // is what is guaranteed).
  const double used_half = std::atan(std::ldexp(static_cast<double>(n), -40));
  const double delta_degrees = (used_half - rest * (kPi / 360.0)) * (360.0 / kPi);
  info.actual_degrees = theta_degrees + delta_degrees;
  info.error_bound = kRotationTolerance;
  return r;
}

CPolygon reflected_robot(const Polygon& robot, const RationalRotation& rotation) {
  CPolygon out;
  for (const ExactPoint2& v : robot.vertices) {
    const FT x = to_ft(v.x), y = to_ft(v.y);
    // −R(θ)·v: rotate, then reflect through the origin (a rotation by π, orientation kept).
    out.push_back(CPoint(-(rotation.cos * x - rotation.sin * y), -(rotation.sin * x + rotation.cos * y)));
  }
  return counterclockwise(std::move(out));
}

Region cobstacle_exact(const CPolygonWithHoles& obstacle, const CPolygon& reflected_robot) {
  if (reflected_robot.is_empty()) return make_region({obstacle});
  return minkowski_sum_exact(obstacle, CPolygonWithHoles(reflected_robot), MinkowskiMethod::automatic);
}

}  // namespace detail

Region minkowski_sum(const PolygonWithHoles& a, const PolygonWithHoles& b, MinkowskiMethod method) {
  validate(a, "first summand");
  validate(b, "second summand");
  return detail::minkowski_sum_exact(detail::oriented(detail::to_cgal(a)),
                                     detail::oriented(detail::to_cgal(b)), method);
}

ExactRotation exact_rotation(double theta_degrees) {
  return detail::rational_rotation(theta_degrees).info;
}

namespace {

using detail::make_region;

CPolygon box_polygon(const FT& x0, const FT& y0, const FT& x1, const FT& y1) {
  CPolygon box;
  box.push_back(CPoint(x0, y0));
  box.push_back(CPoint(x1, y0));
  box.push_back(CPoint(x1, y1));
  box.push_back(CPoint(x0, y1));
  return box;
}

// Positions p with p + R(θ)·robot inside the closed enclosure E: (E ⊕ −R) minus the positions
// where the robot meets E's boundary, ∂E ⊕ −R (a union of convex hulls of an edge and a convex
// piece of −R). The robot is connected, so what is left has it strictly inside; regularising
// closes it again.
Region eroded(const Polygon& enclosure, const CPolygon& reflected) {
  const CPolygonWithHoles e(detail::counterclockwise(detail::to_cgal(enclosure)));
  const Region reachable = detail::minkowski_sum_exact(e, CPolygonWithHoles(reflected),
                                                       MinkowskiMethod::automatic);
  std::vector<CPolygon> pieces = detail::convex_pieces(CPolygonWithHoles(reflected));
  std::vector<Region> sweeps;
  for (auto edge = e.outer_boundary().edges_begin(); edge != e.outer_boundary().edges_end(); ++edge) {
    for (const CPolygon& piece : pieces) {
      std::vector<CPoint> sums;
      for (const CPoint& q : piece.container()) {
        sums.emplace_back(edge->source().x() + q.x(), edge->source().y() + q.y());
        sums.emplace_back(edge->target().x() + q.x(), edge->target().y() + q.y());
      }
      CPolygon hull;
      CGAL::convex_hull_2(sums.begin(), sums.end(), std::back_inserter(hull.container()));
      sweeps.push_back(make_region({CPolygonWithHoles(detail::counterclockwise(std::move(hull)))}));
    }
  }
  return reachable.subtracted(Region::union_of(sweeps));
}

// The box minus obstacles that are simple polygons, pairwise disjoint (not even touching) and
// strictly inside the box, is the box with the obstacles as holes: no Boolean operation is
// needed. Nothing when the obstacles do not qualify.
std::optional<Region> box_with_disjoint_holes(const CPolygon& box, const std::vector<Region>& blocked) {
  const CGAL::Bbox_2 frame = box.bbox();
  const FT x0 = box.left_vertex()->x(), x1 = box.right_vertex()->x();
  const FT y0 = box.bottom_vertex()->y(), y1 = box.top_vertex()->y();
  std::vector<const CPolygon*> polygons;
  for (const Region& r : blocked) {
    for (const CPolygonWithHoles& p : r.impl().polygons) {
      if (p.number_of_holes() > 0) return std::nullopt;
      polygons.push_back(&p.outer_boundary());
    }
  }
  // Edge k of a polygon runs from vertex k to vertex k + 1.
  using EdgeBox = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  using PolygonBox = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  std::vector<PolygonBox> boxes;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const CPolygon& p = *polygons[i];
    const CGAL::Bbox_2 b = p.bbox();
    if (!(b.xmin() > frame.xmin() && b.xmax() < frame.xmax() && b.ymin() > frame.ymin() && b.ymax() < frame.ymax())) {
      for (const CPoint& v : p.container()) {
        if (!(v.x() > x0 && v.x() < x1 && v.y() > y0 && v.y() < y1)) return std::nullopt;
      }
    }
    boxes.emplace_back(b, i);
  }
  std::vector<std::vector<EdgeBox>> edge_box_cache(polygons.size());
  auto edge_boxes = [&](std::size_t i) -> std::vector<EdgeBox>& {
    std::vector<EdgeBox>& out = edge_box_cache[i];
    if (out.empty()) {
      const CPolygon& p = *polygons[i];
      out.reserve(p.size());
      for (std::size_t k = 0; k < p.size(); ++k) out.emplace_back(p.edge(static_cast<std::ptrdiff_t>(k)).bbox(), k);
    }
    return out;
  };
  struct Meets {};
  try {
    // Only polygons whose boxes overlap can meet; for those, their edges are compared pairwise
    // by boxes again (never two edges of one polygon: it is simple).
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const PolygonBox& a, const PolygonBox& b) {
      const CPolygon& p = *polygons[a.info()];
      const CPolygon& q = *polygons[b.info()];
      std::vector<EdgeBox>& ep = edge_boxes(a.info());
      std::vector<EdgeBox>& eq = edge_boxes(b.info());
      CGAL::box_intersection_d(ep.begin(), ep.end(), eq.begin(), eq.end(), [&](const EdgeBox& e, const EdgeBox& f) {
        if (CGAL::do_intersect(p.edge(static_cast<std::ptrdiff_t>(e.info())), q.edge(static_cast<std::ptrdiff_t>(f.info())))) {
          throw Meets{};
        }
      });
      // Boundaries apart: one polygon can still hold the other.
      if (q.bounded_side(p.vertex(0)) != CGAL::ON_UNBOUNDED_SIDE || p.bounded_side(q.vertex(0)) != CGAL::ON_UNBOUNDED_SIDE) {
        throw Meets{};
      }
    });
  } catch (const Meets&) {
    return std::nullopt;
  }
  CPolygonWithHoles result(box);
  for (const CPolygon* p : polygons) {
    CPolygon hole = *p;
    if (hole.is_counterclockwise_oriented()) hole.reverse_orientation();
    result.add_hole(std::move(hole));
  }
  return make_region({std::move(result)});
}

}  // namespace

namespace detail {

CSpace build_cspace(const Scene& scene, const Polygon& robot, double theta_degrees, bool blocked) {
  if (!scene.bounds && scene.enclosures.empty()) {
    throw InvalidArgument("free space needs bounds or enclosures: without them it is unbounded");
  }
  if (!robot.vertices.empty()) validate(PolygonWithHoles{robot, {}}, "robot");
  CSpace out;
  out.rotation = rational_rotation(theta_degrees);
  const CPolygon reflected = reflected_robot(robot, out.rotation);

  std::optional<Region> workspace;
  if (scene.bounds) {
    // The robot at p stays inside [xmin, xmax] when xmin <= p + min(R.x) and p + max(R.x) <= xmax;
    // R = −reflected, so min(R.x) = −max(reflected.x).
    FT x0 = to_ft(scene.bounds->min.x), y0 = to_ft(scene.bounds->min.y);
    FT x1 = to_ft(scene.bounds->max.x), y1 = to_ft(scene.bounds->max.y);
    if (!reflected.is_empty()) {
      x0 += reflected.right_vertex()->x();
      x1 += reflected.left_vertex()->x();
      y0 += reflected.top_vertex()->y();
      y1 += reflected.bottom_vertex()->y();
    }
    out.bounds_box = std::array<FT, 4>{x0, y0, x1, y1};
    workspace = (x0 < x1 && y0 < y1) ? make_region({CPolygonWithHoles(box_polygon(x0, y0, x1, y1))})
                                     : Region();
  }
  if (!scene.enclosures.empty()) {
    std::vector<Region> inside;
    for (const Polygon& e : scene.enclosures) {
      inside.push_back(reflected.is_empty() ? Region(e) : eroded(e, reflected));
    }
    const Region enclosed = Region::union_of(inside);
    out.enclosed = enclosed;
    workspace = workspace ? workspace->intersected(enclosed) : enclosed;
  }
  if (!blocked && reflected.is_empty()) {
    if (auto quick = box_minus_rectangles(scene)) {
      out.free = std::move(*quick);
      return out;
    }
  }
  out.blocked.reserve(scene.obstacles.size());
  for (const Obstacle& o : scene.obstacles) {
    out.blocked.push_back(cobstacle_exact(oriented(to_cgal(o.shape)), reflected));
  }
  // Grid maps and other scenes of rectangles in a rectangle (a box robot at a right angle keeps
  // them rectangles): no Boolean operation.
  if (auto quick = box_minus_rectangles(*workspace, out.blocked)) {
    out.free = std::move(*quick);
    return out;
  }
  if (scene.enclosures.empty() && workspace->components() == 1) {
    if (auto quick = box_with_disjoint_holes(workspace->impl().polygons[0].outer_boundary(), out.blocked)) {
      out.free = *quick;
      return out;
    }
  }
  out.free = workspace->subtracted(Region::union_of(out.blocked));
  return out;
}

bool CSpace::in_workspace(const CPoint& p) const {
  if (bounds_box) {
    const auto& [x0, y0, x1, y1] = *bounds_box;
    if (p.x() < x0 || p.x() > x1 || p.y() < y0 || p.y() > y1) return false;
  }
  if (enclosed) {
    bool in = false;
    for (const CPolygonWithHoles& poly : enclosed->impl().polygons) in = in || bounded_side(poly, p) != CGAL::ON_UNBOUNDED_SIDE;
    if (!in) return false;
  }
  return true;
}

}  // namespace detail

Region free_space(const Scene& scene, const Polygon& robot, double theta_degrees) {
  return detail::build_cspace(scene, robot, theta_degrees, false).free;
}

Region cobstacle(const PolygonWithHoles& obstacle, const Polygon& robot, double theta_degrees) {
  validate(obstacle, "obstacle");
  if (!robot.vertices.empty()) validate(PolygonWithHoles{robot, {}}, "robot");
  const detail::RationalRotation rotation = detail::rational_rotation(theta_degrees);
  return detail::cobstacle_exact(detail::oriented(detail::to_cgal(obstacle)),
                                 detail::reflected_robot(robot, rotation));
}

}  // namespace cspace
