// SPDX-License-Identifier: MIT
// Box plots and bar charts as plain SVG 1.1 (no CSS, generic fonts), which browsers and librsvg
// draw alike.
#include "plots.hpp"

#include "../common/format.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace cspace::apps::bench {

namespace {

constexpr double kLeft = 86, kRight = 24, kTop = 44, kBottom = 110, kHeight = 420, kSlot = 96;

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// A tick label: plain digits from 0.001 to 10^7 (15000, not 1.5e+04), powers of ten beyond.
std::string tick_text(double v) {
  std::ostringstream s;
  const double a = std::fabs(v);
  if (a == 0 || (a >= 1e-3 && a < 1e7)) {
    s << std::fixed << std::setprecision(a >= 1 || a == 0 ? 3 : static_cast<int>(std::ceil(-std::log10(a)) + 2)) << v;
    std::string t = s.str();
    if (t.find('.') != std::string::npos) {
      while (t.back() == '0') t.pop_back();
      if (t.back() == '.') t.pop_back();
    }
    return t;
  }
  s.precision(3);
  s << v;
  return s.str();
}

struct Axis {
  double lo = 0, hi = 1;
  bool log = false;
  std::vector<double> ticks;
  double y(double v, double top, double bottom) const {
    const double a = log ? std::log10(lo) : lo, b = log ? std::log10(hi) : hi;
    const double t = ((log ? std::log10(v) : v) - a) / (b - a);
    return bottom - t * (bottom - top);
  }
};

Axis make_axis(double lo, double hi, bool log) {
  Axis axis;
  axis.log = log;
  if (log) {
    double a = std::floor(std::log10(lo)), b = std::ceil(std::log10(hi));
    if (b <= a) b = a + 1;
    axis.lo = std::pow(10.0, a);
    axis.hi = std::pow(10.0, b);
    const int step = b - a > 8 ? 2 : 1;
    for (double e = a; e <= b + 1e-9; e += step) axis.ticks.push_back(std::pow(10.0, e));
    return axis;
  }
  lo = std::min(lo, 0.0);
  if (hi <= lo) hi = lo + 1;
  const double raw = (hi - lo) / 5;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  }
  axis.lo = std::floor(lo / step) * step;
  axis.hi = std::ceil(hi / step) * step;
  for (double t = axis.lo; t <= axis.hi + step * 1e-9; t += step) axis.ticks.push_back(std::fabs(t) < step * 1e-9 ? 0.0 : t);
  return axis;
}

struct Frame {
  std::ostringstream svg;
  double width = 0, bottom = kHeight - kBottom;
};

void open_frame(Frame& f, std::size_t slots, const std::string& title, const std::string& what, const Axis& axis) {
  f.width = kLeft + kRight + kSlot * std::max<std::size_t>(slots, 3);  // room for the legend
  f.svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(f.width)
        << "\" height=\"" << num(kHeight) << "\" viewBox=\"0 0 " << num(f.width) << ' ' << num(kHeight) << "\">\n<title>"
        << escape(title) << "</title>\n<rect x=\"0\" y=\"0\" width=\"" << num(f.width) << "\" height=\"" << num(kHeight)
        << "\" fill=\"white\"/>\n<text x=\"" << num(f.width / 2) << "\" y=\"24\" font-family=\"sans-serif\" font-size=\"15\" text-anchor=\"middle\">"
        << escape(title) << "</text>\n";
  // Grid and tick labels.
  f.svg << "<g id=\"axis\" font-family=\"sans-serif\" font-size=\"11\">\n";
  for (double t : axis.ticks) {
    const double y = axis.y(t, kTop, f.bottom);
    f.svg << "<line x1=\"" << num(kLeft) << "\" y1=\"" << num(y) << "\" x2=\"" << num(f.width - kRight) << "\" y2=\"" << num(y)
          << "\" stroke=\"#e5e7e9\" stroke-width=\"1\"/>\n<text x=\"" << num(kLeft - 6) << "\" y=\"" << num(y + 4)
          << "\" text-anchor=\"end\">" << escape(tick_text(t)) << "</text>\n";
  }
  f.svg << "<line x1=\"" << num(kLeft) << "\" y1=\"" << num(kTop) << "\" x2=\"" << num(kLeft) << "\" y2=\"" << num(f.bottom)
        << "\" stroke=\"black\" stroke-width=\"1\"/>\n<line x1=\"" << num(kLeft) << "\" y1=\"" << num(f.bottom) << "\" x2=\""
        << num(f.width - kRight) << "\" y2=\"" << num(f.bottom) << "\" stroke=\"black\" stroke-width=\"1\"/>\n";
  const double mid = (kTop + f.bottom) / 2;
  f.svg << "<text x=\"18\" y=\"" << num(mid) << "\" text-anchor=\"middle\" font-size=\"12\" transform=\"rotate(-90 18 " << num(mid)
        << ")\">" << escape(what) << "</text>\n</g>\n";
}

void slot_label(Frame& f, std::size_t i, const std::string& planner, const std::string& note) {
  const double x = kLeft + kSlot * (i + 0.5);
  const double y = f.bottom + 16;
  f.svg << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" font-family=\"sans-serif\" font-size=\"10\" fill=\"#5d6d7e\" text-anchor=\"middle\">"
        << escape(note) << "</text>\n<text x=\"" << num(x) << "\" y=\"" << num(y + 16)
        << "\" font-family=\"sans-serif\" font-size=\"12\" text-anchor=\"end\" transform=\"rotate(-30 " << num(x) << ' ' << num(y + 16)
        << ")\">" << escape(planner) << "</text>\n";
}

}  // namespace

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

Summary summarize(std::vector<double> values) {
  Summary s;
  s.n = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.q1 = quantile(values, 0.25);
  s.median = quantile(values, 0.5);
  s.q3 = quantile(values, 0.75);
  const double iqr = s.q3 - s.q1;
  const double lo_fence = s.q1 - 1.5 * iqr, hi_fence = s.q3 + 1.5 * iqr;
  s.low = s.q1;
  s.high = s.q3;
  for (double v : values) {
    if (v < lo_fence || v > hi_fence) {
      s.outliers.push_back(v);
    } else {
      s.low = std::min(s.low, v);
      s.high = std::max(s.high, v);
    }
  }
  return s;
}

std::string box_plot(const std::string& title, const std::string& what, const std::vector<Series>& series, bool log_scale) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  std::vector<Summary> sums;
  for (const Series& s : series) {
    std::vector<double> v;
    for (double x : s.values) {
      if (std::isfinite(x) && (!log_scale || x > 0)) v.push_back(x);
    }
    for (double x : v) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    sums.push_back(summarize(v));
  }
  if (!(lo <= hi)) {
    lo = log_scale ? 1 : 0;
    hi = log_scale ? 10 : 1;
  }
  const Axis axis = make_axis(lo, hi, log_scale);
  Frame f;
  open_frame(f, series.size(), title, what + (log_scale ? " (log scale)" : ""), axis);
  f.svg << "<g id=\"boxes\">\n";
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Summary& s = sums[i];
    const double x = kLeft + kSlot * (i + 0.5), half = 18;
    slot_label(f, i, series[i].planner, "n = " + std::to_string(s.n) + " of " + std::to_string(series[i].runs));
    if (s.n == 0) {
      f.svg << "<text x=\"" << num(x) << "\" y=\"" << num((kTop + f.bottom) / 2) << "\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#5d6d7e\" text-anchor=\"middle\">no values</text>\n";
      continue;
    }
    auto y = [&](double v) { return num(axis.y(v, kTop, f.bottom)); };
    f.svg << "<line x1=\"" << num(x) << "\" y1=\"" << y(s.low) << "\" x2=\"" << num(x) << "\" y2=\"" << y(s.q1)
          << "\" stroke=\"#1b4f72\" stroke-width=\"1.2\"/>\n<line x1=\"" << num(x) << "\" y1=\"" << y(s.q3) << "\" x2=\"" << num(x)
          << "\" y2=\"" << y(s.high) << "\" stroke=\"#1b4f72\" stroke-width=\"1.2\"/>\n";
    for (double v : {s.low, s.high}) {
      f.svg << "<line x1=\"" << num(x - half / 2) << "\" y1=\"" << y(v) << "\" x2=\"" << num(x + half / 2) << "\" y2=\"" << y(v)
            << "\" stroke=\"#1b4f72\" stroke-width=\"1.2\"/>\n";
    }
    const double top = axis.y(s.q3, kTop, f.bottom), bottom = axis.y(s.q1, kTop, f.bottom);
    f.svg << "<rect x=\"" << num(x - half) << "\" y=\"" << num(top) << "\" width=\"" << num(2 * half) << "\" height=\""
          << num(std::max(bottom - top, 1.0)) << "\" fill=\"#aed6f1\" stroke=\"#1b4f72\" stroke-width=\"1.2\"/>\n<line x1=\""
          << num(x - half) << "\" y1=\"" << y(s.median) << "\" x2=\"" << num(x + half) << "\" y2=\"" << y(s.median)
          << "\" stroke=\"#c0392b\" stroke-width=\"2.5\"/>\n";
    for (double v : s.outliers) {
      f.svg << "<circle cx=\"" << num(x) << "\" cy=\"" << y(v) << "\" r=\"2.5\" fill=\"none\" stroke=\"#1b4f72\" stroke-width=\"1\"/>\n";
    }
  }
  f.svg << "</g>\n</svg>\n";
  return f.svg.str();
}

std::string solved_chart(const std::string& title, const std::vector<Solved>& solved) {
  const Axis axis = make_axis(0, 100, false);
  Frame f;
  open_frame(f, solved.size(), title, "runs solved (%)", axis);
  f.svg << "<g id=\"bars\">\n";
  for (std::size_t i = 0; i < solved.size(); ++i) {
    const Solved& s = solved[i];
    const double x = kLeft + kSlot * (i + 0.5);
    const double exact = s.runs ? 100.0 * s.exact / s.runs : 0, certified = s.runs ? 100.0 * s.certified / s.runs : 0;
    slot_label(f, i, s.planner, shortest(std::round(exact * 10) / 10) + " % (" + shortest(std::round(certified * 10) / 10) + " %)");
    const double y0 = axis.y(0, kTop, f.bottom);
    const double ye = axis.y(exact, kTop, f.bottom), yc = axis.y(certified, kTop, f.bottom);
    f.svg << "<rect x=\"" << num(x - 20) << "\" y=\"" << num(ye) << "\" width=\"19\" height=\"" << num(y0 - ye)
          << "\" fill=\"#5dade2\" stroke=\"#1b4f72\" stroke-width=\"1\"/>\n<rect x=\"" << num(x + 1) << "\" y=\"" << num(yc)
          << "\" width=\"19\" height=\"" << num(y0 - yc) << "\" fill=\"#58d68d\" stroke=\"#186a3b\" stroke-width=\"1\"/>\n";
  }
  // The legend, under the planner names.
  const double ly = kHeight - 12;
  f.svg << "</g>\n<g font-family=\"sans-serif\" font-size=\"11\">\n<rect x=\"" << num(kLeft) << "\" y=\"" << num(ly - 9)
        << "\" width=\"10\" height=\"10\" fill=\"#5dade2\" stroke=\"#1b4f72\"/>\n<text x=\"" << num(kLeft + 14) << "\" y=\""
        << num(ly) << "\">exact solution (OMPL)</text>\n<rect x=\"" << num(kLeft + 150) << "\" y=\"" << num(ly - 9)
        << "\" width=\"10\" height=\"10\" fill=\"#58d68d\" stroke=\"#186a3b\"/>\n<text x=\"" << num(kLeft + 164) << "\" y=\""
        << num(ly) << "\">exact and certified</text>\n</g>\n</svg>\n";
  return f.svg.str();
}

}  // namespace cspace::apps::bench
