// SPDX-License-Identifier: MIT
// Private (boundary module): exact points prepared for fast exact predicates, and the
// predicates' exact stages.
#pragma once

#include "detail/cgal.hpp"

#include <gmpxx.h>

#include <cmath>
#include <vector>

namespace cspace::detail {

/// A point with its exact value in three forms, so a predicate takes the cheapest exact route:
/// the nearest doubles with an error bound (for filters), the doubles alone when they are the
/// exact value (error-free expansion arithmetic), and integers over a common denominator
/// (X / D, Y / D, D > 0) for everything else (GMP integer products, no fractions to reduce).
struct ExactNode {
  CPoint exact;      ///< the point in CGAL's exact kernel
  mpq_class qx, qy;  ///< the exact coordinates, reduced fractions
  mpz_class X, Y, D; ///< the same over one positive denominator
  double x = 0, y = 0;  ///< nearest doubles
  double err = 0;       ///< |exact − double| ≤ err in each coordinate
  /// The doubles are the exact coordinates and large enough (0 or ≥ 1e-100 in magnitude) that
  /// the error-free products of their differences cannot underflow.
  bool doubles_exact = false;
  /// qx, qy, X, Y and D are set. Nodes whose doubles are exact may leave them unset (no GMP
  /// numbers to allocate: most nodes of maps with integer or binary-fraction coordinates); the
  /// exact stages below then compute them from the doubles when they need them.
  bool rationals = false;
};

/// `n` when its rationals are set, else `scratch` filled with n's values and rationals.
const ExactNode& with_rationals(const ExactNode& n, ExactNode& scratch);

/// The node of an exact point; without rationals when its coordinates are doubles exactly.
ExactNode make_node(const CPoint& p);
/// The node of the point (x, y) (reduced fractions) without its CGAL point (`exact` is left at
/// the origin): for code that needs only the predicates here, without CGAL's costs.
ExactNode make_node(const mpq_class& x, const mpq_class& y);

/// Sign of the turn a → b → c (+1 left, −1 right, 0 collinear), exactly: error-free double
/// expansions when all three have doubles_exact, else integer arithmetic. (Callers filter
/// with doubles first; this is the exact stage.)
int exact_orientation(const ExactNode& a, const ExactNode& b, const ExactNode& c);

/// a - b as the doubles nearest the exact differences (from the doubles when their errors are
/// far below the difference, else from the exact rationals).
void exact_delta(const ExactNode& a, const ExactNode& b, double& dx, double& dy);

/// The Euclidean distance, the double nearest to the exact one's square root as computed from
/// the exact coordinate differences. (The doubles of nearby points far from the origin, 1e9 +
/// 1e-6 and 1e9 + 2e-6, differ by up to 10 % from their exact difference.)
double exact_distance(const ExactNode& a, const ExactNode& b);

/// True when both coordinates are exact doubles that are multiples of 1/2 below 2^24 in
/// magnitude: for such points every coordinate difference, every product of two and the
/// orientation determinant are exact in doubles (grid maps, cell centres).
inline bool small_halves(const ExactNode& n) {
  auto ok = [](double v) {
    const double h = v * 2;
    return std::floor(h) == h && h < 0x1p25 && h > -0x1p25;
  };
  return n.doubles_exact && ok(n.x) && ok(n.y);
}

/// Are a and b the same point? (Exact: the doubles when both are exact, else the rationals.)
inline bool same_point(const ExactNode& a, const ExactNode& b) {
  // A point that is a usable double differs from one that is not; two that are not have their
  // rationals.
  if (a.doubles_exact || b.doubles_exact) return a.doubles_exact == b.doubles_exact && a.x == b.x && a.y == b.y;
  return a.qx == b.qx && a.qy == b.qy;
}

/// The length of the polyline through `points`: the double nearest the exact sum of its
/// segments' lengths. When every point is small_halves() the squared lengths are exact doubles
/// and a double-double sum (each root as h + (s - h²) / 2h, the residual exact by fma) settles
/// the rounding unless the sum lies within 2^-100 of a rounding boundary; otherwise, and then,
/// nearest_root_sum() on the exact rationals (MPFR). Nodes whose doubles are exact may leave
/// their rationals unset.
double exact_length(const std::vector<const ExactNode*>& points);

/// Sign of the lexicographic (x, then y) comparison of a and b, exactly.
int exact_compare_xy(const ExactNode& a, const ExactNode& b);

}  // namespace cspace::detail
