// SPDX-License-Identifier: MIT
// Shared by the binding's files: the casters for exact numbers, exact points and point arrays.
#pragma once

#include <cspace/cspace.hpp>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cspace::python {

namespace py = pybind11;

/// The Python class `cspace.Decimal`: an exact decimal value. The type caster below turns a
/// cspace::Decimal into one of these and back, so C++ signatures keep cspace::Decimal.
struct DecimalValue {
  Decimal value;
};

/// The exact Decimal of a Python value: a cspace.Decimal, an int (exact), a float (its exact
/// binary value, Decimal::from_double) or a str (Decimal::parse, exactly as files are read).
/// Nothing for any other type (bool included); InvalidArgument for bad text, NaN or infinity.
std::optional<Decimal> decimal_of(py::handle h);

/// Text of a C++ string that may hold bytes that are not UTF-8 (escaped, never an exception).
py::str text_of(const std::string& s);

/// A file path from a str, bytes or os.PathLike (pathlib.Path), as os.fsdecode(os.fspath(p)).
inline std::string path_of(const py::object& p) {
  const py::module_ os = py::module_::import("os");
  return os.attr("fsdecode")(os.attr("fspath")(p)).cast<std::string>();
}

/// An N x 2 float64 array of points.
py::array_t<double> points_array(const std::vector<Point2>& points);
/// Points from anything NumPy reads as an N x 2 float array (an empty list is no points).
/// InvalidArgument naming `what` for another shape.
std::vector<Point2> points_of(py::handle h, const char* what);

/// An N x k float64 array of rows of length k (planning states).
py::array_t<double> rows_array(const std::vector<std::vector<double>>& rows, std::size_t k);

/// Adds a property `name` that returns a copy of `member` and assigns it (no references into
/// the C++ object, so a vector or optional member can be replaced safely).
template <typename C, typename T, typename... Options>
void def_field(py::class_<C, Options...>& cls, const char* name, T C::*member, const char* doc) {
  cls.def_property(
      name, [member](const C& self) -> T { return self.*member; },
      [member](C& self, T value) { self.*member = std::move(value); }, doc);
}

/// A read-only property returning a copy of `member`.
template <typename C, typename T, typename... Options>
void def_value(py::class_<C, Options...>& cls, const char* name, T C::*member, const char* doc) {
  cls.def_property_readonly(name, [member](const C& self) -> T { return self.*member; }, doc);
}

/// One value of an enum: its name (the C++ name, which is what to_string() gives) and a doc.
template <typename E>
struct EnumValue {
  const char* name;
  E value;
  const char* doc = nullptr;
};

/// Makes a C++ enum a Python enum whose names are the C++ names (the same as its to_string()),
/// `str()` of a value its name, and whose values may also be given as their names
/// (`pinches="closed"`). Unknown names are InvalidArgument.
template <typename E>
py::enum_<E> bind_enum(py::handle scope, const char* name, const char* doc, std::vector<EnumValue<E>> values) {
  py::enum_<E> e(scope, name, doc);
  for (const EnumValue<E>& v : values) e.value(v.name, v.value, v.doc);
  e.def(py::init([values](const std::string& text) {
          for (const EnumValue<E>& v : values) {
            if (text == v.name) return v.value;
          }
          std::string known;
          for (const EnumValue<E>& v : values) known += (known.empty() ? "" : ", ") + std::string(v.name);
          throw InvalidArgument("unknown name '" + text + "' (expected one of: " + known + ")");
        }),
        py::arg("name"), "The value called name.");
  e.attr("__str__") = py::cpp_function([](const py::object& self) { return self.attr("name"); },
                                       py::name("__str__"), py::is_method(e), "The value's name.");
  py::implicitly_convertible<py::str, E>();
  return e;
}

// The parts of the module, in the order the module initialiser calls them.
void bind_core(py::module_& m);
void bind_engines(py::module_& m);
void bind_planning(py::module_& m);

}  // namespace cspace::python

namespace pybind11::detail {

/// cspace::Decimal <-> cspace.Decimal (also read from int, float and str).
template <>
struct type_caster<cspace::Decimal> {
  PYBIND11_TYPE_CASTER(cspace::Decimal, const_name("Decimal"));
  bool load(handle src, bool /*convert*/) {
    if (!src) return false;
    std::optional<cspace::Decimal> d = cspace::python::decimal_of(src);
    if (!d) return false;
    value = std::move(*d);
    return true;
  }
  static handle cast(const cspace::Decimal& d, return_value_policy, handle) {
    return pybind11::cast(cspace::python::DecimalValue{d}).release();
  }
};

/// cspace::ExactPoint2 <-> a tuple of two Decimals (read from any sequence of two numbers or
/// decimal strings: tuples, lists, NumPy rows; or a scene's start or goal Placement, its position).
template <>
struct type_caster<cspace::ExactPoint2> {
  PYBIND11_TYPE_CASTER(cspace::ExactPoint2, const_name("tuple[Decimal, Decimal]"));
  bool load(handle src, bool /*convert*/) {
    if (src && isinstance<cspace::Placement>(src)) {
      value = src.cast<const cspace::Placement&>().position;
      return true;
    }
    if (!src || PyUnicode_Check(src.ptr()) || PyBytes_Check(src.ptr()) || !PySequence_Check(src.ptr())) return false;
    const Py_ssize_t n = PySequence_Size(src.ptr());
    if (n != 2) {
      if (n < 0) PyErr_Clear();
      return false;
    }
    const auto seq = reinterpret_borrow<sequence>(src);
    std::optional<cspace::Decimal> x = cspace::python::decimal_of(seq[0]);
    if (!x) return false;
    std::optional<cspace::Decimal> y = cspace::python::decimal_of(seq[1]);
    if (!y) return false;
    value = cspace::ExactPoint2{std::move(*x), std::move(*y)};
    return true;
  }
  static handle cast(const cspace::ExactPoint2& p, return_value_policy, handle) {
    return pybind11::make_tuple(p.x, p.y).release();
  }
};

/// std::vector<cspace::Point2> <-> an N x 2 float64 array (paths and point sets).
template <>
struct type_caster<std::vector<cspace::Point2>> {
  PYBIND11_TYPE_CASTER(std::vector<cspace::Point2>, const_name("numpy.ndarray[numpy.float64[N, 2]]"));
  bool load(handle src, bool /*convert*/) {
    if (!src || src.is_none() || PyUnicode_Check(src.ptr())) return false;
    auto a = array_t<double, array::c_style | array::forcecast>::ensure(src);
    if (!a) {
      PyErr_Clear();
      return false;
    }
    if (a.size() == 0 && a.ndim() <= 2) {
      value.clear();
      return true;
    }
    if (a.ndim() != 2 || a.shape(1) != 2) return false;
    value.resize(static_cast<std::size_t>(a.shape(0)));
    const double* d = a.data();
    for (std::size_t i = 0; i < value.size(); ++i) value[i] = cspace::Point2(d[2 * i], d[2 * i + 1]);
    return true;
  }
  static handle cast(const std::vector<cspace::Point2>& v, return_value_policy, handle) {
    return cspace::python::points_array(v).release();
  }
};

}  // namespace pybind11::detail
