// SPDX-License-Identifier: MIT
// The Python module cspace._cspace: errors, exact numbers, polygons, scenes, file formats, regions, SVG.
#include "common.hpp"

#include <cmath>
#include <functional>
#include <sstream>
#include <type_traits>

namespace cspace::python {

using namespace pybind11::literals;
using release = py::call_guard<py::gil_scoped_release>;

// --- helpers shared with the other files ---------------------------------------------------

std::optional<Decimal> decimal_of(py::handle h) {
  PyObject* o = h.ptr();
  if (py::isinstance<DecimalValue>(h)) return h.cast<const DecimalValue&>().value;
  if (PyBool_Check(o)) return std::nullopt;  // True is not a coordinate
  if (PyUnicode_Check(o)) return Decimal::parse(h.cast<std::string>());
  if (PyFloat_Check(o)) return Decimal::from_double(PyFloat_AsDouble(o));
  if (PyLong_Check(o) || PyIndex_Check(o)) {  // NumPy's integers have __index__
    const auto i = py::reinterpret_steal<py::object>(PyNumber_Index(o));
    if (!i) throw py::error_already_set();
    int overflow = 0;
    const long long v = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
    if (overflow == 0) return Decimal(static_cast<std::int64_t>(v));
    return Decimal::parse(py::str(i).cast<std::string>());  // exact beyond 64 bits too
  }
  if (PyObject_HasAttrString(o, "__float__") && !PySequence_Check(o)) {  // NumPy's float32 and the like
    const double v = PyFloat_AsDouble(o);
    if (v == -1.0 && PyErr_Occurred()) throw py::error_already_set();
    return Decimal::from_double(v);
  }
  return std::nullopt;
}

py::str text_of(const std::string& s) {
  return py::reinterpret_steal<py::str>(
      PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "backslashreplace"));
}

py::array_t<double> points_array(const std::vector<Point2>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  double* d = a.mutable_data();
  for (std::size_t i = 0; i < points.size(); ++i) {
    d[2 * i] = points[i].x();
    d[2 * i + 1] = points[i].y();
  }
  return a;
}

std::vector<Point2> points_of(py::handle h, const char* what) {
  py::detail::make_caster<std::vector<Point2>> caster;
  if (!caster.load(h, true)) throw InvalidArgument(std::string(what) + " must be an N x 2 array of numbers");
  return py::detail::cast_op<std::vector<Point2>>(std::move(caster));
}

py::array_t<double> rows_array(const std::vector<std::vector<double>>& rows, std::size_t k) {
  py::array_t<double> a({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(k)});
  double* d = a.mutable_data();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < k; ++j) d[i * k + j] = j < rows[i].size() ? rows[i][j] : NAN;
  }
  return a;
}

namespace {

// The Decimal of a value for == and !=: nothing for what is not a number or not exact text.
std::optional<Decimal> comparable_decimal(const py::handle& h) {
  try {
    return decimal_of(h);
  } catch (const InvalidArgument&) {
    return std::nullopt;
  }
}

// Every Scene a Python user holds has valid shapes (the engines take that for granted): checked
// when one is made or a field is assigned, as validate() checks it except for where the start
// and goal lie (a blocked start is a query's status, not a bad scene).
void check_shapes(const Scene& s) {
  Scene shapes = s;
  shapes.start.reset();
  shapes.goal.reset();
  validate(shapes);
}

// Is the value within what a double can hold (to_double() would not overflow)?
bool within_double_range(const Decimal& d) {
  if (d.sign() == 0) return true;
  return static_cast<long>(d.digits().size()) + d.exponent() <= 308;
}

// --- exceptions ----------------------------------------------------------------------------

// Owned for the life of the process: the translator may run until the interpreter ends.
PyObject* g_error = nullptr;
PyObject* g_invalid_argument = nullptr;
PyObject* g_parse_error = nullptr;
PyObject* g_internal_error = nullptr;

void set_error(PyObject* type, const char* what) {
  const std::string text(what);
  PyErr_SetObject(type, text_of(text).ptr());
}

void bind_errors(py::module_& m) {
  g_error = PyErr_NewExceptionWithDoc(
      "cspace.Error",
      "Base of every exception cspace raises for bad input (cspace::Error). Expected outcomes of "
      "queries (no path, a blocked start) are statuses, never exceptions.",
      PyExc_RuntimeError, nullptr);
  const py::tuple invalid_bases = py::make_tuple(py::handle(g_error), py::handle(PyExc_ValueError));
  g_invalid_argument = PyErr_NewExceptionWithDoc(
      "cspace.InvalidArgument",
      "Arguments that violate a function's documented preconditions (a non-simple polygon, an empty "
      "name, a non-finite number, ...). Also a ValueError.",
      invalid_bases.ptr(), nullptr);
  py::dict parse_defaults("path"_a = "", "line"_a = 0, "column"_a = 0, "message"_a = "");
  g_parse_error = PyErr_NewExceptionWithDoc(
      "cspace.ParseError",
      "A file could not be read or does not follow its format. str() reads "
      "'FILE:LINE:COLUMN: error: MESSAGE'; attributes: path (as given), line and column (1-based, "
      "the column in bytes), message (without the location).",
      g_error, parse_defaults.ptr());
  g_internal_error = PyErr_NewExceptionWithDoc(
      "cspace.InternalError",
      "A broken internal invariant: a bug in cspace, never the input's fault (not a cspace.Error).",
      PyExc_RuntimeError, nullptr);
  if (!g_error || !g_invalid_argument || !g_parse_error || !g_internal_error) throw py::error_already_set();
  m.add_object("Error", py::handle(g_error));
  m.add_object("InvalidArgument", py::handle(g_invalid_argument));
  m.add_object("ParseError", py::handle(g_parse_error));
  m.add_object("InternalError", py::handle(g_internal_error));
  // add_object takes its own references; the globals keep the ones PyErr_NewException gave.

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ParseError& e) {
      const py::object error = py::reinterpret_borrow<py::object>(g_parse_error)(text_of(e.what()));
      error.attr("path") = text_of(e.path());
      error.attr("line") = e.line();
      error.attr("column") = e.column();
      error.attr("message") = text_of(e.message());
      PyErr_SetObject(g_parse_error, error.ptr());
    } catch (const InvalidArgument& e) {
      set_error(g_invalid_argument, e.what());
    } catch (const Error& e) {
      set_error(g_error, e.what());
    } catch (const InternalError& e) {
      set_error(g_internal_error, e.what());
    }
  });
}

// --- exact numbers -------------------------------------------------------------------------

Decimal decimal_arg(const py::handle& h) {
  std::optional<Decimal> d = decimal_of(h);
  if (!d) throw py::type_error("a Decimal, int, float or decimal str is expected, got " + std::string(py::str(py::type::of(h))));
  return *d;
}

void bind_decimal(py::module_& m) {
  py::class_<DecimalValue> d(m, "Decimal",
                             "An exact decimal number: the value ±digits·10^exponent of a decimal text such as "
                             "'0.3' or '-12.5e-3'. Sums, differences and products are exact "
                             "(Decimal('0.1') + '0.2' == Decimal('0.3')). Made from a str (read exactly, as files "
                             "are), an int (exact) or a float (its exact binary value, from_double). Every "
                             "coordinate argument of cspace accepts any of these.");
  d.def(py::init([](const py::object& value) { return DecimalValue{decimal_arg(value)}; }), "value"_a = 0,
        "The exact value of a Decimal, int, float (its binary value) or decimal str. InvalidArgument for bad "
        "text, NaN, infinity or a value beyond the double range.")
      .def_static("parse", [](std::string_view text) { return DecimalValue{Decimal::parse(text)}; }, "text"_a,
                  "Parses decimal text: sign, digits, point, exponent. InvalidArgument on anything else.")
      .def_static("from_double", [](double v) { return DecimalValue{Decimal::from_double(v)}; }, "value"_a,
                  "The exact value of a finite float (from_double(0.1) is 0.1000000000000000055511...).")
      .def("to_double", [](const DecimalValue& self) { return self.value.to_double(); }, "The nearest float.")
      .def("to_string", [](const DecimalValue& self) { return self.value.to_string(); },
           "The shortest text that parse() maps back to this exact value.")
      .def("sign", [](const DecimalValue& self) { return self.value.sign(); }, "-1, 0 or +1.")
      .def("digits", [](const DecimalValue& self) { return self.value.digits(); },
           "Significant digits without leading or trailing zeros ('' for zero).")
      .def("exponent", [](const DecimalValue& self) { return self.value.exponent(); },
           "Decimal exponent of the last significant digit: value = ±digits·10^exponent.")
      .def("__float__", [](const DecimalValue& self) { return self.value.to_double(); })
      .def("__bool__", [](const DecimalValue& self) { return self.value.sign() != 0; })
      .def("__str__", [](const DecimalValue& self) { return self.value.to_string(); }, "to_string().")
      .def("__repr__", [](const DecimalValue& self) { return "Decimal('" + self.value.to_string() + "')"; })
      .def("__hash__",
           [](const DecimalValue& self) -> py::ssize_t {
             // Equal to the hash of the float (and so of the int) when the value is one exactly;
             // values beyond the double range hash their text.
             if (within_double_range(self.value)) {
               const double v = self.value.to_double();
               if (Decimal::from_double(v) == self.value) return py::hash(py::float_(v));
             }
             return py::hash(py::str(self.value.to_string()));
           })
      .def(py::pickle([](const DecimalValue& self) { return py::make_tuple(self.value.to_string()); },
                      [](const py::tuple& t) { return DecimalValue{Decimal::parse(t[0].cast<std::string>())}; }));
  using D = const DecimalValue&;
  using E = const Decimal&;
  // == and != with anything: False and True for what is not a number (a str that is not decimal
  // text, NaN, None), as Python compares unrelated values; the ordering stays strict.
  d.def(
       "__eq__",
       [](D a, const py::object& b) {
         const std::optional<Decimal> v = comparable_decimal(b);
         return v && a.value == *v;
       },
       py::is_operator())
      .def(
          "__ne__",
          [](D a, const py::object& b) {
            const std::optional<Decimal> v = comparable_decimal(b);
            return !v || a.value != *v;
          },
          py::is_operator())
      .def("__lt__", [](D a, E b) { return a.value < b; }, py::is_operator())
      .def("__le__", [](D a, E b) { return a.value <= b; }, py::is_operator())
      .def("__gt__", [](D a, E b) { return a.value > b; }, py::is_operator())
      .def("__ge__", [](D a, E b) { return a.value >= b; }, py::is_operator())
      .def("__add__", [](D a, E b) { return DecimalValue{a.value + b}; }, py::is_operator())
      .def("__radd__", [](D a, E b) { return DecimalValue{b + a.value}; }, py::is_operator())
      .def("__sub__", [](D a, E b) { return DecimalValue{a.value - b}; }, py::is_operator())
      .def("__rsub__", [](D a, E b) { return DecimalValue{b - a.value}; }, py::is_operator())
      .def("__mul__", [](D a, E b) { return DecimalValue{a.value * b}; }, py::is_operator())
      .def("__rmul__", [](D a, E b) { return DecimalValue{b * a.value}; }, py::is_operator())
      .def("__neg__", [](D a) { return DecimalValue{-a.value}; }, py::is_operator())
      .def("__pos__", [](D a) { return a; }, py::is_operator());

  m.def("compare", [](E a, E b) { return compare(a, b); }, "a"_a, "b"_a,
        "Exact three-way comparison: negative, zero or positive as a <, =, > b.");
  m.def("within_coordinate_range", &within_coordinate_range, "d"_a,
        "True when |d| <= 1e100, the largest coordinate magnitude cspace takes.");
  m.def("check_coordinate_range", &check_coordinate_range, "d"_a,
        "Raises InvalidArgument naming d and the limit unless within_coordinate_range(d).");
}

// --- geometry value types ------------------------------------------------------------------

std::string point_text(const ExactPoint2& p) { return "(" + p.x.to_string() + ", " + p.y.to_string() + ")"; }

void bind_geometry(py::module_& m) {
  py::class_<Box2> box(m, "Box2", "An axis-aligned box in world units (floats), e.g. a drawing extent.");
  box.def(py::init([](const Point2& lo, const Point2& hi) { return Box2{lo, hi}; }), "min"_a = Point2(0, 0),
          "max"_a = Point2(0, 0));
  def_field(box, "min", &Box2::min, "Lower-left corner, a float array of shape (2,).");
  def_field(box, "max", &Box2::max, "Upper-right corner, a float array of shape (2,).");
  box.def("__repr__", [](const Box2& b) {
    std::ostringstream s;
    s.precision(17);
    s << "Box2((" << b.min.x() << ", " << b.min.y() << "), (" << b.max.x() << ", " << b.max.y() << "))";
    return s.str();
  });

  py::class_<ExactBox2> ebox(m, "ExactBox2",
                             "An axis-aligned box with exact corners; valid when min < max in both axes. Made "
                             "from (xmin, ymin, xmax, ymax), as four values or one tuple, or two points.");
  ebox.def(py::init([](const Decimal& x0, const Decimal& y0, const Decimal& x1, const Decimal& y1) {
             return ExactBox2{{x0, y0}, {x1, y1}};
           }),
           "xmin"_a, "ymin"_a, "xmax"_a, "ymax"_a)
      .def(py::init([](const std::array<Decimal, 4>& b) { return ExactBox2{{b[0], b[1]}, {b[2], b[3]}}; }), "box"_a)
      .def(py::init([](const std::pair<ExactPoint2, ExactPoint2>& b) { return ExactBox2{b.first, b.second}; }), "corners"_a,
           "From (min, max): two points.")
      .def(py::init([](const ExactPoint2& lo, const ExactPoint2& hi) { return ExactBox2{lo, hi}; }), "min"_a, "max"_a)
      .def(py::self == py::self)
      .def(py::self != py::self)
      .def("__repr__", [](const ExactBox2& b) { return "ExactBox2(" + point_text(b.min) + ", " + point_text(b.max) + ")"; });
  def_field(ebox, "min", &ExactBox2::min, "Lower-left corner (exact).");
  def_field(ebox, "max", &ExactBox2::max, "Upper-right corner (exact).");
  py::implicitly_convertible<py::tuple, ExactBox2>();
  py::implicitly_convertible<py::list, ExactBox2>();

  py::class_<Pose2> pose(m, "Pose2",
                         "A rigid placement: position in world units, heading theta in radians, counter-clockwise "
                         "from +x. Made from x, y, theta or from one (x, y, theta) sequence.");
  pose.def(py::init([](double x, double y, double theta) { return Pose2{{x, y}, theta}; }), "x"_a = 0.0, "y"_a = 0.0,
           "theta"_a = 0.0)
      .def(py::init([](const std::array<double, 3>& p) { return Pose2{{p[0], p[1]}, p[2]}; }), "pose"_a)
      .def("__repr__", [](const Pose2& p) {
        std::ostringstream s;
        s.precision(17);
        s << "Pose2(" << p.position.x() << ", " << p.position.y() << ", " << p.theta << ")";
        return s.str();
      });
  def_field(pose, "position", &Pose2::position, "World position of the body frame's origin, shape (2,).");
  def_field(pose, "theta", &Pose2::theta, "Heading, radians, counter-clockwise.");
  py::implicitly_convertible<py::tuple, Pose2>();
  py::implicitly_convertible<py::list, Pose2>();
  py::implicitly_convertible<py::array, Pose2>();

  py::class_<Polygon> polygon(m, "Polygon",
                              "A simple polygon given by its exact vertices in order, either orientation, without "
                              "repeating the first vertex. Made from a sequence of points ((x, y) tuples, lists, "
                              "rows of an N x 2 array; coordinates as Decimal, int, float or decimal str), or "
                              "from a Robot (its outline).");
  polygon.def(py::init([](std::vector<ExactPoint2> vertices) { return Polygon{std::move(vertices)}; }),
              "vertices"_a = std::vector<ExactPoint2>{})
      .def(py::init([](const Robot& robot) { return robot.shape; }), "robot"_a)
      .def("points", [](const Polygon& p) { return to_points(p); }, "The vertices as an N x 2 float array.")
      .def("__len__", [](const Polygon& p) { return p.vertices.size(); })
      .def(py::self == py::self)
      .def(py::self != py::self)
      .def("__repr__", [](const Polygon& p) {
        std::string s = "Polygon([";
        for (std::size_t i = 0; i < p.vertices.size(); ++i) s += (i ? ", " : "") + point_text(p.vertices[i]);
        return s + "])";
      });
  def_field(polygon, "vertices", &Polygon::vertices, "Boundary vertices in order, as (Decimal, Decimal) tuples (a copy).");
  py::implicitly_convertible<py::list, Polygon>();
  py::implicitly_convertible<py::tuple, Polygon>();
  py::implicitly_convertible<py::array, Polygon>();

  py::class_<PolygonWithHoles> pwh(m, "PolygonWithHoles",
                                   "A simple outer boundary and simple holes strictly inside it with disjoint "
                                   "interiors; ring orientation is free. A Polygon or a list of points converts to "
                                   "one without holes.");
  pwh.def(py::init([](Polygon outer, std::vector<Polygon> holes) { return PolygonWithHoles{std::move(outer), std::move(holes)}; }),
          "outer"_a = Polygon{}, "holes"_a = std::vector<Polygon>{})
      .def(py::self == py::self)
      .def(py::self != py::self)
      .def("__repr__", [](const PolygonWithHoles& p) {
        return "PolygonWithHoles(" + std::to_string(p.outer.vertices.size()) + " vertices, " +
               std::to_string(p.holes.size()) + " holes)";
      });
  def_field(pwh, "outer", &PolygonWithHoles::outer, "Outer boundary.");
  def_field(pwh, "holes", &PolygonWithHoles::holes, "Holes, each inside outer (a copy).");
  py::implicitly_convertible<Polygon, PolygonWithHoles>();
  py::implicitly_convertible<py::list, PolygonWithHoles>();
  py::implicitly_convertible<py::tuple, PolygonWithHoles>();
  py::implicitly_convertible<py::array, PolygonWithHoles>();

  py::class_<PolygonDefect> defect(m, "PolygonDefect", "What is wrong with a polygon, and where.");
  bind_enum<PolygonDefect::Kind>(defect, "Kind", "The kinds of defect find_defect() reports.",
                                 {{"too_few_vertices", PolygonDefect::Kind::too_few_vertices, "fewer than 3 distinct vertices"},
                                  {"repeated_vertex", PolygonDefect::Kind::repeated_vertex, "two consecutive vertices are equal"},
                                  {"zero_area", PolygonDefect::Kind::zero_area, "all vertices on one line"},
                                  {"self_intersection", PolygonDefect::Kind::self_intersection, "two non-consecutive edges meet"},
                                  {"hole_outside", PolygonDefect::Kind::hole_outside, "a hole is not strictly inside the outer boundary"},
                                  {"holes_overlap", PolygonDefect::Kind::holes_overlap, "two holes share points"},
                                  {"out_of_range", PolygonDefect::Kind::out_of_range, "a coordinate beyond 1e100"}});
  def_value(defect, "kind", &PolygonDefect::kind, "What is wrong.");
  def_value(defect, "vertex", &PolygonDefect::vertex, "0-based index of the first vertex involved.");
  def_value(defect, "ring", &PolygonDefect::ring, "0 for the outer boundary, 1 + i for hole i.");
  def_value(defect, "message", &PolygonDefect::message, "E.g. 'edge 2 (vertices 2-3) crosses edge 5 (vertices 5-6)'.");
  defect.def("__repr__", [](const PolygonDefect& d) { return "PolygonDefect('" + d.message + "')"; });

  bind_enum<PointSide>(m, "PointSide", "Where a point lies relative to a closed polygonal region.",
                       {{"outside", PointSide::outside, "not in the region (or in a hole)"}, {"boundary", PointSide::boundary, "on a ring"}, {"inside", PointSide::inside, "in the interior"}});

  m.def("twice_signed_area", &twice_signed_area, "polygon"_a,
        "The exact value of twice the signed area (shoelace); positive for counter-clockwise order.");
  m.def("area", &area, "polygon"_a, "Area as a float (absolute value).");
  m.def("is_counterclockwise", &is_counterclockwise, "polygon"_a, "True when the vertices run counter-clockwise (exact).");
  m.def("reversed", &reversed, "polygon"_a, "The polygon with its vertex order reversed (first vertex kept first).");
  m.def("to_points", &to_points, "polygon"_a, "The vertices as an N x 2 float array.");
  m.def("bounding_box", &bounding_box, "polygon"_a, "The exact bounding box; InvalidArgument without vertices.");
  m.def("make_rectangle", &make_rectangle, "x"_a, "y"_a, "w"_a, "h"_a,
        "The rectangle with lower-left corner (x, y), width w and height h, counter-clockwise from (x, y); "
        "InvalidArgument unless w > 0 and h > 0.");
  m.def(
      "as_rectangle",
      [](const Polygon& p) -> std::optional<py::tuple> {
        const auto r = as_rectangle(p);
        if (!r) return std::nullopt;
        return py::make_tuple((*r)[0], (*r)[1], (*r)[2], (*r)[3]);
      },
      "polygon"_a,
        "(x, y, w, h) when the polygon is exactly what make_rectangle() builds, else None.");
  m.def("locate_point", py::overload_cast<const Polygon&, const ExactPoint2&>(&locate_point), "polygon"_a, "p"_a,
        "Where p lies relative to the closed polygon, exactly. O(n).");
  m.def("locate_point", py::overload_cast<const PolygonWithHoles&, const ExactPoint2&>(&locate_point), "polygon"_a, "p"_a,
        "Where p lies relative to the closed polygon with holes (on a hole's ring is boundary).");
  m.def("find_defect", py::overload_cast<const Polygon&>(&find_defect), "polygon"_a,
        "The first defect of a polygon, decided exactly, or None when it is valid. O(n log n).");
  m.def("find_defect", py::overload_cast<const PolygonWithHoles&>(&find_defect), "polygon"_a,
        "The first defect of a polygon with holes (each ring, then holes inside and disjoint), or None.");
  m.def("validate", py::overload_cast<const PolygonWithHoles&, std::string_view>(&validate), "polygon"_a, "name"_a,
        "Raises InvalidArgument \"polygon 'NAME': MESSAGE\" when find_defect() reports a defect.");
}

// --- scenes --------------------------------------------------------------------------------

void bind_scene(py::module_& m) {
  py::class_<Obstacle> obstacle(m, "Obstacle", "A named obstacle: a closed polygonal region (with optional holes).");
  obstacle.def(py::init([](std::string name, PolygonWithHoles shape) { return Obstacle{std::move(name), std::move(shape)}; }),
               "name"_a, "shape"_a)
      .def(py::self == py::self)
      .def(py::self != py::self)
      .def("__repr__", [](const Obstacle& o) { return "Obstacle('" + o.name + "', " + std::to_string(o.shape.outer.vertices.size()) + " vertices)"; });
  def_field(obstacle, "name", &Obstacle::name, "Unique within a scene; no whitespace, no '#'.");
  def_field(obstacle, "shape", &Obstacle::shape, "The obstacle region.");

  py::class_<Robot> robot(m, "Robot",
                          "A rigid robot: a simple polygon in its body frame, reference point at the origin. No "
                          "vertices: a point robot.");
  robot.def(py::init([](std::string name, Polygon shape) { return Robot{std::move(name), std::move(shape)}; }), "name"_a,
            "shape"_a = Polygon{})
      .def("is_point", &Robot::is_point, "True for a point robot.")
      .def(py::self == py::self)
      .def(py::self != py::self)
      .def("__repr__", [](const Robot& r) { return "Robot('" + r.name + "', " + std::to_string(r.shape.vertices.size()) + " vertices)"; });
  def_field(robot, "name", &Robot::name, "No whitespace, no '#'.");
  def_field(robot, "shape", &Robot::shape, "Body-frame outline; empty for a point robot.");
  py::implicitly_convertible<Robot, Polygon>();

  py::class_<SourceLocation> source(m, "SourceLocation",
                                    "Where a statement was read: file, 1-based line and byte column (line 0: made in code).");
  def_value(source, "path", &SourceLocation::path, "The file name as given to the reader.");
  def_value(source, "line", &SourceLocation::line, "1-based line; 0 when not read from a file.");
  def_value(source, "column", &SourceLocation::column, "1-based byte column.");
  source.def("known", &SourceLocation::known, "True when the value was read from a file.");

  py::class_<Placement> placement(m, "Placement",
                                  "A start or goal: the robot's reference point and heading in degrees (exact, as in "
                                  "scene files). An (x, y) tuple converts to one at heading 0.");
  placement.def(py::init([](ExactPoint2 at, Decimal theta) { return Placement(std::move(at), std::move(theta)); }),
                "position"_a, "theta_degrees"_a = Decimal())
      .def("to_pose", &Placement::to_pose, "The placement as a Pose2 (radians).")
      .def(py::self == py::self)
      .def(py::self != py::self)
      .def("__repr__", [](const Placement& p) {
        return "Placement(" + point_text(p.position) + ", theta_degrees=" + p.theta_degrees.to_string() + ")";
      });
  def_field(placement, "position", &Placement::position, "World position of the robot's reference point (exact).");
  def_field(placement, "theta_degrees", &Placement::theta_degrees, "Heading in degrees, counter-clockwise from +x.");
  def_value(placement, "source", &Placement::source, "Where a file gave it.");
  py::implicitly_convertible<py::tuple, Placement>();
  py::implicitly_convertible<py::list, Placement>();

  py::class_<SceneChain> chain(m, "SceneChain",
                               "A planar kinematic chain as a scene file gives it: base pose, links, start and goal "
                               "joint angles (exact, degrees).");
  chain.def(py::init<>()).def(py::self == py::self).def(py::self != py::self);
  def_field(chain, "name", &SceneChain::name, "The chain's name.");
  def_field(chain, "base", &SceneChain::base, "Base position.");
  def_field(chain, "base_theta_degrees", &SceneChain::base_theta_degrees, "Base heading, degrees counter-clockwise.");
  def_field(chain, "lengths", &SceneChain::lengths, "Link lengths (> 0), base first.");
  def_field(chain, "widths", &SceneChain::widths, "Link widths (>= 0; 0 is a segment).");
  def_field(chain, "start_degrees", &SceneChain::start_degrees, "Start joint angles, one per link (empty: none).");
  def_field(chain, "goal_degrees", &SceneChain::goal_degrees, "Goal joint angles, one per link (empty: none).");

  py::class_<Scene> scene(m, "Scene",
                          "A planning problem: optional bounds, enclosures, named obstacles, an optional robot, start, "
                          "goal and chain. The free workspace is inside the bounds and enclosures, outside every "
                          "(closed) obstacle. Attributes return copies; assign to change them.");
  scene
      .def(py::init([](std::optional<ExactBox2> bounds, std::vector<Obstacle> obstacles, std::vector<Polygon> enclosures,
                       std::optional<Robot> r, std::optional<Placement> start, std::optional<Placement> goal,
                       std::optional<SceneChain> c) {
             Scene s;
             s.bounds = std::move(bounds);
             s.obstacles = std::move(obstacles);
             s.enclosures = std::move(enclosures);
             s.robot = std::move(r);
             s.start = std::move(start);
             s.goal = std::move(goal);
             s.chain = std::move(c);
             check_shapes(s);
             return s;
           }),
           "bounds"_a = py::none(), "obstacles"_a = std::vector<Obstacle>{}, "enclosures"_a = std::vector<Polygon>{},
           "robot"_a = py::none(), "start"_a = py::none(), "goal"_a = py::none(), "chain"_a = py::none(),
           "A scene made in code. Its shapes are checked (InvalidArgument naming the first bad one: polygons, names, "
           "bounds, the chain); validate() also checks that start and goal are free.")
      .def("find_obstacle",
           [](const Scene& s, std::string_view name) -> std::optional<Obstacle> {
             const Obstacle* o = s.find_obstacle(name);
             if (!o) return std::nullopt;
             return *o;
           },
           "name"_a, "The obstacle called name, or None.")
      .def(py::self == py::self)
      .def(py::self != py::self)
      .def("__repr__", [](const Scene& s) {
        return "Scene(" + std::to_string(s.obstacles.size()) + " obstacles" + (s.bounds ? ", bounds" : "") +
               (s.robot ? ", robot '" + s.robot->name + "'" : "") + (s.start ? ", start" : "") + (s.goal ? ", goal" : "") + ")";
      });
  // Assigning a field checks the scene it makes, and leaves the scene as it was when that fails.
  const auto checked_field = [&](const char* name, auto member, const char* doc) {
    using T = std::remove_reference_t<decltype(std::declval<Scene&>().*member)>;
    scene.def_property(
        name, [member](const Scene& self) -> T { return self.*member; },
        [member](Scene& self, T value) {
          Scene next = self;
          next.*member = std::move(value);
          check_shapes(next);
          self = std::move(next);
        },
        doc);
  };
  checked_field("bounds", &Scene::bounds, "Workspace limits, or None.");
  checked_field("enclosures", &Scene::enclosures, "Free-region boundaries (the .poly format's).");
  checked_field("obstacles", &Scene::obstacles, "Obstacles in file order.");
  checked_field("robot", &Scene::robot, "The robot, if the scene names one.");
  def_field(scene, "start", &Scene::start, "Start placement, or None.");
  def_field(scene, "goal", &Scene::goal, "Goal placement, or None.");
  checked_field("chain", &Scene::chain, "A kinematic chain, if the scene carries one.");

  bind_enum<PlacementProblem>(m, "PlacementProblem", "Where a placement sits relative to the scene's free region.",
                              {{"none", PlacementProblem::none, "in the free region or on its boundary"},
                               {"outside_bounds", PlacementProblem::outside_bounds, "outside the bounds"},
                               {"outside_enclosures", PlacementProblem::outside_enclosures, "outside every enclosure"},
                               {"inside_obstacle", PlacementProblem::inside_obstacle, "in an obstacle's interior"}});
  m.def(
      "check_placement",
      [](const Scene& s, const ExactPoint2& p) {
        std::size_t index = 0;
        const PlacementProblem problem = check_placement(s, p, &index);
        return std::make_pair(problem, problem == PlacementProblem::inside_obstacle ? std::optional<std::size_t>(index) : std::nullopt);
      },
      "scene"_a, "p"_a,
      "Checks p exactly against bounds, enclosures and obstacle interiors: (problem, obstacle index or None).");
  m.def("validate", py::overload_cast<const Scene&>(&validate), "scene"_a,
        "Checks a scene made in code as the readers check files; InvalidArgument naming the first problem.");
  m.def("extent", &extent, "scene"_a, "A drawing extent: the bounds, else the box around everything; a unit box when empty.");

  bind_enum<PathStatus>(m, "PathStatus",
                        "The outcome of a path query (visibility graph, mesh, grid search, Bug). str() is the name "
                        "every app's --json prints.",
                        {{"found", PathStatus::found, "a path from start to goal was returned"},
                         {"no_path", PathStatus::no_path, "start and goal are not connected"},
                         {"start_blocked", PathStatus::start_blocked, "the start is inside an obstacle (or its C-obstacle, or a blocked cell)"},
                         {"goal_blocked", PathStatus::goal_blocked, "the goal is"},
                         {"start_outside", PathStatus::start_outside, "the start is outside the bounds, enclosures or grid"},
                         {"goal_outside", PathStatus::goal_outside, "the goal is"},
                         {"limit_reached", PathStatus::limit_reached, "a time, expansion or step limit ended the search first"}});
  m.def("path_status_from_string", &path_status_from_string, "name"_a, "The PathStatus called name, or None.");
}

// --- file formats ----------------------------------------------------------------------------

void bind_io(py::module_& m) {
  bind_enum<SceneFormat>(m, "SceneFormat", "The scene file formats cspace reads and writes.",
                         {{"scene", SceneFormat::scene, "cspace's own .scene statements"}, {"wkt", SceneFormat::wkt, "POLYGON / MULTIPOLYGON well-known text"}, {"poly", SceneFormat::poly, "any-angle benchmark polygon maps"}});
  m.def("format_from_path", &format_from_path, "path"_a, "The format named by a file's extension, or None.");
  m.def("format_from_name", &format_from_name, "name"_a, "The format called name ('scene', 'wkt', 'poly'), or None.");
  m.def("format_name", [](SceneFormat f) { return std::string(format_name(f)); }, "format"_a, "'scene', 'wkt' or 'poly'.");

  py::class_<ReadOptions> options(m, "ReadOptions",
                                  "What a reader checks beyond the format: by default a file's start and goal must lie "
                                  "in the free workspace.");
  options.def(py::init([](bool check_start, bool check_goal) { return ReadOptions{check_start, check_goal}; }),
              "check_start"_a = true, "check_goal"_a = true);
  def_field(options, "check_start", &ReadOptions::check_start, "Check the file's start against bounds and obstacles.");
  def_field(options, "check_goal", &ReadOptions::check_goal, "Check the file's goal against bounds and obstacles.");

  m.def("parse_scene", &parse_scene, "text"_a, "path"_a = "<string>", "options"_a = ReadOptions{}, release(),
        "Parses .scene text (path only labels errors). ParseError on any problem.");
  m.def("parse_wkt", &parse_wkt, "text"_a, "path"_a = "<string>", release(),
        "Parses WKT POLYGON/MULTIPOLYGON text, each polygon an obstacle P1, P2, ... ParseError on any problem.");
  m.def("parse_poly", &parse_poly, "text"_a, "path"_a = "<string>", release(),
        "Parses a .poly map (enclosures and obstacles O1, O2, ...). ParseError on any problem.");
  m.def("parse", &parse, "text"_a, "format"_a, "path"_a = "<string>", "options"_a = ReadOptions{}, release(),
        "Parses text in the given format.");
  m.def(
      "read_scene_file",
      [](const py::object& path, std::optional<SceneFormat> format, const ReadOptions& checks) {
        const std::string p = path_of(path);
        py::gil_scoped_release unlocked;
        return read_scene_file(p, format, checks);
      },
      "path"_a, "format"_a = py::none(), "options"_a = ReadOptions{},
      "Reads a scene file (a str, bytes or os.PathLike path; GIL released); the format from format or else the extension. ParseError (at 1:1 for a file that "
        "cannot be opened, is empty or has no known extension).");
  m.def("format_scene", &format_scene, "scene"_a, release(), "Writes .scene text; parse_scene() of it gives back an equal Scene.");
  m.def("format_wkt", &format_wkt, "scene"_a, release(), "Writes the obstacles as WKT, one POLYGON a line (nothing else has a WKT form).");
  m.def("format_poly", &format_poly, "scene"_a,
        release(), "Writes a .poly map; InvalidArgument when an obstacle has holes or there are neither bounds nor enclosures.");
  m.def("format", &format, "scene"_a, "format"_a, release(), "Writes the scene in the given format.");

  py::class_<PointQuery> query(m, "PointQuery", "One start-goal query of a query file.");
  query.def(py::init([](ExactPoint2 start, ExactPoint2 goal) { return PointQuery{std::move(start), std::move(goal), {}}; }),
            "start"_a, "goal"_a);
  def_field(query, "start", &PointQuery::start, "Start point (exact).");
  def_field(query, "goal", &PointQuery::goal, "Goal point (exact).");
  def_value(query, "source", &PointQuery::source, "Where the line is (its first number).");
  m.def("parse_point_queries", &parse_point_queries, "text"_a, "path"_a = "<string>", release(),
        "Parses 'sx sy gx gy' lines (exact decimals; blank lines and # comments skipped). ParseError on a bad line.");
  m.def(
      "read_point_queries",
      [](const py::object& path) {
        const std::string p = path_of(path);
        py::gil_scoped_release unlocked;
        return read_point_queries(p);
      },
      "path"_a, "Reads and parses a query file (a str, bytes or os.PathLike path).");
  m.def("read_text_file", &read_text_file, "path"_a, release(), "Reads a whole file (ParseError at 1:1 when it cannot).");
  m.def("write_file_atomically", &write_file_atomically, "path"_a, "content"_a, release(),
        "Writes content to path through a temporary file renamed into place; Error on failure.");
  m.def(
      "write_files_atomically",
      [](const std::vector<std::pair<std::string, std::string>>& files) {
        std::vector<std::pair<std::string, std::string_view>> views(files.begin(), files.end());
        py::gil_scoped_release unlocked;
        write_files_atomically(views);
      },
      "files"_a, "Writes several (path, content) files all or nothing.");
}

// --- regions -------------------------------------------------------------------------------

void bind_region(py::module_& m) {
  py::class_<ApproxPolygon> approx(m, "ApproxPolygon", "A polygon with holes in floats, for drawing and output.");
  def_value(approx, "outer", &ApproxPolygon::outer, "Outer boundary, counter-clockwise, N x 2.");
  def_value(approx, "holes", &ApproxPolygon::holes, "Holes, clockwise, a list of N x 2 arrays.");
  approx.def("__repr__", [](const ApproxPolygon& p) {
    return "ApproxPolygon(" + std::to_string(p.outer.size()) + " vertices, " + std::to_string(p.holes.size()) + " holes)";
  });

  py::class_<Region> region(m, "Region",
                            "A closed region bounded by segments, held exactly (CGAL Epeck): polygons with holes with "
                            "disjoint interiors, possibly empty. Immutable; copies share data.");
  region.def(py::init<>(), "The empty region.")
      .def(py::init<const Polygon&>(), "polygon"_a, release(), "The region of a valid simple polygon.")
      .def(py::init<const PolygonWithHoles&>(), "polygon"_a, release(),
           "The region of a valid polygon with holes (InvalidArgument otherwise).")
      .def_static("box", &Region::box, "box"_a, "The axis-aligned box [min, max] (InvalidArgument unless min < max).")
      .def("empty", &Region::empty, "True when the region has no points.")
      .def("area", &Region::area, "The area, exact and rounded once.")
      .def("components", &Region::components, "Number of connected polygons with holes.")
      .def("vertex_count", &Region::vertex_count, "Total number of boundary vertices.")
      .def("is_convex", &Region::is_convex, "True when the region is one convex polygon without holes.")
      .def("bounding_box", &Region::bounding_box, "A box containing the region (rounded outward).")
      .def("polygons", &Region::polygons, "The polygons rounded to floats (outer counter-clockwise, holes clockwise).")
      .def("united", &Region::united, "other"_a, release(), "Regularised union.")
      .def("intersected", &Region::intersected, "other"_a, release(),
           "Regularised intersection (touching regions intersect in the empty region).")
      .def("subtracted", &Region::subtracted, "other"_a, release(), "Regularised difference.")
      .def_static("union_of", &Region::union_of, "regions"_a, release(), "Regularised union of many regions.")
      .def("__repr__", [](const Region& r) {
        return "Region(" + std::to_string(r.components()) + " components, " + std::to_string(r.vertex_count()) + " vertices)";
      });
  py::implicitly_convertible<Polygon, Region>();
  py::implicitly_convertible<PolygonWithHoles, Region>();

  bind_enum<Contact>(m, "Contact", "How two closed regions meet, decided exactly.",
                     {{"disjoint", Contact::disjoint, "no common point"}, {"touching", Contact::touching, "common boundary points only"}, {"overlapping", Contact::overlapping, "interiors meet (positive-area intersection)"}});
  py::class_<Relation> relation(m, "Relation", "The contact of two regions and the area they share.");
  relation.def(py::init<>());
  def_field(relation, "contact", &Relation::contact, "Exact classification.");
  def_field(relation, "overlap_area", &Relation::overlap_area, "Area of the intersection (exact, rounded once).");
  relation.def("__repr__", [](const Relation& r) {
    std::ostringstream s;
    s.precision(17);
    s << "Relation(" << to_string(r.contact) << ", overlap_area=" << r.overlap_area << ")";
    return s.str();
  });
  m.def("relate", &relate, "a"_a, "b"_a, release(), "Classifies how a and b meet (exactly).");
  m.def("to_wkt", &to_wkt, "region"_a, "The region as WKT (MULTIPOLYGON, or POLYGON EMPTY), 17 significant digits.");
}

// --- SVG -----------------------------------------------------------------------------------

void bind_svg(py::module_& m) {
  bind_enum<SvgLayer>(m, "SvgLayer", "Drawing layers, painted in this order; each one <g id=...> in the SVG.",
                      {{"bounds", SvgLayer::bounds},
                       {"cobstacles", SvgLayer::cobstacles},
                       {"obstacles", SvgLayer::obstacles},
                       {"overlaps", SvgLayer::overlaps},
                       {"graph_edges", SvgLayer::graph_edges},
                       {"halos", SvgLayer::halos},
                       {"paths", SvgLayer::paths},
                       {"robots", SvgLayer::robots},
                       {"markers", SvgLayer::markers},
                       {"labels", SvgLayer::labels}});
  bind_enum<SvgSwatch>(m, "SvgSwatch", "How a legend entry shows its layer.",
                       {{"area", SvgSwatch::area, "a filled square"}, {"line", SvgSwatch::line, "a line"}, {"marker", SvgSwatch::marker, "a round marker"}});

  py::class_<SvgStyle> style(m, "SvgStyle", "Appearance of one drawn item; widths in pixels of the picture.");
  style.def(py::init([](std::string fill, std::string stroke, double stroke_width, double opacity, std::string dash) {
              return SvgStyle{std::move(fill), std::move(stroke), stroke_width, opacity, std::move(dash)};
            }),
            "fill"_a = "none", "stroke"_a = "black", "stroke_width"_a = 1.0, "opacity"_a = 1.0, "dash"_a = "");
  def_field(style, "fill", &SvgStyle::fill, "Fill colour.");
  def_field(style, "stroke", &SvgStyle::stroke, "Stroke colour.");
  def_field(style, "stroke_width", &SvgStyle::stroke_width, "Pixels.");
  def_field(style, "opacity", &SvgStyle::opacity, "Fill opacity, 0..1.");
  def_field(style, "dash", &SvgStyle::dash, "SVG dash array (pixels), empty for solid.");

  py::class_<SvgPalette> palette(m, "SvgPalette", "Default styles used by draw_scene() and the apps.");
  palette.def(py::init<>());
  def_field(palette, "bounds", &SvgPalette::bounds, "Workspace limits.");
  def_field(palette, "obstacle", &SvgPalette::obstacle, "Obstacles.");
  def_field(palette, "cobstacle", &SvgPalette::cobstacle, "C-obstacles.");
  def_field(palette, "overlap", &SvgPalette::overlap, "Overlap regions.");
  def_field(palette, "edge", &SvgPalette::edge, "Graph edges.");
  def_field(palette, "path", &SvgPalette::path, "Paths.");
  def_field(palette, "robot", &SvgPalette::robot, "Robot footprints.");
  def_field(palette, "start", &SvgPalette::start, "Start marker.");
  def_field(palette, "goal", &SvgPalette::goal, "Goal marker.");

  using Rings = std::vector<std::vector<Point2>>;
  py::class_<SvgCanvas> canvas(m, "SvgCanvas",
                               "An SVG picture of a region of the world (y up, flipped for display), with a scale bar, "
                               "an optional title and legend. Points are N x 2 arrays.");
  canvas.def(py::init<const Box2&, double>(), "view"_a, "width_px"_a = 800.0,
             "A canvas showing view (world units) with a margin; InvalidArgument when view is empty or not finite.")
      .def("polygon", &SvgCanvas::polygon, "layer"_a, "outer"_a, "holes"_a = Rings{}, "style"_a = SvgStyle{},
           "title"_a = "", "A closed polygon (holes drawn with the even-odd rule).")
      .def("polyline", &SvgCanvas::polyline, "layer"_a, "points"_a, "style"_a = SvgStyle{}, "An open polyline.")
      .def("segment", &SvgCanvas::segment, "layer"_a, "a"_a, "b"_a, "style"_a = SvgStyle{}, "A straight segment.")
      .def("frame", &SvgCanvas::frame, "layer"_a, "points"_a, "closed"_a, "style"_a, "frame"_a, "frames"_a, "seconds"_a,
           "One frame of a looping animation (visible during frame `frame` of `frames` of a seconds-long loop).")
      .def("marker", &SvgCanvas::marker, "layer"_a, "at"_a, "radius_px"_a, "style"_a = SvgStyle{}, "title"_a = "",
           "A round marker of radius_px pixels.")
      .def("label", &SvgCanvas::label, "at"_a, "text"_a, "size_px"_a = 12.0, "centred"_a = false,
           "Text at a world point, moved when it would overlap an earlier label.")
      .def("label_inside", &SvgCanvas::label_inside, "outer"_a, "holes"_a, "text"_a, "size_px"_a = 12.0,
           "A polygon's name written inside it.")
      .def("title", &SvgCanvas::title, "text"_a, "The title line above the picture (also the document's <title>).")
      .def("legend", &SvgCanvas::legend, "swatch"_a, "style"_a, "text"_a, "A legend entry (repeated texts are not repeated).")
      .def("robot", &SvgCanvas::robot, "body"_a, "pose"_a, "style"_a = SvgStyle{},
           "A robot outline (body frame) placed at pose; a point robot draws a dot.")
      .def("str", &SvgCanvas::str, "The complete SVG document.")
      .def("__str__", &SvgCanvas::str, "The complete SVG document.")
      .def("size_px", &SvgCanvas::size_px, "Total width and height of the document in pixels.")
      .def("body", &SvgCanvas::body, "id_prefix"_a = "", "The content without prolog and outer <svg>, layer ids prefixed.");
  m.def("svg_panels", &svg_panels, "panels"_a, "columns"_a, "title"_a = "",
        "One SVG document of several canvases side by side, columns to a row, under a common title.");
  m.def("label_point", &label_point, "outer"_a, "holes"_a = Rings{},
        "A point inside a polygon (with holes) at which to write its name.");
  m.def("draw_scene", &draw_scene, "scene"_a, "palette"_a = SvgPalette{}, "view"_a = py::none(), "width_px"_a = 800.0,
        "A canvas with the scene drawn (bounds, enclosures, labelled obstacles, robot at start and goal, markers, "
        "legend); view defaults to extent(scene). str() of it is the SVG text.");
}

}  // namespace

void bind_core(py::module_& m) {
  bind_errors(m);
  bind_decimal(m);
  bind_geometry(m);
  bind_scene(m);
  bind_io(m);
  bind_region(m);
  bind_svg(m);
}

}  // namespace cspace::python

PYBIND11_MODULE(_cspace, m) {
  namespace cp = cspace::python;
  m.doc() =
      "cspace: exact 2-D collision geometry, configuration spaces and path planning (the C++ library's "
      "bindings). Coordinates are exact decimals: pass str for an exact value ('0.1'), float for its binary "
      "value. Paths and point sets are float64 arrays of shape (N, 2), SE(2) poses (N, 3).";
  m.def("version", &cspace::version, "The library's version as 'MAJOR.MINOR.PATCH' (of the library loaded).");
  m.attr("__version__") = cspace::version();
  cp::bind_core(m);
  cp::bind_engines(m);
  cp::bind_planning(m);
}
