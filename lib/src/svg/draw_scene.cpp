// SPDX-License-Identifier: MIT
// The standard picture of a scene, which every app starts from.
#include <cspace/svg.hpp>

namespace cspace {

SvgCanvas draw_scene(const Scene& scene, const SvgPalette& palette, const std::optional<Box2>& view, double width_px) {
  SvgCanvas canvas(view ? *view : extent(scene), width_px);
  if (scene.bounds) {
    const Point2 a = scene.bounds->min.approx();
    const Point2 b = scene.bounds->max.approx();
    canvas.polygon(SvgLayer::bounds, {a, {b.x(), a.y()}, b, {a.x(), b.y()}}, {}, palette.bounds,
                   "bounds");
    canvas.legend(SvgSwatch::area, palette.bounds, "workspace bounds");
  }
  for (const Polygon& e : scene.enclosures) {
    canvas.polygon(SvgLayer::bounds, to_points(e), {}, palette.bounds, "enclosure");
    canvas.legend(SvgSwatch::area, palette.bounds, "enclosure (free space inside)");
  }
  for (const Obstacle& o : scene.obstacles) {
    std::vector<std::vector<Point2>> holes;
    for (const Polygon& h : o.shape.holes) holes.push_back(to_points(h));
    const std::vector<Point2> outer = to_points(o.shape.outer);
    canvas.polygon(SvgLayer::obstacles, outer, holes, palette.obstacle, o.name);
    canvas.label_inside(outer, holes, o.name);
  }
  if (!scene.obstacles.empty()) canvas.legend(SvgSwatch::area, palette.obstacle, "obstacle");
  const bool robot = scene.robot && !scene.robot->is_point();
  for (const auto& [placement, name, style] :
       {std::tuple{&scene.start, "start", &palette.start},
        std::tuple{&scene.goal, "goal", &palette.goal}}) {
    if (!*placement) continue;
    const Pose2 pose = (*placement)->to_pose();
    if (robot) canvas.robot(scene.robot->shape, pose, palette.robot);
    canvas.marker(SvgLayer::markers, pose.position, 5.0, *style, name);
    canvas.label(pose.position, name);
  }
  if (robot && (scene.start || scene.goal)) {
    canvas.legend(SvgSwatch::area, palette.robot, "robot '" + scene.robot->name + "' at start and goal");
  }
  if (scene.start) canvas.legend(SvgSwatch::marker, palette.start, "start");
  if (scene.goal) canvas.legend(SvgSwatch::marker, palette.goal, "goal");
  return canvas;
}

}  // namespace cspace
