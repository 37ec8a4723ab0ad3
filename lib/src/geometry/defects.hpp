// SPDX-License-Identifier: MIT
// Private (geometry module): the two halves of find_defect(PolygonWithHoles), for readers that
// check each ring at its own line and how the rings sit together once.
#pragma once

#include <cspace/polygon.hpp>

#include <optional>

namespace cspace::detail {

/// The first defect of one ring on its own (`ring` 0 for an outer boundary, 1 + i for hole i,
/// which prefixes the message with "hole i+1"). O(n log n).
std::optional<PolygonDefect> ring_defect(const Polygon& polygon, std::size_t ring);

/// With every ring valid on its own: a hole that meets the outer boundary or another hole, or
/// lies outside the outer boundary or inside another hole. One plane sweep, O(N log N) for N
/// vertices in all.
std::optional<PolygonDefect> rings_defect(const PolygonWithHoles& polygon);

}  // namespace cspace::detail
