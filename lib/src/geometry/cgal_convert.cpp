// SPDX-License-Identifier: MIT
// Decimal -> CGAL exact numbers.
#include "detail/cgal.hpp"
#include "detail/rational.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace cspace::detail {

mpq_class to_mpq(const Decimal& d) {
  if (d.sign() == 0) return 0;
  // ±digits · 10^e as the rational "±digits000/1" or "±digits/1000", parsed without rounding.
  std::string text = d.sign() < 0 ? "-" : "";
  text += d.digits();
  if (d.exponent() >= 0) {
    text.append(static_cast<std::size_t>(d.exponent()), '0');
  } else {
    text += "/1";
    text.append(static_cast<std::size_t>(-d.exponent()), '0');
  }
  mpq_class exact(text);
  // GMP's string reader does not reduce the fraction, and exact comparisons assume reduced
  // fractions: 1500/1000 would compare unequal to 3/2.
  exact.canonicalize();
  return exact;
}

double nearest_double(const mpq_class& q) {
  const double toward_zero = q.get_d();
  if (!std::isfinite(toward_zero)) return toward_zero;
  const double away = std::nextafter(toward_zero, sgn(q) < 0 ? -HUGE_VAL : HUGE_VAL);
  if (!std::isfinite(away)) return toward_zero;
  // Compare the two distances exactly; ties go to the even significand as in IEEE rounding.
  const mpq_class a = abs(q - mpq_class(toward_zero)), b = abs(q - mpq_class(away));
  if (a < b) return toward_zero;
  if (b < a) return away;
  std::int64_t bits = 0;
  std::memcpy(&bits, &toward_zero, sizeof bits);
  return (bits & 1) == 0 ? toward_zero : away;
}

FT to_ft(const Decimal& d) {
  if (d.sign() == 0) return FT(0);
  return FT(FT::ET(to_mpq(d)));
}

CPolygon to_cgal(const Polygon& polygon) {
  CPolygon result;
  for (const ExactPoint2& v : polygon.vertices) result.push_back(to_cgal(v));
  return result;
}

CPolygonWithHoles to_cgal(const PolygonWithHoles& polygon) {
  CPolygonWithHoles result(to_cgal(polygon.outer));
  for (const Polygon& hole : polygon.holes) result.add_hole(to_cgal(hole));
  return result;
}

CGAL::Bounded_side bounded_side(const CPolygonWithHoles& polygon, const CPoint& q) {
  const CGAL::Bounded_side outer = CGAL::bounded_side_2(polygon.outer_boundary().vertices_begin(),
                                                        polygon.outer_boundary().vertices_end(), q, Kernel());
  if (outer != CGAL::ON_BOUNDED_SIDE) return outer;
  for (auto h = polygon.holes_begin(); h != polygon.holes_end(); ++h) {
    const CGAL::Bounded_side side = CGAL::bounded_side_2(h->vertices_begin(), h->vertices_end(), q, Kernel());
    if (side == CGAL::ON_BOUNDARY) return CGAL::ON_BOUNDARY;
    if (side == CGAL::ON_BOUNDED_SIDE) return CGAL::ON_UNBOUNDED_SIDE;
  }
  return CGAL::ON_BOUNDED_SIDE;
}

}  // namespace cspace::detail
