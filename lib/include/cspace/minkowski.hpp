// SPDX-License-Identifier: MIT
// Minkowski sums and configuration-space obstacles of translating polygonal robots.
#pragma once

#include <cspace/export.hpp>
#include <cspace/polygon.hpp>
#include <cspace/region.hpp>
#include <cspace/scene.hpp>

#include <cstdint>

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

/// The exact rotation cspace uses for a heading. Multiples of 90° are exact. Any other heading
/// θ is split into a whole number q of quarter turns and a rest φ = θ − 90°·q in [−45°, 45°]
/// (exactly, by IEEE remainder); the half-angle tangent t = tan(φ/2) is rounded to the nearest
/// multiple of 2⁻⁴⁰, t = n / 2⁴⁰, and the rotation by φ is
/// sin = 2t / (1 + t²), cos = (1 − t²) / (1 + t²), exactly on the unit circle (the rational
/// parametrisation of the circle), so a rotated robot stays exactly congruent. The angle of
/// that rotation is 90°·q + 2·atan(t): it differs from θ by at most 2·|Δt| ≤ 9.1e-13 rad
/// (rounding t costs at most 2⁻⁴¹, tan in doubles at most a few 1e-16, and d(2 atan t)/dt ≤ 2),
/// which kRotationTolerance (1e-12 rad) states. Cost: one tan and a few integer products,
/// the same for every heading (no search, nothing that slows down near the axes).
struct ExactRotation {
  double requested_degrees = 0.0;  ///< the angle asked for
  double actual_degrees = 0.0;     ///< the angle of the rotation used (nearest double), in the caller's range
  double error_bound = 0.0;        ///< guaranteed bound on |actual − requested|, radians: 0 or kRotationTolerance
  int quarter_turns = 0;           ///< q mod 4, in 0..3
  /// n: the half-angle tangent of the rest is exactly n / kHalfTangentDenominator, |n| ≤ 2³⁹.
  std::int64_t half_tangent = 0;
};

/// The denominator of ExactRotation::half_tangent: 2⁴⁰.
inline constexpr std::int64_t kHalfTangentDenominator = std::int64_t{1} << 40;

/// Guaranteed bound on the angle error of every exact rotation, in radians (see ExactRotation).
inline constexpr double kRotationTolerance = 1e-12;

/// The exact rotation cspace uses for `theta_degrees`; InvalidArgument unless it is finite.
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
