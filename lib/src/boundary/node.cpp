// SPDX-License-Identifier: MIT
// Exact nodes and the exact stages of the orientation and order predicates.
#include "boundary/node.hpp"
#include "detail/assert.hpp"
#include "detail/rational.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace cspace::detail {
namespace {

// Error-free transformations (Dekker, Knuth; Shewchuk 1997, "Adaptive precision floating-point
// arithmetic and fast robust geometric predicates"): a + b = x + y and a · b = x + y exactly.
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a, av = x - bv;
  y = (a - av) + (b - bv);
}
inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double bv = a - x, av = x + bv;
  y = (a - av) + (bv - b);
}
inline void split(double a, double& hi, double& lo) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  const double c = kSplitter * a;
  hi = c - (c - a);
  lo = a - hi;
}
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  double ahi, alo, bhi, blo;
  split(a, ahi, alo);
  split(b, bhi, blo);
  y = alo * blo - (((x - ahi * bhi) - alo * bhi) - ahi * blo);
}

// Adds b to the nonoverlapping expansion e[0..n) (increasing magnitude), dropping zeros; returns
// the new length. The sign of an expansion is the sign of its last (largest) component.
inline int grow(double* e, int n, double b) {
  double q = b;
  int m = 0;
  for (int i = 0; i < n; ++i) {
    double sum, error;
    two_sum(q, e[i], sum, error);
    q = sum;
    if (error != 0) e[m++] = error;
  }
  if (q != 0 || m == 0) e[m++] = q;
  return m;
}

int expansion_orientation(const ExactNode& a, const ExactNode& b, const ExactNode& c) {
  // (bx − ax)(cy − ay) − (by − ay)(cx − ax), each difference as two doubles, each product of
  // two-term sums as four exact two-term products: up to 16 doubles whose sum is the
  // determinant. Zero parts are skipped: on axis-aligned or integer data most differences are
  // exact (no low part) or zero, and collinear triples there are the common exact case.
  double p[2], q[2], r[2], s[2];
  two_diff(b.x, a.x, p[1], p[0]);
  two_diff(c.y, a.y, q[1], q[0]);
  two_diff(b.y, a.y, r[1], r[0]);
  two_diff(c.x, a.x, s[1], s[0]);
  double e[34];
  int n = 0;
  auto add_product = [&](double u, double v, bool negate) {
    if (u == 0 || v == 0) return;
    double hi, lo;
    two_product(u, v, hi, lo);
    if (negate) hi = -hi, lo = -lo;
    if (lo != 0) n = grow(e, n, lo);
    n = grow(e, n, hi);
  };
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      add_product(p[i], q[j], false);
      add_product(r[i], s[j], true);
    }
  }
  if (n == 0) return 0;
  const double top = e[n - 1];
  return top > 0 ? 1 : (top < 0 ? -1 : 0);
}

int integer_orientation(const ExactNode& na, const ExactNode& nb, const ExactNode& nc) {
  // With x = X / D: the determinant times Da² Db Dc (> 0) is
  // (Xb Da − Xa Db)(Yc Da − Ya Dc) − (Yb Da − Ya Db)(Xc Da − Xa Dc). Buffers per thread, so no
  // allocation once they have grown.
  thread_local ExactNode scratch[3];
  const ExactNode& a = with_rationals(na, scratch[0]);
  const ExactNode& b = with_rationals(nb, scratch[1]);
  const ExactNode& c = with_rationals(nc, scratch[2]);
  thread_local mpz_class u, v, w, t;
  mpz_mul(u.get_mpz_t(), b.X.get_mpz_t(), a.D.get_mpz_t());
  mpz_submul(u.get_mpz_t(), a.X.get_mpz_t(), b.D.get_mpz_t());
  mpz_mul(v.get_mpz_t(), c.Y.get_mpz_t(), a.D.get_mpz_t());
  mpz_submul(v.get_mpz_t(), a.Y.get_mpz_t(), c.D.get_mpz_t());
  mpz_mul(w.get_mpz_t(), u.get_mpz_t(), v.get_mpz_t());
  mpz_mul(u.get_mpz_t(), b.Y.get_mpz_t(), a.D.get_mpz_t());
  mpz_submul(u.get_mpz_t(), a.Y.get_mpz_t(), b.D.get_mpz_t());
  mpz_mul(v.get_mpz_t(), c.X.get_mpz_t(), a.D.get_mpz_t());
  mpz_submul(v.get_mpz_t(), a.X.get_mpz_t(), c.D.get_mpz_t());
  mpz_mul(t.get_mpz_t(), u.get_mpz_t(), v.get_mpz_t());
  return mpz_cmp(w.get_mpz_t(), t.get_mpz_t()) > 0 ? 1 : (mpz_cmp(w.get_mpz_t(), t.get_mpz_t()) < 0 ? -1 : 0);
}

bool usable_double(double v, const mpq_class& exact) {
  return (v == 0 || std::fabs(v) >= 1e-100) && exact == v;
}

}  // namespace

ExactNode make_node(const CPoint& p) {
  // A coordinate whose interval is one double is that double: no exact value to compute (for a
  // lazy point that would build its exact copy) and no rationals.
  const auto& approx = CGAL::approx(p);
  const double x = approx.x().inf() + 0.0, y = approx.y().inf() + 0.0;  // + 0.0: no -0 from an interval's bound
  auto usable = [](double v) { return v == 0 || std::fabs(v) >= 1e-100; };
  if (x == approx.x().sup() && y == approx.y().sup() && usable(x) && usable(y)) {
    ExactNode n;
    n.exact = p;
    n.x = x;
    n.y = y;
    n.err = 0.0;
    n.doubles_exact = true;
    return n;
  }
  ExactNode n = make_node(CGAL::exact(p.x()), CGAL::exact(p.y()));
  n.exact = p;
  return n;
}

const ExactNode& with_rationals(const ExactNode& n, ExactNode& scratch) {
  if (n.rationals) return n;
  CSPACE_ASSERT(n.doubles_exact, "a node without rationals has exact doubles");
  scratch = make_node(mpq_class(n.x), mpq_class(n.y));  // `exact` is not read by the predicates here
  return scratch;
}

ExactNode make_node(const mpq_class& x, const mpq_class& y) {
  ExactNode n;
  n.qx = x;
  n.qy = y;
  n.x = nearest_double(n.qx);
  n.y = nearest_double(n.qy);
  n.doubles_exact = usable_double(n.x, n.qx) && usable_double(n.y, n.qy);
  // The exact value is within half an ulp of the double; the bound allows a whole one.
  n.err = n.doubles_exact ? 0.0 : std::max(std::fabs(n.x), std::fabs(n.y)) * 2.3e-16 + 1e-320;
  mpz_lcm(n.D.get_mpz_t(), n.qx.get_den_mpz_t(), n.qy.get_den_mpz_t());
  n.X = n.qx.get_num() * (n.D / n.qx.get_den());
  n.Y = n.qy.get_num() * (n.D / n.qy.get_den());
  n.rationals = true;
  return n;
}

int exact_orientation(const ExactNode& a, const ExactNode& b, const ExactNode& c) {
  if (a.doubles_exact && b.doubles_exact && c.doubles_exact) return expansion_orientation(a, b, c);
  return integer_orientation(a, b, c);
}

int exact_compare_xy(const ExactNode& a, const ExactNode& b) {
  if (a.doubles_exact && b.doubles_exact) {
    if (a.x != b.x) return a.x < b.x ? -1 : 1;
    return a.y < b.y ? -1 : (a.y > b.y ? 1 : 0);
  }
  thread_local ExactNode scratch[2];
  const ExactNode& ra = with_rationals(a, scratch[0]);
  const ExactNode& rb = with_rationals(b, scratch[1]);
  const int cx = cmp(ra.qx, rb.qx);
  if (cx != 0) return cx < 0 ? -1 : 1;
  const int cy = cmp(ra.qy, rb.qy);
  return cy < 0 ? -1 : (cy > 0 ? 1 : 0);
}

void exact_delta(const ExactNode& a, const ExactNode& b, double& dx, double& dy) {
  // The doubles suffice when their errors are below 2^-45 of the difference (the usual case);
  // else the exact difference rounded to the nearest double is within half a unit in the last
  // place.
  dx = a.x - b.x;
  dy = a.y - b.y;
  if (a.err + b.err <= 0x1p-45 * std::max(std::fabs(dx), std::fabs(dy))) return;
  thread_local ExactNode scratch[2];
  const ExactNode& ra = with_rationals(a, scratch[0]);
  const ExactNode& rb = with_rationals(b, scratch[1]);
  thread_local mpq_class d;
  d = ra.qx - rb.qx;
  dx = nearest_double(d);
  d = ra.qy - rb.qy;
  dy = nearest_double(d);
}

double exact_distance(const ExactNode& a, const ExactNode& b) {
  double dx, dy;
  exact_delta(a, b, dx, dy);
  // sqrt(dx² + dy²) is within an ulp or two of hypot's result, and much faster, unless the
  // squares could under- or overflow.
  const double big = std::max(std::fabs(dx), std::fabs(dy));
  if (big > 1e-140 && big < 1e140) return std::sqrt(dx * dx + dy * dy);
  return std::hypot(dx, dy);
}

namespace {

// The double nearest Σ √s for squares s that are doubles exactly, when the double-double sum's
// error bound settles the rounding.
std::optional<double> nearest_root_sum_of_doubles(const std::vector<double>& squares) {
  double hi = 0, lo = 0;
  for (const double s : squares) {
    if (s == 0) continue;
    const double h = std::sqrt(s);
    const double l = std::fma(-h, h, s) / (2 * h);
    const double t = hi + h;
    const double bv = t - hi;
    const double e = (hi - (t - bv)) + (h - bv);  // hi + h = t + e exactly
    hi = t;
    lo += e + l;
  }
  const double sum = hi + lo;
  const double bv = sum - hi;
  const double err = (hi - (sum - bv)) + (lo - bv);  // hi + lo = sum + err exactly
  const double n = static_cast<double>(squares.size()) + 2;
  const double bound = n * n * 0x1p-100 * sum;
  const double up = (std::nextafter(sum, HUGE_VAL) - sum) / 2;
  const double down = (sum - std::nextafter(sum, -HUGE_VAL)) / 2;
  if (err + bound < up && err - bound > -down) return sum;
  return std::nullopt;
}

}  // namespace

double exact_length(const std::vector<const ExactNode*>& points) {
  const bool halves = std::all_of(points.begin(), points.end(), [](const ExactNode* p) { return small_halves(*p); });
  if (halves) {
    thread_local std::vector<double> squares;  // reused: no allocation per path
    squares.clear();
    for (std::size_t i = 1; i < points.size(); ++i) {
      const double dx = points[i]->x - points[i - 1]->x, dy = points[i]->y - points[i - 1]->y;
      squares.push_back(dx * dx + dy * dy);
    }
    if (const std::optional<double> fast = nearest_root_sum_of_doubles(squares)) return *fast;
  }
  auto qx = [](const ExactNode& n) { return n.doubles_exact ? mpq_class(n.x) : n.qx; };
  auto qy = [](const ExactNode& n) { return n.doubles_exact ? mpq_class(n.y) : n.qy; };
  std::vector<RootTerm> lengths;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const mpq_class dx = qx(*points[i]) - qx(*points[i - 1]), dy = qy(*points[i]) - qy(*points[i - 1]);
    lengths.push_back({1, dx * dx + dy * dy});
  }
  return nearest_root_sum(lengths);
}

}  // namespace cspace::detail
