// SPDX-License-Identifier: MIT
// SVG drawings of scenes, C-obstacles, graphs and paths in world coordinates (y up).
#pragma once

#include <cspace/export.hpp>
#include <cspace/polygon.hpp>
#include <cspace/scene.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cspace {

/// Drawing layers, painted in this order; each becomes one `<g id="…">` in the SVG.
enum class SvgLayer {
  bounds,       ///< workspace limits and enclosures
  cobstacles,   ///< C-space obstacles
  obstacles,    ///< workspace obstacles
  overlaps,     ///< shaded overlap regions
  graph_edges,  ///< graph edges (e.g. visibility graph)
  halos,        ///< light outlines under paths, so they stand out on obstacle outlines
  paths,        ///< paths and traces
  robots,       ///< robot footprints at poses
  markers,      ///< start, goal and other point markers
  labels,       ///< text labels
};

/// Appearance of one drawn item. Colours are any SVG colour text; widths are in pixels of the
/// final picture, independent of the world scale.
struct SvgStyle {
  std::string fill = "none";      ///< fill colour
  std::string stroke = "black";   ///< stroke colour
  double stroke_width = 1.0;      ///< pixels
  double opacity = 1.0;           ///< fill opacity, 0..1
  std::string dash;               ///< SVG dash array (pixels), empty for solid
};

/// How a legend entry shows its layer: a filled square, a line, or a round marker.
enum class SvgSwatch { area, line, marker };

/// An SVG picture of a region of the world. World y points up; the picture flips it for
/// display, keeps the aspect ratio, and draws a scale bar. A title (when set) stands above the
/// picture and a legend (one row per entry, in the order added) below it. Labels are placed so
/// that they do not overlap each other: one that would is moved to the nearest free spot close
/// to its point. Text is XML-escaped. Only SVG 1.1 features that browsers and librsvg draw
/// alike are used (no CSS, no fonts but the generic sans-serif, no filters).
class CSPACE_EXPORT SvgCanvas {
 public:
  /// A canvas showing `view` (world units) with a margin, `width_px` pixels wide.
  /// InvalidArgument when `view` is empty or not finite.
  explicit SvgCanvas(const Box2& view, double width_px = 800.0);

  /// A closed polygon (with holes, drawn with the even-odd rule).
  void polygon(SvgLayer layer, const std::vector<Point2>& outer,
               const std::vector<std::vector<Point2>>& holes, const SvgStyle& style,
               std::string_view title = {});
  /// An open polyline.
  void polyline(SvgLayer layer, const std::vector<Point2>& points, const SvgStyle& style);
  /// A straight segment.
  void segment(SvgLayer layer, const Point2& a, const Point2& b, const SvgStyle& style);
  /// One frame of a looping animation (SVG's SMIL `animate`, shown by browsers): the shape is
  /// visible only during frame `frame` of `frames` equal frames of a `seconds`-long loop.
  /// `closed`: a polygon, else a polyline (two points: a segment). InvalidArgument unless
  /// frame < frames and seconds > 0.
  void frame(SvgLayer layer, const std::vector<Point2>& points, bool closed, const SvgStyle& style, std::size_t frame,
             std::size_t frames, double seconds);
  /// A round marker of `radius_px` pixels.
  void marker(SvgLayer layer, const Point2& at, double radius_px, const SvgStyle& style,
              std::string_view title = {});
  /// Text at a world point: offset a little up and right of it, or centred on it; moved when
  /// it would overlap a label placed before it.
  void label(const Point2& at, std::string_view text, double size_px = 12.0, bool centred = false);
  /// A polygon's name written inside it: centred at label_point(), in a font small enough (down
  /// to 7 px, then shortened with "…") to fit the widest horizontal run there, and moved only
  /// to spots that stay inside the polygon when it would overlap an earlier label.
  void label_inside(const std::vector<Point2>& outer, const std::vector<std::vector<Point2>>& holes,
                    std::string_view text, double size_px = 12.0);
  /// The title line above the picture (also the document's `<title>`).
  void title(std::string_view text);
  /// A legend entry: `text` beside a swatch drawn in `style`. An entry with the same text as
  /// an earlier one is not repeated.
  void legend(SvgSwatch swatch, const SvgStyle& style, std::string_view text);
  /// A robot outline (body frame) placed at `pose`; a point robot (no vertices) draws a dot.
  void robot(const Polygon& body, const Pose2& pose, const SvgStyle& style);

  /// The complete SVG document.
  std::string str() const;

  /// Total width and height of the document in pixels (picture, margins, title and legend).
  Point2 size_px() const;
  /// The document's content without the XML prolog and outer `<svg>` element, as drawn at
  /// the origin; layer ids are prefixed with `id_prefix` (for several panels in one document).
  std::string body(std::string_view id_prefix = {}) const;

 private:
  struct Label {
    Point2 at_px;
    std::string text;
    double size_px;
    bool centred;
    std::vector<std::vector<Point2>> inside_px;  ///< rings (pixels) the label must stay in; empty: anywhere
  };
  struct LegendEntry {
    SvgSwatch swatch;
    SvgStyle style;
    std::string text;
  };
  Point2 to_px(const Point2& p) const;
  std::string points_attr(const std::vector<Point2>& points) const;
  void add(SvgLayer layer, std::string element);
  double top_px() const;
  double legend_px() const;
  static std::string placed_labels(const std::vector<Label>& labels);

  Box2 view_;
  double scale_;  // pixels per world unit
  double width_px_;
  double height_px_;
  double margin_px_;
  std::vector<std::vector<std::string>> layers_;
  std::vector<Label> labels_;
  std::string title_;
  std::vector<LegendEntry> legend_;
};

/// One SVG document of several canvases side by side, `columns` to a row, under a common
/// title (e.g. one panel per heading). InvalidArgument when `panels` is empty or columns < 1.
CSPACE_EXPORT std::string svg_panels(const std::vector<SvgCanvas>& panels, std::size_t columns,
                                     std::string_view title = {});

/// A point inside a polygon (with holes) at which to write its name: the middle of the longest
/// horizontal run through its interior, so a label of a non-convex or holed obstacle stands on
/// the obstacle (its centroid or box centre may lie outside it). Computed in doubles; for a
/// polygon thinner than rounding, a vertex.
CSPACE_EXPORT Point2 label_point(const std::vector<Point2>& outer,
                                 const std::vector<std::vector<Point2>>& holes);

/// Default styles used by draw_scene() and the apps.
struct SvgPalette {
  SvgStyle bounds{"none", "#333333", 1.5, 1.0, ""};         ///< workspace limits
  SvgStyle obstacle{"#7f8c8d", "#2c3e50", 1.0, 0.85, ""};   ///< obstacles
  SvgStyle cobstacle{"#f5b041", "#b9770e", 1.0, 0.35, ""};  ///< C-obstacles
  SvgStyle overlap{"#c0392b", "#922b21", 1.0, 0.55, ""};    ///< overlap regions
  SvgStyle edge{"none", "#5dade2", 0.6, 1.0, ""};           ///< graph edges
  SvgStyle path{"none", "#27ae60", 2.5, 1.0, ""};           ///< paths
  SvgStyle robot{"#8e44ad", "#5b2c6f", 1.0, 0.3, ""};       ///< robot footprints
  SvgStyle start{"#27ae60", "white", 1.5, 1.0, ""};         ///< start marker
  SvgStyle goal{"#c0392b", "white", 1.5, 1.0, ""};          ///< goal marker
};

/// A canvas for `scene` with its bounds, enclosures, obstacles (labelled with their names,
/// inside each obstacle), the robot at start and goal, the start and goal markers, and a legend
/// entry for each kind drawn. Apps add their own layers, legend entries and title.
/// The view is `view` when given, else extent(scene); the picture is `width_px` wide.
CSPACE_EXPORT SvgCanvas draw_scene(const Scene& scene, const SvgPalette& palette = {},
                                   const std::optional<Box2>& view = std::nullopt, double width_px = 800.0);

}  // namespace cspace
