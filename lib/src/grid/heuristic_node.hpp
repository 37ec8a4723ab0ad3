// SPDX-License-Identifier: MIT
// Private (grid module): the heuristic expression.
#pragma once

#include <cspace/grid.hpp>

#include <memory>

namespace cspace {

struct Heuristic::Node {
  enum class Kind { zero, manhattan, chebyshev, octile, euclidean, scaled, max };
  Kind kind = Kind::zero;
  double divisor = 1.0;
  std::shared_ptr<const Node> a, b;
  double evaluate(int dx, int dy) const;  // dx, dy >= 0
};

}  // namespace cspace
