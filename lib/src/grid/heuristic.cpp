// SPDX-License-Identifier: MIT
// Grid heuristics by name: a tiny expression of base heuristics, divisions and maxima.
#include <cspace/error.hpp>
#include <cspace/grid.hpp>

#include "grid/heuristic_node.hpp"
#include "detail/text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace cspace {

namespace {

constexpr double kSqrt2Minus1 = 0.41421356237309504880;

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  std::shared_ptr<const Heuristic::Node> parse() {
    auto node = expression();
    skip_space();
    if (pos_ != text_.size()) fail("unexpected " + detail::quoted(text_.substr(pos_)));
    return node;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InvalidArgument("heuristic " + detail::quoted(text_) + ": " + what +
                          " (expected zero, manhattan, chebyshev, octile, euclidean, H/K or max(H1,H2))");
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  std::shared_ptr<const Heuristic::Node> expression() {
    auto node = primary();
    while (eat('/')) {
      skip_space();
      const std::size_t start = pos_;
      while (pos_ < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.')) ++pos_;
      double k = 0;
      mpq_class exact;
      try {
        const Decimal d = Decimal::parse(text_.substr(start, pos_ - start));
        k = d.to_double();
        exact = detail::to_mpq(d);
      } catch (const InvalidArgument&) {
        fail("'/' needs a positive number");
      }
      if (!(k > 0) || sgn(exact) <= 0) fail("'/' needs a positive number");
      auto scaled = std::make_shared<Heuristic::Node>();
      scaled->kind = Heuristic::Node::Kind::scaled;
      scaled->divisor = k;
      scaled->exact_divisor = exact;
      scaled->a = node;
      node = scaled;
    }
    return node;
  }
  std::shared_ptr<const Heuristic::Node> primary() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && std::isalpha(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    std::string word(text_.substr(start, pos_ - start));
    std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return std::tolower(c); });
    auto node = std::make_shared<Heuristic::Node>();
    using Kind = Heuristic::Node::Kind;
    if (word == "zero") node->kind = Kind::zero;
    else if (word == "manhattan") node->kind = Kind::manhattan;
    else if (word == "chebyshev") node->kind = Kind::chebyshev;
    else if (word == "octile") node->kind = Kind::octile;
    else if (word == "euclidean") node->kind = Kind::euclidean;
    else if (word == "max") {
      if (!eat('(')) fail("max needs '('");
      node->kind = Kind::max;
      node->a = expression();
      if (!eat(',')) fail("max needs two heuristics separated by ','");
      node->b = expression();
      if (!eat(')')) fail("max needs ')'");
    } else {
      fail(word.empty() ? "a heuristic name is missing" : "unknown name " + detail::quoted(word));
    }
    return node;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

std::string name_of(const Heuristic::Node& n) {
  using Kind = Heuristic::Node::Kind;
  switch (n.kind) {
    case Kind::zero: return "zero";
    case Kind::manhattan: return "manhattan";
    case Kind::chebyshev: return "chebyshev";
    case Kind::octile: return "octile";
    case Kind::euclidean: return "euclidean";
    case Kind::scaled: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", n.divisor);
      return name_of(*n.a) + "/" + buf;
    }
    case Kind::max: return "max(" + name_of(*n.a) + "," + name_of(*n.b) + ")";
  }
  return "zero";
}

}  // namespace

double Heuristic::Node::evaluate(int dx, int dy) const {
  switch (kind) {
    case Kind::zero: return 0.0;
    case Kind::manhattan: return dx + dy;
    case Kind::chebyshev: return std::max(dx, dy);
    case Kind::octile: return std::max(dx, dy) + kSqrt2Minus1 * std::min(dx, dy);
    case Kind::euclidean: return std::sqrt(static_cast<double>(dx) * dx + static_cast<double>(dy) * dy);
    case Kind::scaled: return a->evaluate(dx, dy) / divisor;
    case Kind::max: return std::max(a->evaluate(dx, dy), b->evaluate(dx, dy));
  }
  return 0.0;
}

void Heuristic::Node::exact_terms(int dx, int dy, const mpq_class& weight, std::vector<detail::RootTerm>& out) const {
  const int hi = std::max(dx, dy), lo = std::min(dx, dy);
  switch (kind) {
    case Kind::zero: return;
    case Kind::manhattan: out.push_back({weight * (dx + dy), 1}); return;
    case Kind::chebyshev: out.push_back({weight * hi, 1}); return;
    case Kind::octile:  // max + (√2 - 1)·min = (max - min) + min·√2
      out.push_back({weight * (hi - lo), 1});
      out.push_back({weight * lo, 2});
      return;
    case Kind::euclidean:
      out.push_back({weight, mpq_class(static_cast<long>(dx) * dx + static_cast<long>(dy) * dy)});
      return;
    case Kind::scaled: a->exact_terms(dx, dy, weight / exact_divisor, out); return;
    case Kind::max: (a->evaluate(dx, dy) >= b->evaluate(dx, dy) ? a : b)->exact_terms(dx, dy, weight, out); return;
  }
}

double Heuristic::Node::nearest(int dx, int dy) const {
  std::vector<detail::RootTerm> terms;
  exact_terms(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy, 1, terms);
  return detail::nearest_root_sum(terms);
}

Heuristic Heuristic::parse(std::string_view name) { return Heuristic(Parser(name).parse()); }

double Heuristic::operator()(int dx, int dy) const { return node_->evaluate(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy); }

std::string Heuristic::name() const { return name_of(*node_); }

}  // namespace cspace
