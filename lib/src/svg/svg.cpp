// SPDX-License-Identifier: MIT
// SvgCanvas: world coordinates (y up) mapped to SVG pixels (y down).
#include <cspace/error.hpp>
#include <cspace/svg.hpp>

#include "detail/text.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cspace {
namespace {

constexpr std::size_t kLayers = static_cast<std::size_t>(SvgLayer::labels) + 1;
constexpr const char* kLayerIds[kLayers] = {"bounds", "cobstacles", "obstacles",
                                            "overlaps", "graph-edges", "halos", "paths",
                                            "robots", "markers", "labels"};

// Text as XML character data: the five special characters escaped, and whatever XML 1.0 cannot
// hold even escaped (control characters, bytes that are not UTF-8, U+FFFE/U+FFFF) replaced by
// U+FFFD, so every document is well-formed whatever names and paths it shows.
std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const detail::CodePoint c = detail::decode_utf8(text, i);
    const bool allowed = c.length > 0 && (c.value >= 0x20 || c.value == '\t' || c.value == '\n' || c.value == '\r') &&
                         c.value != 0xFFFE && c.value != 0xFFFF;
    if (!allowed) {
      out += "\xEF\xBF\xBD";  // U+FFFD
      i += c.length > 0 ? c.length : 1;
      continue;
    }
    switch (c.value) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out.append(text.substr(i, c.length));
    }
    i += c.length;
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string style_attr(const SvgStyle& s) {
  std::string a = " fill=\"" + escape(s.fill) + "\" stroke=\"" + escape(s.stroke) +
                  "\" stroke-width=\"" + num(s.stroke_width) + "\"";
  if (s.fill != "none" && s.opacity < 1.0) a += " fill-opacity=\"" + num(s.opacity) + "\"";
  if (!s.dash.empty()) a += " stroke-dasharray=\"" + escape(s.dash) + "\"";
  return a;
}

std::string title_element(std::string_view title) {
  return title.empty() ? std::string() : "<title>" + escape(title) + "</title>";
}

// The largest 1, 2 or 5 times a power of ten that is at most `limit`.
double nice_length(double limit) {
  const double power = std::pow(10.0, std::floor(std::log10(limit)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * power <= limit) return m * power;
  }
  return power;
}

constexpr double kTitlePx = 28.0;
constexpr double kLegendRowPx = 16.0;
constexpr double kSwatchPx = 18.0;

// Estimated width of text in a sans-serif font: about 0.6 em a Latin letter, 1 em a wide
// (East Asian) character. Used to keep labels apart and lay out the legend.
double text_px(std::string_view text, double size_px) {
  double em = 0;
  for (std::size_t i = 0; i < text.size();) {
    const detail::CodePoint c = detail::decode_utf8(text, i);
    em += c.value >= 0x1100 ? 1.0 : 0.6;
    i += c.length > 0 ? c.length : 1;
  }
  return em * size_px;
}

double legend_entry_px(const std::string& text) { return kSwatchPx + 6 + text_px(text, 11.0) + 18; }

template <class Entry>
std::vector<std::vector<std::size_t>> legend_rows(const std::vector<Entry>& entries, double total_w) {
  std::vector<std::vector<std::size_t>> rows(1);
  double x = 30.0;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const double w = legend_entry_px(entries[k].text);
    if (!rows.back().empty() && x + w > total_w - 10) {
      rows.emplace_back();
      x = 30.0;
    }
    rows.back().push_back(k);
    x += w;
  }
  return rows;
}

// A label spot inside a polygon: the middle of the best horizontal run, and the run's width.
struct Spot {
  Point2 at;
  double width;
};
Spot label_spot(const std::vector<Point2>& outer, const std::vector<std::vector<Point2>>& holes);

// Even-odd point-in-rings test (pixels).
bool inside_rings(const std::vector<std::vector<Point2>>& rings, const Point2& p) {
  bool in = false;
  for (const auto& ring : rings) {
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const Point2 &a = ring[i], &b = ring[j];
      if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) in = !in;
    }
  }
  return in;
}


// `text` cut to fit `width_px` at `size_px` (with "…"), or whole when it fits.
std::string fitted(std::string_view text, double size_px, double width_px) {
  if (text_px(text, size_px) <= width_px) return std::string(text);
  // Whole characters while they and the ellipsis fit (at least one), widths added as we go.
  const double ellipsis = text_px("\u2026", size_px);
  std::string out;
  double used = 0;
  for (std::size_t i = 0; i < text.size();) {
    const detail::CodePoint c = detail::decode_utf8(text, i);
    const std::size_t n = c.length > 0 ? c.length : 1;
    const double w = text_px(text.substr(i, n), size_px);
    if (used + w + ellipsis > width_px && !out.empty()) break;
    out.append(text.substr(i, n));
    used += w;
    i += n;
  }
  return out + "\u2026";
}

// A title line, shrunk to fit `width` when long.
std::string title_text(const std::string& text, double x, double y, double width, double size, bool centred) {
  const double fit = (width - 20) / std::max(1.0, text_px(text, 1.0));
  const double s = std::max(7.0, std::min(size, fit));
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + num(s) + "\" font-weight=\"bold\"" +
         (centred ? " text-anchor=\"middle\"" : "") + ">" + escape(fitted(text, s, width - 20)) + "</text>";
}

std::string swatch(SvgSwatch kind, const SvgStyle& style, double x, double y) {
  switch (kind) {
    case SvgSwatch::area: {
      SvgStyle s = style;
      if (s.stroke == "none" && s.fill == "none") s.stroke = "black";
      return "<rect x=\"" + num(x) + "\" y=\"" + num(y - 6) + "\" width=\"" + num(kSwatchPx) + "\" height=\"12\"" +
             style_attr(s) + "/>";
    }
    case SvgSwatch::line:
      return "<line x1=\"" + num(x) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x + kSwatchPx) + "\" y2=\"" + num(y) + "\"" +
             style_attr(style) + "/>";
    case SvgSwatch::marker:
      return "<circle cx=\"" + num(x + kSwatchPx / 2) + "\" cy=\"" + num(y) + "\" r=\"5\"" + style_attr(style) + "/>";
  }
  return {};
}

}  // namespace

// Labels in the order given, each at its own spot unless that overlaps one placed before: then
// at the nearest of a ring of spots around it that is free (or its own spot, if none is).
std::string SvgCanvas::placed_labels(const std::vector<Label>& labels) {
  struct Box {
    double x0, y0, x1, y1;
    bool meets(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  };
  std::vector<Box> placed;
  std::string out;
  for (const Label& l : labels) {
    const double w = text_px(l.text, l.size_px), h = l.size_px;
    // Anchor (text start or centre) and baseline of the label's own spot.
    const double ax = l.centred ? l.at_px.x() : l.at_px.x() + 4;
    const double by = l.centred ? l.at_px.y() + h / 3 : l.at_px.y() - 4;
    auto box_at = [&](double dx, double dy) {
      const double left = (l.centred ? ax - w / 2 : ax) + dx;
      return Box{left - 1, by + dy - h, left + w + 1, by + dy + h * 0.25};
    };
    double best_dx = 0, best_dy = 0;
    bool free = false;
    for (int ring = 0; ring <= 6 && !free; ++ring) {
      for (int k = 0; k < (ring == 0 ? 1 : 8) && !free; ++k) {
        static constexpr double kDir[8][2] = {{0, -1}, {0, 1}, {1, 0}, {-1, 0}, {1, -1}, {-1, -1}, {1, 1}, {-1, 1}};
        // Labels inside a polygon move in smaller steps (they must stay on it).
        const double step = l.inside_px.empty() ? 1.0 : 0.5;
        const double dx = ring == 0 ? 0 : kDir[k][0] * ring * step * (w / 2 + 2);
        const double dy = ring == 0 ? 0 : kDir[k][1] * ring * step * (h + 1);
        const Box b = box_at(dx, dy);
        // A polygon's name keeps its centre on the polygon.
        if (!l.inside_px.empty() && !inside_rings(l.inside_px, {l.at_px.x() + dx, l.at_px.y() + dy})) continue;
        bool clear = true;
        for (const Box& p : placed) clear = clear && !b.meets(p);
        if (clear) {
          free = true;
          best_dx = dx;
          best_dy = dy;
        }
      }
    }
    placed.push_back(box_at(best_dx, best_dy));
    out += "<text x=\"" + num(ax + best_dx) + "\" y=\"" + num(by + best_dy) + "\" font-size=\"" + num(l.size_px) + "\"" +
           (l.centred ? " text-anchor=\"middle\"" : "") + ">" + escape(l.text) + "</text>\n";
  }
  return out;
}

SvgCanvas::SvgCanvas(const Box2& view, double width_px)
    : view_(view), width_px_(width_px), margin_px_(30.0), layers_(kLayers) {
  const Point2 size = view.max - view.min;
  if (!view.min.allFinite() || !view.max.allFinite() || !size.allFinite() || !(size.x() > 0) ||
      !(size.y() > 0) || !(width_px > 0) || !std::isfinite(width_px)) {
    throw InvalidArgument("SVG view must be a finite box of positive width and height");
  }
  // Keep very tall views within twice the width.
  scale_ = std::min(width_px / size.x(), 2.0 * width_px / size.y());
  width_px_ = size.x() * scale_;
  height_px_ = size.y() * scale_;
}

Point2 SvgCanvas::to_px(const Point2& p) const {
  return {margin_px_ + (p.x() - view_.min.x()) * scale_,
          margin_px_ + (view_.max.y() - p.y()) * scale_};
}

std::string SvgCanvas::points_attr(const std::vector<Point2>& points) const {
  std::string out;
  for (const Point2& p : points) {
    const Point2 q = to_px(p);
    if (!out.empty()) out += ' ';
    out += num(q.x()) + "," + num(q.y());
  }
  return out;
}

void SvgCanvas::add(SvgLayer layer, std::string element) {
  layers_[static_cast<std::size_t>(layer)].push_back(std::move(element));
}

void SvgCanvas::polygon(SvgLayer layer, const std::vector<Point2>& outer,
                        const std::vector<std::vector<Point2>>& holes, const SvgStyle& style,
                        std::string_view title) {
  if (outer.empty()) return;
  std::string d;
  auto ring = [&](const std::vector<Point2>& points) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point2 q = to_px(points[i]);
      d += (i == 0 ? "M" : "L") + num(q.x()) + "," + num(q.y()) + " ";
    }
    d += "Z ";
  };
  ring(outer);
  for (const auto& h : holes) {
    if (!h.empty()) ring(h);
  }
  d.pop_back();
  add(layer, "<path d=\"" + d + "\" fill-rule=\"evenodd\"" + style_attr(style) + ">" +
                 title_element(title) + "</path>");
}

void SvgCanvas::polyline(SvgLayer layer, const std::vector<Point2>& points, const SvgStyle& style) {
  if (points.empty()) return;
  SvgStyle s = style;
  s.fill = "none";
  add(layer, "<polyline points=\"" + points_attr(points) + "\"" + style_attr(s) +
                 " stroke-linejoin=\"round\"/>");
}

void SvgCanvas::segment(SvgLayer layer, const Point2& a, const Point2& b, const SvgStyle& style) {
  const Point2 p = to_px(a);
  const Point2 q = to_px(b);
  add(layer, "<line x1=\"" + num(p.x()) + "\" y1=\"" + num(p.y()) + "\" x2=\"" + num(q.x()) +
                 "\" y2=\"" + num(q.y()) + "\"" + style_attr(style) + "/>");
}

void SvgCanvas::frame(SvgLayer layer, const std::vector<Point2>& points, bool closed, const SvgStyle& style,
                      std::size_t frame, std::size_t frames, double seconds) {
  if (!(frame < frames) || !(seconds > 0) || !std::isfinite(seconds)) {
    throw InvalidArgument("an animation frame needs frame < frames and a positive loop time");
  }
  if (points.empty()) return;
  std::string values, times;
  for (std::size_t f = 0; f < frames; ++f) {
    values += (f ? ";" : "") + std::string(f == frame ? "visible" : "hidden");
    times += (f ? ";" : "") + num(static_cast<double>(f) / static_cast<double>(frames));
  }
  SvgStyle st = style;
  if (!closed) st.fill = "none";
  add(layer, std::string("<") + (closed ? "polygon" : "polyline") + " points=\"" + points_attr(points) + "\"" + style_attr(st) +
                 " visibility=\"hidden\"><animate attributeName=\"visibility\" calcMode=\"discrete\" values=\"" + values +
                 "\" keyTimes=\"" + times + "\" dur=\"" + num(seconds) + "s\" repeatCount=\"indefinite\"/></" +
                 (closed ? "polygon" : "polyline") + ">");
}

void SvgCanvas::marker(SvgLayer layer, const Point2& at, double radius_px, const SvgStyle& style,
                       std::string_view title) {
  const Point2 p = to_px(at);
  add(layer, "<circle cx=\"" + num(p.x()) + "\" cy=\"" + num(p.y()) + "\" r=\"" + num(radius_px) +
                 "\"" + style_attr(style) + ">" + title_element(title) + "</circle>");
}

void SvgCanvas::label(const Point2& at, std::string_view text, double size_px, bool centred) {
  labels_.push_back({to_px(at), std::string(text), size_px, centred, {}});
}


void SvgCanvas::label_inside(const std::vector<Point2>& outer, const std::vector<std::vector<Point2>>& holes,
                             std::string_view text, double size_px) {
  if (outer.empty()) return;
  const Spot spot = label_spot(outer, holes);
  const double run_px = spot.width * scale_;
  const double natural = text_px(text, 1.0);
  const double size = std::max(7.0, std::min(size_px, run_px / std::max(natural, 1e-9)));
  Label l{to_px(spot.at), fitted(text, size, std::max(run_px, size)), size, true, {}};
  std::vector<Point2> ring;
  for (const Point2& p : outer) ring.push_back(to_px(p));
  l.inside_px.push_back(ring);
  for (const auto& h : holes) {
    ring.clear();
    for (const Point2& p : h) ring.push_back(to_px(p));
    l.inside_px.push_back(ring);
  }
  labels_.push_back(std::move(l));
}

void SvgCanvas::title(std::string_view text) { title_ = std::string(text); }

void SvgCanvas::legend(SvgSwatch swatch, const SvgStyle& style, std::string_view text) {
  // An entry longer than the picture is wide is shortened with "…".
  const std::string shown = fitted(text, 11.0, std::max(60.0, width_px_ - kSwatchPx - 30));
  for (const LegendEntry& e : legend_) {
    if (e.text == shown) return;
  }
  legend_.push_back({swatch, style, shown});
}

void SvgCanvas::robot(const Polygon& body, const Pose2& pose, const SvgStyle& style) {
  if (body.vertices.empty()) {
    marker(SvgLayer::robots, pose.position, 3.0, style);
    return;
  }
  const Eigen::Rotation2Dd rotation(pose.theta);
  std::vector<Point2> placed;
  for (const Point2& p : to_points(body)) placed.push_back(rotation * p + pose.position);
  polygon(SvgLayer::robots, placed, {}, style);
}

double SvgCanvas::top_px() const { return title_.empty() ? 0.0 : kTitlePx; }

// Legend rows: entries flow left to right and wrap at the picture's width.
double SvgCanvas::legend_px() const {
  if (legend_.empty()) return 0.0;
  return kLegendRowPx * static_cast<double>(legend_rows(legend_, width_px_ + 2 * margin_px_).size()) + 8.0;
}

Point2 SvgCanvas::size_px() const {
  return {width_px_ + 2 * margin_px_, top_px() + height_px_ + 2 * margin_px_ + legend_px()};
}

std::string SvgCanvas::body(std::string_view id_prefix) const {
  const double total_w = width_px_ + 2 * margin_px_;
  std::string out = "<rect width=\"" + num(total_w) + "\" height=\"" + num(size_px().y()) + "\" fill=\"white\"/>\n";
  if (!title_.empty()) out += title_text(title_, total_w / 2, 19.0, total_w, 14.0, true) + "\n";
  out += "<g transform=\"translate(0," + num(top_px()) + ")\">\n";
  const std::string prefix(id_prefix);
  for (std::size_t i = 0; i < kLayers; ++i) {
    const bool labels = i == static_cast<std::size_t>(SvgLayer::labels);
    if (layers_[i].empty() && !(labels && !labels_.empty())) continue;
    out += "<g id=\"" + escape(prefix) + kLayerIds[i] + "\">\n";
    for (const std::string& e : layers_[i]) out += e + "\n";
    if (labels) out += placed_labels(labels_);
    out += "</g>\n";
  }
  // Scale bar along the bottom margin: a round world length about a quarter of the width.
  const double world_width = view_.max.x() - view_.min.x();
  const double length = nice_length(world_width / 4.0);
  const double x0 = margin_px_;
  const double y0 = margin_px_ + height_px_ + 18.0;
  char text[64];
  std::snprintf(text, sizeof text, "%g", length);
  out += "<g id=\"" + escape(prefix) + "scale-bar\"><line x1=\"" + num(x0) + "\" y1=\"" + num(y0) + "\" x2=\"" +
         num(x0 + length * scale_) + "\" y2=\"" + num(y0) +
         "\" stroke=\"black\" stroke-width=\"2\"/><text x=\"" + num(x0 + length * scale_ + 6) +
         "\" y=\"" + num(y0 + 4) + "\" font-size=\"11\">" + text + (length == 1 ? " unit" : " units") + "</text></g>\n";
  if (!legend_.empty()) {
    out += "<g id=\"" + escape(prefix) + "legend\">\n";
    const auto rows = legend_rows(legend_, total_w);
    double y = margin_px_ + height_px_ + margin_px_ + 10.0;
    for (const auto& row : rows) {
      double x = margin_px_;
      for (std::size_t k : row) {
        const LegendEntry& e = legend_[k];
        out += swatch(e.swatch, e.style, x, y) + "<text x=\"" + num(x + kSwatchPx + 6) + "\" y=\"" + num(y + 4) +
               "\" font-size=\"11\">" + escape(e.text) + "</text>\n";
        x += legend_entry_px(e.text);
      }
      y += kLegendRowPx;
    }
    out += "</g>\n";
  }
  out += "</g>\n";
  return out;
}

std::string SvgCanvas::str() const {
  const Point2 size = size_px();
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(size.x()) + "\" height=\"" + num(size.y()) +
         "\" viewBox=\"0 0 " + num(size.x()) + " " + num(size.y()) + "\" font-family=\"sans-serif\">\n";
  if (!title_.empty()) out += "<title>" + escape(title_) + "</title>\n";
  out += body();
  out += "</svg>\n";
  return out;
}

std::string svg_panels(const std::vector<SvgCanvas>& panels, std::size_t columns, std::string_view title) {
  if (panels.empty() || columns < 1) throw InvalidArgument("svg_panels needs at least one panel and one column");
  columns = std::min(columns, panels.size());
  double cell_w = 0, cell_h = 0;
  for (const SvgCanvas& p : panels) {
    cell_w = std::max(cell_w, p.size_px().x());
    cell_h = std::max(cell_h, p.size_px().y());
  }
  const std::size_t rows = (panels.size() + columns - 1) / columns;
  const double top = title.empty() ? 0.0 : kTitlePx + 4;
  const double total_w = cell_w * static_cast<double>(columns), total_h = top + cell_h * static_cast<double>(rows);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(total_w) + "\" height=\"" + num(total_h) +
         "\" viewBox=\"0 0 " + num(total_w) + " " + num(total_h) + "\" font-family=\"sans-serif\">\n";
  if (!title.empty()) out += "<title>" + escape(title) + "</title>\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!title.empty()) out += title_text(std::string(title), total_w / 2, 20.0, total_w, 15.0, true) + "\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const double x = cell_w * static_cast<double>(i % columns), y = top + cell_h * static_cast<double>(i / columns);
    out += "<g id=\"panel-" + std::to_string(i + 1) + "\" transform=\"translate(" + num(x) + "," + num(y) + ")\">\n";
    out += panels[i].body("p" + std::to_string(i + 1) + "-");
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

namespace {

Spot label_spot(const std::vector<Point2>& outer, const std::vector<std::vector<Point2>>& holes) {
  // Scan lines between vertex heights (never through a vertex), crossings by the even-odd rule.
  std::vector<double> heights;
  auto add_heights = [&](const std::vector<Point2>& ring) {
    for (const Point2& p : ring) heights.push_back(p.y());
  };
  add_heights(outer);
  for (const auto& h : holes) add_heights(h);
  std::sort(heights.begin(), heights.end());
  heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
  // Lines at the middle and quarter heights of every band between consecutive vertex heights;
  // a run scores its width, capped by four times its line's distance from the band's edges (so
  // a label is not centred on a sliver or against an edge).
  struct Line {
    double y, clearance;
  };
  std::vector<Line> lines;
  for (std::size_t i = 0; i + 1 < heights.size(); ++i) {
    const double band = heights[i + 1] - heights[i];
    for (double f : {0.5, 0.25, 0.75}) lines.push_back({heights[i] + band * f, band * std::min(f, 1 - f)});
  }
  Point2 best = outer.front();
  double best_width = -1, best_run = 0;
  std::vector<double> xs;
  for (const Line& line : lines) {
    const double y = line.y;
    if (!(y > heights.front() && y < heights.back())) continue;
    xs.clear();
    auto cross = [&](const std::vector<Point2>& ring) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Point2& a = ring[i];
        const Point2& b = ring[(i + 1) % ring.size()];
        if ((a.y() < y) != (b.y() < y)) xs.push_back(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
      }
    };
    cross(outer);
    for (const auto& h : holes) cross(h);
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
      const double score = std::min(xs[i + 1] - xs[i], 4 * line.clearance);
      if (score > best_width) {
        best_width = score;
        best_run = xs[i + 1] - xs[i];
        best = {(xs[i] + xs[i + 1]) / 2, y};
      }
    }
  }
  return {best, best_run};
}

}  // namespace

Point2 label_point(const std::vector<Point2>& outer, const std::vector<std::vector<Point2>>& holes) {
  if (outer.empty()) throw InvalidArgument("label_point needs a polygon");
  return label_spot(outer, holes).at;
}

}  // namespace cspace
