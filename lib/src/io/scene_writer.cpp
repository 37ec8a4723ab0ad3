// SPDX-License-Identifier: MIT
// Writers for `.scene`, WKT and `.poly`. Numbers are written with Decimal::to_string, which
// parses back to the same exact value, so every writer round-trips with its reader.
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>

#include <sstream>

namespace cspace {
namespace {

void put_vertices(std::ostream& out, const Polygon& polygon) {
  for (const ExactPoint2& v : polygon.vertices) out << ' ' << v.x << ' ' << v.y;
}

void put_placement(std::ostream& out, const char* keyword, const Placement& p) {
  out << keyword << ' ' << p.position.x << ' ' << p.position.y;
  if (p.theta_degrees.sign() != 0) out << ' ' << p.theta_degrees;
  out << '\n';
}

// WKT rings are closed: the first vertex is repeated at the end.
void put_wkt_ring(std::ostream& out, const Polygon& ring) {
  out << '(';
  for (const ExactPoint2& v : ring.vertices) out << v.x << ' ' << v.y << ", ";
  out << ring.vertices.front().x << ' ' << ring.vertices.front().y << ')';
}

void put_poly_line(std::ostream& out, const Polygon& polygon) {
  out << polygon.vertices.size();
  put_vertices(out, polygon);
  out << '\n';
}

}  // namespace

std::string format_scene(const Scene& scene) {
  std::ostringstream out;
  out << "# cspace scene\n";
  if (scene.bounds) {
    const ExactBox2& b = *scene.bounds;
    out << "bounds " << b.min.x << ' ' << b.min.y << ' ' << b.max.x << ' ' << b.max.y << '\n';
  }
  for (const Polygon& e : scene.enclosures) {
    out << "enclosure";
    put_vertices(out, e);
    out << '\n';
  }
  for (const Obstacle& o : scene.obstacles) {
    const auto rectangle = o.shape.holes.empty() ? as_rectangle(o.shape.outer) : std::nullopt;
    if (rectangle) {
      const auto& [x, y, w, h] = *rectangle;
      out << "rect " << o.name << ' ' << x << ' ' << y << ' ' << w << ' ' << h << '\n';
      continue;
    }
    out << "obstacle " << o.name;
    put_vertices(out, o.shape.outer);
    out << '\n';
    for (const Polygon& h : o.shape.holes) {
      out << "hole " << o.name;
      put_vertices(out, h);
      out << '\n';
    }
  }
  if (scene.robot) {
    out << "robot " << scene.robot->name;
    put_vertices(out, scene.robot->shape);
    out << '\n';
  }
  if (scene.start) put_placement(out, "start", *scene.start);
  if (scene.goal) put_placement(out, "goal", *scene.goal);
  if (scene.chain) {
    const SceneChain& c = *scene.chain;
    out << "chain " << c.name << ' ' << c.base.x << ' ' << c.base.y << ' ' << c.base_theta_degrees << '\n';
    for (std::size_t i = 0; i < c.lengths.size(); ++i) out << "link " << c.lengths[i] << ' ' << c.widths[i] << '\n';
    for (const auto& [keyword, angles] : {std::pair{"chain-start", &c.start_degrees}, std::pair{"chain-goal", &c.goal_degrees}}) {
      if (angles->empty()) continue;
      out << keyword;
      for (const Decimal& a : *angles) out << ' ' << a;
      out << '\n';
    }
  }
  return out.str();
}

std::string format_wkt(const Scene& scene) {
  std::ostringstream out;
  for (const Obstacle& o : scene.obstacles) {
    out << "POLYGON (";
    put_wkt_ring(out, o.shape.outer);
    for (const Polygon& h : o.shape.holes) {
      out << ", ";
      put_wkt_ring(out, h);
    }
    out << ")\n";
  }
  return out.str();
}

std::string format_poly(const Scene& scene) {
  std::vector<Polygon> enclosures = scene.enclosures;
  if (enclosures.empty()) {
    if (!scene.bounds) {
      throw InvalidArgument("a .poly map needs bounds or enclosures to enclose the free space");
    }
    const ExactBox2& b = *scene.bounds;
    enclosures.push_back(make_rectangle(b.min.x, b.min.y, b.max.x - b.min.x, b.max.y - b.min.y));
  }
  std::ostringstream out;
  out << "polygon 1\n" << enclosures.size() << ' ' << scene.obstacles.size() << '\n';
  for (const Polygon& e : enclosures) put_poly_line(out, is_counterclockwise(e) ? e : reversed(e));
  for (const Obstacle& o : scene.obstacles) {
    if (!o.shape.holes.empty()) {
      throw InvalidArgument("the .poly format cannot hold obstacle '" + o.name + "', which has holes");
    }
    const Polygon& outer = o.shape.outer;
    put_poly_line(out, is_counterclockwise(outer) ? reversed(outer) : outer);
  }
  return out.str();
}

}  // namespace cspace
