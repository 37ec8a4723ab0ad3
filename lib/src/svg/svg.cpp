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
                                            "overlaps", "graph-edges", "paths",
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

}  // namespace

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

void SvgCanvas::marker(SvgLayer layer, const Point2& at, double radius_px, const SvgStyle& style,
                       std::string_view title) {
  const Point2 p = to_px(at);
  add(layer, "<circle cx=\"" + num(p.x()) + "\" cy=\"" + num(p.y()) + "\" r=\"" + num(radius_px) +
                 "\"" + style_attr(style) + ">" + title_element(title) + "</circle>");
}

void SvgCanvas::label(const Point2& at, std::string_view text, double size_px, bool centred) {
  const Point2 p = to_px(at);
  const std::string position =
      centred ? "x=\"" + num(p.x()) + "\" y=\"" + num(p.y() + size_px / 3) + "\" text-anchor=\"middle\""
              : "x=\"" + num(p.x() + 4) + "\" y=\"" + num(p.y() - 4) + "\"";
  add(SvgLayer::labels, "<text " + position + " font-size=\"" + num(size_px) + "\">" +
                            escape(text) + "</text>");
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

std::string SvgCanvas::str() const {
  const double total_w = width_px_ + 2 * margin_px_;
  const double total_h = height_px_ + 2 * margin_px_;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(total_w) + "\" height=\"" +
         num(total_h) + "\" viewBox=\"0 0 " + num(total_w) + " " + num(total_h) +
         "\" font-family=\"sans-serif\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t i = 0; i < kLayers; ++i) {
    if (layers_[i].empty()) continue;
    out += std::string("<g id=\"") + kLayerIds[i] + "\">\n";
    for (const std::string& e : layers_[i]) out += e + "\n";
    out += "</g>\n";
  }
  // Scale bar along the bottom margin: a round world length about a quarter of the width.
  const double world_width = view_.max.x() - view_.min.x();
  const double length = nice_length(world_width / 4.0);
  const double x0 = margin_px_;
  const double y0 = margin_px_ + height_px_ + 18.0;
  char text[64];
  std::snprintf(text, sizeof text, "%g", length);
  out += "<g id=\"scale-bar\"><line x1=\"" + num(x0) + "\" y1=\"" + num(y0) + "\" x2=\"" +
         num(x0 + length * scale_) + "\" y2=\"" + num(y0) +
         "\" stroke=\"black\" stroke-width=\"2\"/><text x=\"" + num(x0 + length * scale_ + 6) +
         "\" y=\"" + num(y0 + 4) + "\" font-size=\"11\">" + text + " units</text></g>\n";
  out += "</svg>\n";
  return out;
}

}  // namespace cspace
