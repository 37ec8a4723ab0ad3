// SPDX-License-Identifier: MIT
// Private: exact rationals (GMP) from cspace's decimals, for code that needs exact arithmetic
// without CGAL's kernel (and its compile time).
#pragma once

#include <cspace/exact.hpp>

#include <gmpxx.h>

namespace cspace::detail {

/// The exact value of a decimal as a reduced fraction.
mpq_class to_mpq(const Decimal& d);

/// The double nearest to q (GMP's own conversion truncates towards zero).
double nearest_double(const mpq_class& q);

}  // namespace cspace::detail
