// SPDX-License-Identifier: MIT
// Minkowski sums and configuration-space obstacles of translating polygonal robots.
#pragma once

#include <cspace/export.hpp>
#include <cspace/polygon.hpp>
#include <cspace/region.hpp>
#include <cspace/scene.hpp>

namespace cspace {

/// How minkowski_sum() computes a sum.
enum class MinkowskiMethod {
  /// Convex pairs: convex hull of the vertex sums. Inputs with holes: union of the sums of
  /// convex pieces (avoids CGAL 5.5's hole-losing bugs, issues 5830 and 5839). Otherwise:
  /// reduced convolution.
  automatic,
  reduced_convolution,  ///< CGAL minkowski_sum_by_reduced_convolution_2 (holes allowed)
  full_convolution,     ///< CGAL minkowski_sum_by_full_convolution_2 (no holes)
  convex_pieces,        ///< triangulate both, union of the convex pairwise sums (holes allowed)
};

/// The Minkowski sum A ⊕ B = {a + b : a ∈ A, b ∈ B}, exactly. Either orientation; non-convex
/// inputs and holes in `a` are supported (holes in `b` are supported by the automatic,
/// reduced-convolution and convex-pieces methods). InvalidArgument for invalid polygons, or
/// for holes with full_convolution.
CSPACE_EXPORT Region minkowski_sum(const PolygonWithHoles& a, const PolygonWithHoles& b,
                                   MinkowskiMethod method = MinkowskiMethod::automatic);

/// An exact rotation: sin = s / d and cos = c / d with s² + c² = d², within `error` radians of
/// the requested angle (CGAL rational_rotation_approximation; multiples of 90° are exact).
struct ExactRotation {
  double requested_degrees = 0.0;  ///< the angle asked for
  double actual_degrees = 0.0;     ///< the angle of the rational rotation used
  double error_bound = 0.0;        ///< guaranteed bound on |actual - requested|, radians
};

/// Largest rotation error allowed, in radians: rotated robots stay congruent (the rotation is
/// exactly orthogonal) and within this much of the requested heading.
inline constexpr double kRotationTolerance = 1e-9;

/// Describes the exact rotation cspace uses for `theta_degrees`.
CSPACE_EXPORT ExactRotation exact_rotation(double theta_degrees);

/// The configuration-space obstacle of `obstacle` for the robot `robot` (body frame, reference
/// point at the origin) translating at fixed heading `theta_degrees`:
/// Q = A ⊕ (−R(θ)·robot), the reference-point positions where the robot meets the obstacle
/// (closed: touching placements are in Q). A point robot (no vertices) gives Q = A. The robot
/// is rotated exactly (see exact_rotation()).
CSPACE_EXPORT Region cobstacle(const PolygonWithHoles& obstacle, const Polygon& robot,
                               double theta_degrees = 0.0);

/// The reference-point positions where the robot at heading `theta_degrees` lies inside the
/// workspace (the bounds shrunk by the robot, and/or the enclosures eroded by it) without
/// meeting an obstacle's interior: the workspace minus the union of the C-obstacles, closed.
/// A scene without bounds or enclosures has an unbounded free space: InvalidArgument.
CSPACE_EXPORT Region free_space(const Scene& scene, const Polygon& robot,
                                double theta_degrees = 0.0);

}  // namespace cspace
