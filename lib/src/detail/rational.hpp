// SPDX-License-Identifier: MIT
// Private: exact rationals (GMP) from cspace's decimals, for code that needs exact arithmetic
// without CGAL's kernel (and its compile time).
#pragma once

#include <cspace/exact.hpp>

#include <gmpxx.h>

#include <vector>

namespace cspace::detail {

/// The exact value of a decimal as a reduced fraction.
mpq_class to_mpq(const Decimal& d);

/// The double nearest to q (GMP's own conversion truncates towards zero).
double nearest_double(const mpq_class& q);

/// One term w·√s of a sum of square roots, with w ≥ 0 and s ≥ 0.
struct RootTerm {
  mpq_class weight;
  mpq_class square;
};

/// The double nearest to Σ wᵢ·√sᵢ (a path's length from its segments' exact squared lengths,
/// a length bound, an octile grid cost a + b·√2). Rational roots are summed exactly; the rest
/// is evaluated with MPFR at growing precision until the rounding to double is decided (Ziv's
/// strategy), so the result is the nearest double (ties to even when the sum is rational).
double nearest_root_sum(const std::vector<RootTerm>& terms);

}  // namespace cspace::detail
