// SPDX-License-Identifier: MIT
// The standard picture of a scene, which every app starts from.
#include <cspace/svg.hpp>

namespace cspace {

SvgCanvas draw_scene(const Scene& scene, const SvgPalette& palette, const std::optional<Box2>& view) {
  SvgCanvas canvas(view ? *view : extent(scene));
  if (scene.bounds) {
    const Point2 a = scene.bounds->min.approx();
    const Point2 b = scene.bounds->max.approx();
    canvas.polygon(SvgLayer::bounds, {a, {b.x(), a.y()}, b, {a.x(), b.y()}}, {}, palette.bounds,
                   "bounds");
  }
  for (const Polygon& e : scene.enclosures) {
    canvas.polygon(SvgLayer::bounds, to_points(e), {}, palette.bounds, "enclosure");
  }
  for (const Obstacle& o : scene.obstacles) {
    std::vector<std::vector<Point2>> holes;
    for (const Polygon& h : o.shape.holes) holes.push_back(to_points(h));
    canvas.polygon(SvgLayer::obstacles, to_points(o.shape.outer), holes, palette.obstacle, o.name);
    const ExactBox2 box = bounding_box(o.shape.outer);
    canvas.label((box.min.approx() + box.max.approx()) / 2.0, o.name, 12.0, true);
  }
  for (const auto& [placement, name, style] :
       {std::tuple{&scene.start, "start", &palette.start},
        std::tuple{&scene.goal, "goal", &palette.goal}}) {
    if (!*placement) continue;
    const Pose2 pose = (*placement)->to_pose();
    if (scene.robot && !scene.robot->is_point()) canvas.robot(scene.robot->shape, pose, palette.robot);
    canvas.marker(SvgLayer::markers, pose.position, 5.0, *style, name);
    canvas.label(pose.position, name);
  }
  return canvas;
}

}  // namespace cspace
