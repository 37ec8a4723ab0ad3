// SPDX-License-Identifier: MIT
// Private (grid module): the heuristic expression.
#pragma once

#include <cspace/grid.hpp>

#include "detail/rational.hpp"

#include <memory>
#include <vector>

namespace cspace {

struct Heuristic::Node {
  enum class Kind { zero, manhattan, chebyshev, octile, euclidean, scaled, max };
  Kind kind = Kind::zero;
  double divisor = 1.0;
  mpq_class exact_divisor = 1;  // the divisor as written (0.9 is 9/10, not the double 0.9)
  std::shared_ptr<const Node> a, b;
  double evaluate(int dx, int dy) const;  // dx, dy >= 0
  /// Adds weight·h(dx, dy) as exact terms w·√s (dx, dy >= 0); a max takes the child whose
  /// double value is larger; the divisor of H/K is the exact value of the decimal written.
  void exact_terms(int dx, int dy, const mpq_class& weight, std::vector<detail::RootTerm>& out) const;
  /// The double nearest h(dx, dy)'s exact value (for reports; searches use evaluate()).
  double nearest(int dx, int dy) const;
};

}  // namespace cspace
