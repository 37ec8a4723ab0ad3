// SPDX-License-Identifier: MIT
// Decimal -> CGAL exact numbers.
#include "detail/assert.hpp"
#include "detail/cgal.hpp"
#include "detail/rational.hpp"

#include <mpfr.h>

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
  if (q == toward_zero) return toward_zero;  // a double already (integers, halves: the usual case)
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

double nearest_double(const FT& x) {
  const std::pair<double, double> interval = CGAL::to_interval(x);
  if (interval.first == interval.second) return interval.first;
  return nearest_double(mpq_class(CGAL::exact(x)));
}

double nearest_root_sum(const std::vector<RootTerm>& terms) {
  // Terms whose root is rational (w·√s with s a square of a rational: a 3-4-5 segment, an
  // axis-parallel one) are summed exactly; the rest are irrational, and a sum of positive
  // multiples of irrational square roots is irrational (square roots of distinct square-free
  // integers are linearly independent over the rationals), so it is never a double nor a tie
  // between two, and evaluating it ever more precisely decides its rounding.
  mpq_class rational = 0;
  std::vector<const RootTerm*> irrational;
  for (const RootTerm& t : terms) {
    CSPACE_ASSERT(sgn(t.weight) >= 0 && sgn(t.square) >= 0, "root-sum terms are not negative");
    if (sgn(t.weight) == 0 || sgn(t.square) == 0) continue;
    mpq_class s = t.square;
    s.canonicalize();
    if (mpz_perfect_square_p(s.get_num_mpz_t()) != 0 && mpz_perfect_square_p(s.get_den_mpz_t()) != 0) {
      mpz_class num, den;
      mpz_sqrt(num.get_mpz_t(), s.get_num_mpz_t());
      mpz_sqrt(den.get_mpz_t(), s.get_den_mpz_t());
      rational += t.weight * mpq_class(num, den);
    } else {
      irrational.push_back(&t);
    }
  }
  rational.canonicalize();
  if (irrational.empty()) return nearest_double(rational);
  // Every operand is ≥ 0 and every operation rounds to nearest, so each term carries a relative
  // error ≤ 4·2^-p, and the sum (n additions more) one ≤ (n + 4)·2^-p ≤ 2^(bits(2n + 2) + 1 - p):
  // mpfr_can_round then says whether that error bound settles the double.
  const mpz_class count(static_cast<unsigned long>(2 * irrational.size() + 2));
  const long slack = static_cast<long>(mpz_sizeinbase(count.get_mpz_t(), 2)) + 1;
  for (mpfr_prec_t prec = 128; prec <= 8192; prec *= 2) {
    mpfr_t sum, term, weight;
    mpfr_inits2(prec, sum, term, weight, static_cast<mpfr_ptr>(nullptr));
    mpfr_set_q(sum, rational.get_mpq_t(), MPFR_RNDN);
    for (const RootTerm* t : irrational) {
      mpfr_set_q(term, t->square.get_mpq_t(), MPFR_RNDN);
      mpfr_sqrt(term, term, MPFR_RNDN);
      mpfr_set_q(weight, t->weight.get_mpq_t(), MPFR_RNDN);
      mpfr_mul(term, term, weight, MPFR_RNDN);
      mpfr_add(sum, sum, term, MPFR_RNDN);
    }
    const bool decided = mpfr_can_round(sum, prec - slack, MPFR_RNDN, MPFR_RNDZ, 53 + 1) != 0;
    const double result = decided ? mpfr_get_d(sum, MPFR_RNDN) : 0.0;
    mpfr_clears(sum, term, weight, static_cast<mpfr_ptr>(nullptr));
    if (decided) return result;
  }
  CSPACE_ASSERT(false, "8,192 bits decide the nearest double of an irrational sum of square roots");
  return 0;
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
