// SPDX-License-Identifier: MIT
// The Python module's engines: C-obstacles, overlaps, visibility graph, navigation mesh, grids, Bug, collision.
#include "common.hpp"

#include <limits>
#include <mutex>
#include <sstream>

namespace cspace::python {

using namespace pybind11::literals;
using release = py::call_guard<py::gil_scoped_release>;

namespace {

// --- C-obstacles and overlaps --------------------------------------------------------------

void bind_minkowski(py::module_& m) {
  bind_enum<MinkowskiMethod>(m, "MinkowskiMethod", "How minkowski_sum() computes a sum.",
                             {{"automatic", MinkowskiMethod::automatic, "convex hull for convex pairs, convex pieces with holes, else reduced convolution"},
                              {"reduced_convolution", MinkowskiMethod::reduced_convolution, "CGAL's reduced convolution (holes allowed)"},
                              {"full_convolution", MinkowskiMethod::full_convolution, "CGAL's full convolution (no holes)"},
                              {"convex_pieces", MinkowskiMethod::convex_pieces, "union of the convex pairwise sums"}});
  m.def("minkowski_sum", &minkowski_sum, "a"_a, "b"_a, "method"_a = MinkowskiMethod::automatic, release(),
        "The Minkowski sum A + B = {a + b}, exactly, as a Region (holes allowed; InvalidArgument for invalid "
        "polygons, or holes with full_convolution).");

  py::class_<ExactRotation> rotation(m, "ExactRotation",
                                     "The exact rotation cspace uses for a heading: quarter turns and a rest whose "
                                     "half-angle tangent is half_tangent / kHalfTangentDenominator, exactly on the unit "
                                     "circle; |actual - requested| <= kRotationTolerance rad.");
  def_value(rotation, "requested_degrees", &ExactRotation::requested_degrees, "The angle asked for.");
  def_value(rotation, "actual_degrees", &ExactRotation::actual_degrees, "The angle of the rotation used (nearest float).");
  def_value(rotation, "error_bound", &ExactRotation::error_bound, "Bound on |actual - requested|, radians: 0 or kRotationTolerance.");
  def_value(rotation, "quarter_turns", &ExactRotation::quarter_turns, "q mod 4, in 0..3.");
  def_value(rotation, "half_tangent", &ExactRotation::half_tangent, "n: the rest's half-angle tangent is n / 2**40.");
  m.attr("kHalfTangentDenominator") = kHalfTangentDenominator;
  m.attr("kRotationTolerance") = kRotationTolerance;
  m.def("exact_rotation", &exact_rotation, "theta_degrees"_a,
        "The exact rotation cspace uses for theta_degrees; InvalidArgument unless finite.");
  m.def("cobstacle", &cobstacle, "obstacle"_a, "robot"_a, "theta_degrees"_a = 0.0, release(),
        "The C-obstacle Q = A + (-R(theta)·robot) of a robot (body frame; a Robot or Polygon) translating at heading "
        "theta_degrees: the reference-point positions where it meets the obstacle (closed). A point robot gives A.");
  m.def("free_space", &free_space, "scene"_a, "robot"_a, "theta_degrees"_a = 0.0, release(),
        "The reference-point positions where the robot at the heading is inside the workspace without meeting an "
        "obstacle's interior. InvalidArgument for a scene without bounds or enclosures.");
}

void bind_overlap(py::module_& m) {
  py::class_<OverlapOptions> options(m, "OverlapOptions", "What analyse_overlaps() analyses.");
  options.def(py::init([](std::vector<double> thetas) { return OverlapOptions{std::move(thetas)}; }),
              "thetas_degrees"_a = std::vector<double>{0.0});
  def_field(options, "thetas_degrees", &OverlapOptions::thetas_degrees, "Robot headings in degrees; one C-space analysis each.");

  py::class_<PairOverlap> pair(m, "PairOverlap", "Two obstacles, how they meet in the workspace and, per heading, in C-space.");
  def_value(pair, "a", &PairOverlap::a, "Index of the first obstacle (a < b).");
  def_value(pair, "b", &PairOverlap::b, "Index of the second obstacle.");
  def_value(pair, "workspace", &PairOverlap::workspace, "A against B.");
  def_value(pair, "cspace", &PairOverlap::cspace, "Q_A against Q_B, one Relation per heading (options order).");
  pair.def(
          "closed_passage",
          [](const PairOverlap& p, std::size_t k) {
            if (k >= p.cspace.size()) throw py::index_error("heading index out of range");
            return p.closed_passage(k);
          },
          "k"_a = 0,
          "True at heading k when A and B are disjoint but their C-obstacles meet: the robot cannot pass between them.")
      .def("opens_at_some_heading", &PairOverlap::opens_at_some_heading,
           "True when the passage is closed at some heading but open at another.")
      .def("__repr__", [](const PairOverlap& p) {
        std::string s = "PairOverlap(" + std::to_string(p.a) + ", " + std::to_string(p.b) + ", workspace " + to_string(p.workspace.contact) + ", cspace [";
        for (std::size_t k = 0; k < p.cspace.size(); ++k) s += (k ? ", " : "") + std::string(to_string(p.cspace[k].contact));
        return s + "])";
      });

  py::class_<OverlapAnalysis> analysis(m, "OverlapAnalysis", "The result of analyse_overlaps().");
  def_value(analysis, "thetas_degrees", &OverlapAnalysis::thetas_degrees, "The headings analysed.");
  def_value(analysis, "rotations", &OverlapAnalysis::rotations, "The exact rotation used for each heading.");
  def_value(analysis, "cobstacles", &OverlapAnalysis::cobstacles, "C-obstacles as Regions, [heading][obstacle].");
  def_value(analysis, "pairs", &OverlapAnalysis::pairs,
            "Every pair not disjoint somewhere (workspace or a heading), ordered by (a, b).");
  def_value(analysis, "obstacle_count", &OverlapAnalysis::obstacle_count, "Obstacles in the scene.");
  def_value(analysis, "candidate_pairs", &OverlapAnalysis::candidate_pairs, "Pairs the bounding-box broad phase passed on.");

  m.def("analyse_overlaps", &analyse_overlaps, "scene"_a, "robot"_a = Polygon{}, "options"_a = OverlapOptions{}, release(),
        "Classifies every pair of obstacles in the workspace and, per heading, their C-obstacles for the robot "
        "(body frame; a Robot or Polygon, empty for a point). Bounding-box broad phase, exact classification.");
}

// --- shortest paths ------------------------------------------------------------------------

// The queries of a batch: an N x 4 float array of (sx, sy, gx, gy) rows, or a sequence of
// PointQuery, of (start, goal) pairs of points, or of four numbers (strings read exactly).
std::vector<std::pair<ExactPoint2, ExactPoint2>> queries_of(const py::handle& h) {
  std::vector<std::pair<ExactPoint2, ExactPoint2>> out;
  if (py::isinstance<py::array>(h)) {
    // Text and objects row by row, so decimal strings are read exactly (NumPy would read them
    // as doubles).
    const char kind = py::reinterpret_borrow<py::array>(h).dtype().kind();
    if (kind == 'U' || kind == 'S' || kind == 'O') return queries_of(h.attr("tolist")());
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
    if (!a) throw py::error_already_set();
    if (a.size() == 0) return out;
    if (a.ndim() != 2 || a.shape(1) != 4) throw InvalidArgument("queries must be an N x 4 array of (sx, sy, gx, gy) rows");
    const double* d = a.data();
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
      out.push_back({{Decimal::from_double(d[4 * i]), Decimal::from_double(d[4 * i + 1])},
                     {Decimal::from_double(d[4 * i + 2]), Decimal::from_double(d[4 * i + 3])}});
    }
    return out;
  }
  if (!py::isinstance<py::sequence>(h) || py::isinstance<py::str>(h)) throw py::type_error("queries must be a sequence");
  for (const py::handle item : py::reinterpret_borrow<py::sequence>(h)) {
    if (py::isinstance<PointQuery>(item)) {
      const auto& q = item.cast<const PointQuery&>();
      out.emplace_back(q.start, q.goal);
      continue;
    }
    py::detail::make_caster<ExactPoint2> s, g;
    if (py::isinstance<py::sequence>(item) && py::len(item) == 2) {
      const auto pair = py::reinterpret_borrow<py::sequence>(item);
      if (s.load(pair[0], true) && g.load(pair[1], true)) {
        out.emplace_back(py::detail::cast_op<ExactPoint2>(s), py::detail::cast_op<ExactPoint2>(g));
        continue;
      }
    }
    if (py::isinstance<py::sequence>(item) && py::len(item) == 4) {
      const auto row = py::reinterpret_borrow<py::sequence>(item);
      if (s.load(py::make_tuple(row[0], row[1]), true) && g.load(py::make_tuple(row[2], row[3]), true)) {
        out.emplace_back(py::detail::cast_op<ExactPoint2>(s), py::detail::cast_op<ExactPoint2>(g));
        continue;
      }
    }
    throw InvalidArgument("each query must be a PointQuery, a (start, goal) pair of points or (sx, sy, gx, gy)");
  }
  return out;
}

template <typename Engine, typename Query>
std::vector<ShortestPath> answer_all(const Engine& engine, const py::handle& queries, Query query) {
  const auto all = queries_of(queries);
  std::vector<ShortestPath> out;
  out.reserve(all.size());
  py::gil_scoped_release unlocked;
  for (const auto& [start, goal] : all) out.push_back(query(engine, start, goal));
  return out;
}

void bind_paths(py::module_& m) {
  bind_enum<Pinches>(m, "Pinches",
                     "Where a path may pass at a pinch (obstacles meeting at a single point): open (through it) or "
                     "closed (the any-angle benchmarks' model).",
                     {{"open", Pinches::open, "a path may pass through a pinch"}, {"closed", Pinches::closed, "a path keeps to one sector at a pinch"}});
  m.def("pinches_from_string", &pinches_from_string, "name"_a, "The Pinches called name, or None.");

  py::class_<ShortestPath> path(m, "ShortestPath", "A shortest path and what it cost to find.");
  def_value(path, "status", &ShortestPath::status, "found, no_path, start_blocked / goal_blocked, start_outside / goal_outside.");
  def_value(path, "reason", &ShortestPath::reason, "Why not found, e.g. \"start (3.5, 4) is inside obstacle 'A'\".");
  def_value(path, "obstacle", &ShortestPath::obstacle, "For a blocked start or goal: the obstacle's index, else None.");
  def_value(path, "length", &ShortestPath::length, "Euclidean length (0 when not found).");
  def_value(path, "points", &ShortestPath::points, "Start, the vertices passed, goal: an N x 2 float array.");
  def_value(path, "settled", &ShortestPath::settled, "Search nodes expanded (mesh: 0 when the line-of-sight walk found the path).");
  def_value(path, "query_edges", &ShortestPath::query_edges,
            "Edges added from start and goal (graph), nodes generated (mesh; triangles crossed by the line-of-sight walk).");
  def_value(path, "connect_seconds", &ShortestPath::connect_seconds, "Placing start and goal.");
  def_value(path, "search_seconds", &ShortestPath::search_seconds, "The search itself.");
  path.def("__repr__", [](const ShortestPath& p) {
    std::ostringstream s;
    s.precision(17);
    s << "ShortestPath(" << to_string(p.status) << ", length=" << p.length << ", " << p.points.size() << " points)";
    return s.str();
  });

  bind_enum<VisibilityMethod>(m, "VisibilityMethod", "How VisibilityGraph finds its edges.",
                              {{"naive", VisibilityMethod::naive, "every pair against every edge, O(n^3): the oracle"}, {"sweep", VisibilityMethod::sweep, "Lee's rotational sweep, O(n^2 log n)"}, {"reduced", VisibilityMethod::reduced, "the sweep from convex corners, bitangent edges only"}});
  bind_enum<SearchAlgorithm>(m, "SearchAlgorithm", "Shortest-path search on the visibility graph.",
                             {{"dijkstra", SearchAlgorithm::dijkstra, "Dijkstra, stopped when the goal is settled"}, {"astar", SearchAlgorithm::astar, "A* with the Euclidean distance"}});

  py::class_<VisibilityOptions> vopt(m, "VisibilityOptions", "What to build a VisibilityGraph for.");
  vopt.def(py::init([](VisibilityMethod method, std::optional<Polygon> robot, double theta, unsigned threads, Pinches pinches) {
             return VisibilityOptions{method, std::move(robot), theta, threads, pinches};
           }),
           "method"_a = VisibilityMethod::sweep, "robot"_a = py::none(), "theta_degrees"_a = 0.0, "threads"_a = 0u,
           "pinches"_a = Pinches::open);
  def_field(vopt, "method", &VisibilityOptions::method, "Construction: naive (O(n^3)), sweep (Lee 1978), reduced.");
  def_field(vopt, "robot", &VisibilityOptions::robot, "C-space mode: plan for this robot's reference point (None: a point).");
  def_field(vopt, "theta_degrees", &VisibilityOptions::theta_degrees, "Robot heading, degrees.");
  def_field(vopt, "threads", &VisibilityOptions::threads, "Build threads: 0 = one per core, 1 = the caller's only.");
  def_field(vopt, "pinches", &VisibilityOptions::pinches, "Pinches open or closed.");

  py::class_<VisibilityGraph> graph(m, "VisibilityGraph",
                                    "The visibility graph of a scene's free region (exact decisions; obstacles merged by "
                                    "exact union). One graph serves many queries; queries may run on many threads.");
  graph
      .def(py::init([](const Scene& scene, const VisibilityOptions& options) {
             py::gil_scoped_release unlocked;
             return std::make_unique<VisibilityGraph>(scene, options);
           }),
           "scene"_a, "options"_a = VisibilityOptions{},
           "Builds the graph (GIL released). InvalidArgument for an invalid scene or robot.")
      .def(py::init([](const Scene& scene, VisibilityMethod method, std::optional<Polygon> robot, double theta,
                       unsigned threads, Pinches pinches) {
             const VisibilityOptions options{method, std::move(robot), theta, threads, pinches};
             py::gil_scoped_release unlocked;
             return std::make_unique<VisibilityGraph>(scene, options);
           }),
           "scene"_a, py::kw_only(), "method"_a = VisibilityMethod::sweep, "robot"_a = py::none(),
           "theta_degrees"_a = 0.0, "threads"_a = 0u, "pinches"_a = Pinches::open,
           "Builds the graph with the options as keywords.")
      .def("vertex_count", &VisibilityGraph::vertex_count, "Number of graph vertices.")
      .def("edge_count", &VisibilityGraph::edge_count, "Number of undirected edges.")
      .def("vertices", &VisibilityGraph::vertices, "Vertex positions, an N x 2 float array.")
      .def(
          "edges",
          [](const VisibilityGraph& g) {
            const auto& e = g.edges();
            py::array_t<std::int64_t> a({static_cast<py::ssize_t>(e.size()), py::ssize_t{2}});
            std::int64_t* d = a.mutable_data();
            for (std::size_t i = 0; i < e.size(); ++i) {
              d[2 * i] = static_cast<std::int64_t>(e[i].first);
              d[2 * i + 1] = static_cast<std::int64_t>(e[i].second);
            }
            return a;
          },
          "Edges as an M x 2 int array of vertex indices (i < j), sorted.")
      .def("free_region", &VisibilityGraph::free_region, "The free region the graph lives in (a robot's free space).")
      .def("build_seconds", &VisibilityGraph::build_seconds, "Seconds spent building.")
      .def("visibility_seconds", &VisibilityGraph::visibility_seconds, "Seconds of that spent finding the edges.")
      .def("shortest_path", &VisibilityGraph::shortest_path, "start"_a, "goal"_a, "search"_a = SearchAlgorithm::astar,
           release(),
           "The shortest path in the closed free region; a point outside it gives start_blocked / goal_blocked or "
           "start_outside / goal_outside (points on the boundary are accepted).")
      .def(
          "shortest_paths",
          [](const VisibilityGraph& g, const py::object& queries, SearchAlgorithm search) {
            return answer_all(g, queries, [search](const VisibilityGraph& e, const ExactPoint2& a, const ExactPoint2& b) {
              return e.shortest_path(a, b, search);
            });
          },
          "queries"_a, "search"_a = SearchAlgorithm::astar,
          "Answers many queries on one build (GIL released): an N x 4 array of (sx, sy, gx, gy), or a list of "
          "PointQuery, (start, goal) pairs or 4-tuples. A list of ShortestPath, in order.");

  py::class_<NavigationMeshOptions> nopt(m, "NavigationMeshOptions", "What to build a NavigationMesh for.");
  nopt.def(py::init([](std::optional<Polygon> robot, double theta, Pinches pinches, bool line_of_sight) {
             return NavigationMeshOptions{std::move(robot), theta, pinches, line_of_sight};
           }),
           "robot"_a = py::none(), "theta_degrees"_a = 0.0, "pinches"_a = Pinches::open, "line_of_sight"_a = true);
  def_field(nopt, "robot", &NavigationMeshOptions::robot, "C-space mode: plan for this robot's reference point (None: a point).");
  def_field(nopt, "theta_degrees", &NavigationMeshOptions::theta_degrees, "Robot heading, degrees.");
  def_field(nopt, "pinches", &NavigationMeshOptions::pinches, "Pinches open or closed.");
  def_field(nopt, "line_of_sight", &NavigationMeshOptions::line_of_sight,
            "Walk the straight segment's triangles before searching (False: every query runs the interval search).");

  py::class_<NavigationMesh> mesh(m, "NavigationMesh",
                                  "The free region as a constrained Delaunay triangulation, searched with Polyanya "
                                  "(Cui, Harabor, Grastien, IJCAI 2017): the visibility graph's shortest lengths without "
                                  "building one. Queries may run on many threads.");
  mesh.def(py::init([](const Scene& scene, const NavigationMeshOptions& options) {
             py::gil_scoped_release unlocked;
             return std::make_unique<NavigationMesh>(scene, options);
           }),
           "scene"_a, "options"_a = NavigationMeshOptions{}, "Builds the mesh (GIL released). InvalidArgument for an invalid scene or robot.")
      .def(py::init([](const Scene& scene, std::optional<Polygon> robot, double theta, Pinches pinches, bool line_of_sight) {
             const NavigationMeshOptions options{std::move(robot), theta, pinches, line_of_sight};
             py::gil_scoped_release unlocked;
             return std::make_unique<NavigationMesh>(scene, options);
           }),
           "scene"_a, py::kw_only(), "robot"_a = py::none(), "theta_degrees"_a = 0.0, "pinches"_a = Pinches::open,
           "line_of_sight"_a = true,
           "Builds the mesh with the options as keywords.")
      .def("vertex_count", &NavigationMesh::vertex_count, "Mesh vertices (where the free region's boundary turns).")
      .def("triangle_count", &NavigationMesh::triangle_count, "Triangles of the free region.")
      .def(
          "triangles",
          [](const NavigationMesh& n) {
            const auto t = n.triangles();
            py::array_t<double> a({static_cast<py::ssize_t>(t.size()), py::ssize_t{3}, py::ssize_t{2}});
            double* d = a.mutable_data();
            for (std::size_t i = 0; i < t.size(); ++i) {
              for (std::size_t k = 0; k < 3; ++k) {
                d[6 * i + 2 * k] = t[i][k].x();
                d[6 * i + 2 * k + 1] = t[i][k].y();
              }
            }
            return a;
          },
          "The triangles, a T x 3 x 2 float array, counter-clockwise.")
      .def("free_region", &NavigationMesh::free_region, "The free region the mesh covers.")
      .def("build_seconds", &NavigationMesh::build_seconds, "Seconds spent building.")
      .def("mesh_seconds", &NavigationMesh::mesh_seconds, "Seconds of that spent triangulating.")
      .def("pinches", &NavigationMesh::pinches, "The pinch model the mesh was built for.")
      .def("shortest_path", &NavigationMesh::shortest_path, "start"_a, "goal"_a, release(),
           "The shortest path under the mesh's pinch model (statuses as VisibilityGraph.shortest_path).")
      .def(
          "shortest_paths",
          [](const NavigationMesh& n, const py::object& queries) {
            return answer_all(n, queries, [](const NavigationMesh& e, const ExactPoint2& a, const ExactPoint2& b) {
              return e.shortest_path(a, b);
            });
          },
          "queries"_a, "Answers many queries on one build (GIL released); as VisibilityGraph.shortest_paths.");
}

// --- grids ---------------------------------------------------------------------------------

// GridSearch is not thread-safe; with the GIL released during a search, a lock keeps two
// Python threads from using one engine at once.
struct LockedGridSearch {
  LockedGridSearch(const GridMap& map, const GridMoves& moves) : engine(map, moves) {}
  GridSearch engine;
  std::mutex busy;
};

py::array_t<std::int64_t> cells_array(const std::vector<Cell>& cells) {
  py::array_t<std::int64_t> a({static_cast<py::ssize_t>(cells.size()), py::ssize_t{2}});
  std::int64_t* d = a.mutable_data();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    d[2 * i] = cells[i].x;
    d[2 * i + 1] = cells[i].y;
  }
  return a;
}

void bind_grid(py::module_& m) {
  py::class_<Cell> cell(m, "Cell", "A grid cell: column x (0 at the left), row y (0 at the top), as in MovingAI maps.");
  cell.def(py::init([](int x, int y) { return Cell{x, y}; }), "x"_a = 0, "y"_a = 0)
      .def(py::init([](const std::array<int, 2>& c) { return Cell{c[0], c[1]}; }), "cell"_a)
      .def(py::self == py::self)
      .def(py::self != py::self)
      .def("__repr__", [](const Cell& c) { return "Cell(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"; });
  def_field(cell, "x", &Cell::x, "Column.");
  def_field(cell, "y", &Cell::y, "Row, downwards.");
  py::implicitly_convertible<py::tuple, Cell>();
  py::implicitly_convertible<py::list, Cell>();

  py::class_<GridMap> map(m, "GridMap", "A rectangular occupancy grid.");
  map.def(py::init<int, int>(), "width"_a, "height"_a,
          "A width x height grid of free cells; InvalidArgument unless both are positive (at most 2**28 cells).")
      .def_static(
          "from_array",
          [](const py::array_t<bool, py::array::c_style | py::array::forcecast>& blocked) {
            if (blocked.ndim() != 2) throw InvalidArgument("a grid is a 2-D bool array (rows, columns)");
            constexpr py::ssize_t kMax = std::numeric_limits<int>::max();
            if (blocked.shape(0) > kMax || blocked.shape(1) > kMax) {
              throw InvalidArgument("a grid of " + std::to_string(blocked.shape(0)) + " x " + std::to_string(blocked.shape(1)) +
                                    " cells is too large");
            }
            const auto h = static_cast<int>(blocked.shape(0)), w = static_cast<int>(blocked.shape(1));
            GridMap g(w, h);
            const bool* d = blocked.data();
            for (int y = 0; y < h; ++y) {
              for (int x = 0; x < w; ++x) {
                if (d[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)]) g.set_blocked(x, y, true);
              }
            }
            return g;
          },
          "blocked"_a, "A grid from a 2-D bool array indexed [row, column], True = blocked, row 0 at the top.")
      .def(
          "to_array",
          [](const GridMap& g) {
            py::array_t<bool> a({static_cast<py::ssize_t>(g.height()), static_cast<py::ssize_t>(g.width())});
            bool* d = a.mutable_data();
            for (int y = 0; y < g.height(); ++y) {
              for (int x = 0; x < g.width(); ++x) d[static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width()) + static_cast<std::size_t>(x)] = !g.free(x, y);
            }
            return a;
          },
          "The grid as a bool array [row, column], True = blocked.")
      .def_static("parse_movingai", &GridMap::parse_movingai, "text"_a, "path"_a = "<string>", release(),
                  "Parses a MovingAI .map ('.' and 'G' free; '@', 'O', 'T' blocked). ParseError on anything else.")
      .def_static("parse_ascii", &GridMap::parse_ascii, "text"_a, "path"_a = "<string>", release(),
                  "Parses plain ASCII rows ('.' and 'G' free; '#', '@', 'O', 'T' blocked).")
      .def_static("rasterize", &GridMap::rasterize, "scene"_a, "cell_size"_a, release(),
                  "Rasterises a scene's bounds at cell_size (exact): a cell is blocked when it meets an obstacle's interior.")
      .def_static(
          "read",
          [](const py::object& path) {
            const std::string p = path_of(path);
            py::gil_scoped_release unlocked;
            return GridMap::read(p);
          },
          "path"_a, "Reads a file (a str, bytes or os.PathLike path): .map as MovingAI, anything else as plain ASCII.")
      .def("width", &GridMap::width, "Columns.")
      .def("height", &GridMap::height, "Rows.")
      .def("free", &GridMap::free, "x"_a, "y"_a, "True for a cell inside the grid that is free.")
      .def("set_blocked", &GridMap::set_blocked, "x"_a, "y"_a, "blocked"_a = true, "Blocks or frees a cell (InvalidArgument outside).")
      .def("to_ascii", &GridMap::to_ascii, "The grid as plain ASCII ('.' free, '@' blocked).")
      .def("to_movingai", &GridMap::to_movingai, "The grid as a MovingAI .map.")
      .def("__repr__", [](const GridMap& g) { return "GridMap(" + std::to_string(g.width()) + " x " + std::to_string(g.height()) + ")"; });

  py::class_<GridMoves> moves(m, "GridMoves", "Which moves a grid allows and what they cost.");
  moves.def(py::init([](int c, bool octile, bool cut) { return GridMoves{c, octile, cut}; }), "connectivity"_a = 8,
            "octile"_a = true, "corner_cutting"_a = false);
  def_field(moves, "connectivity", &GridMoves::connectivity, "4 or 8.");
  def_field(moves, "octile", &GridMoves::octile, "Octile costs (diagonal sqrt 2); False: uniform, every move 1.");
  def_field(moves, "corner_cutting", &GridMoves::corner_cutting, "Allow a diagonal past a blocked side cell.");

  py::class_<Heuristic> heuristic(m, "Heuristic",
                                  "A heuristic of |dx|, |dy| by name: zero, manhattan, chebyshev, octile, euclidean, "
                                  "H/K and max(H1,H2). A str converts to one.");
  heuristic.def(py::init([](std::string_view name) { return Heuristic::parse(name); }), "name"_a)
      .def_static("parse", &Heuristic::parse, "name"_a, "Parses a name; InvalidArgument naming the problem otherwise.")
      .def("__call__", &Heuristic::operator(), "dx"_a, "dy"_a, "The value for offsets dx, dy (cells) to the goal.")
      .def("name", &Heuristic::name, "The canonical name.")
      .def("__repr__", [](const Heuristic& h) { return "Heuristic('" + h.name() + "')"; });
  py::implicitly_convertible<py::str, Heuristic>();

  py::class_<GridPath> gpath(m, "GridPath", "The result of a grid search.");
  def_value(gpath, "status", &GridPath::status, "found, no_path, start_blocked / goal_blocked, start_outside / goal_outside.");
  def_value(gpath, "reason", &GridPath::reason, "Why not found.");
  def_value(gpath, "cost", &GridPath::cost, "Path cost under the cost model.");
  gpath.def_property_readonly("cells", [](const GridPath& p) { return cells_array(p.cells); },
                              "Start to goal, an N x 2 int array of (x, y).");
  def_value(gpath, "expansions", &GridPath::expansions, "Nodes expanded.");
  def_value(gpath, "seconds", &GridPath::seconds, "Search time.");
  gpath.def("__repr__", [](const GridPath& p) {
    std::ostringstream s;
    s.precision(17);
    s << "GridPath(" << to_string(p.status) << ", cost=" << p.cost << ", " << p.cells.size() << " cells)";
    return s.str();
  });

  py::class_<LockedGridSearch> search(m, "GridSearch",
                                      "A* on a grid with preallocated per-cell arrays; weight 1 is A*, a zero heuristic "
                                      "Dijkstra, weight > 1 weighted A*. Searches release the GIL; one engine serves one "
                                      "search at a time.");
  search.def(py::init<const GridMap&, const GridMoves&>(), "map"_a, "moves"_a = GridMoves{},
             "An engine for map and moves (copies the cells it needs).")
      .def(
          "search",
          [](LockedGridSearch& s, const Cell& start, const Cell& goal, const Heuristic& h, double weight) {
            py::gil_scoped_release unlocked;
            const std::lock_guard<std::mutex> lock(s.busy);
            return s.engine.search(start, goal, h, weight);
          },
          "start"_a, "goal"_a, "heuristic"_a = Heuristic::parse("octile"), "weight"_a = 1.0,
          "Searches from start to goal. Off-grid or blocked ends are statuses; InvalidArgument for a weight below 1.")
      .def(
          "expanded",
          [](LockedGridSearch& s, int x, int y) {
            const std::lock_guard<std::mutex> lock(s.busy);
            return s.engine.expanded(x, y);
          },
          "x"_a, "y"_a, "After a search: was the cell expanded by it?")
      .def("memory_bytes", [](const LockedGridSearch& s) { return s.engine.memory_bytes(); },
           "Bytes held for the per-cell arrays and the open list.");

  py::class_<HeuristicAudit> audit_result(m, "HeuristicAudit", "What an audit found for one heuristic.");
  def_value(audit_result, "reachable", &HeuristicAudit::reachable, "Cells that can reach the goal.");
  def_value(audit_result, "admissible", &HeuristicAudit::admissible, "h <= h* on every reachable cell.");
  def_value(audit_result, "inadmissible", &HeuristicAudit::inadmissible, "Cells where h > h*.");
  def_value(audit_result, "worst_cell", &HeuristicAudit::worst_cell, "The cell with the largest h - h*.");
  def_value(audit_result, "worst_h", &HeuristicAudit::worst_h, "h there.");
  def_value(audit_result, "worst_hstar", &HeuristicAudit::worst_hstar, "h* there.");
  def_value(audit_result, "consistent", &HeuristicAudit::consistent, "h(n) <= c(n, n') + h(n') on every move.");
  def_value(audit_result, "inconsistent", &HeuristicAudit::inconsistent, "Moves that break it.");
  def_value(audit_result, "worst_from", &HeuristicAudit::worst_from, "The move with the largest h(n) - c - h(n'): from.");
  def_value(audit_result, "worst_to", &HeuristicAudit::worst_to, "... to.");
  def_value(audit_result, "worst_excess", &HeuristicAudit::worst_excess, "That largest value (<= 0 when consistent).");

  m.def(
      "cost_to_go",
      [](const GridMap& map_, const GridMoves& moves_, const Cell& goal) {
        std::vector<double> h;
        {
          py::gil_scoped_release unlocked;
          h = cost_to_go(map_, moves_, goal);
        }
        py::array_t<double> a({static_cast<py::ssize_t>(map_.height()), static_cast<py::ssize_t>(map_.width())});
        std::copy(h.begin(), h.end(), a.mutable_data());
        return a;
      },
      "map"_a, "moves"_a, "goal"_a,
      "The true cost-to-go h* of every cell as a float array [row, column] (inf where the goal cannot be reached). "
      "InvalidArgument for a blocked or outside goal.");
  m.def("audit", &audit, "map"_a, "moves"_a, "goal"_a, "heuristic"_a, release(),
        "Audits a heuristic for goal against h* (admissible, consistent, worst cells; tolerance 1e-9).");

  py::class_<Scenario> scenario(m, "Scenario", "One MovingAI scenario line.");
  def_value(scenario, "bucket", &Scenario::bucket, "Bucket.");
  def_value(scenario, "map", &Scenario::map, "The map name as written.");
  def_value(scenario, "width", &Scenario::width, "Map width.");
  def_value(scenario, "height", &Scenario::height, "Map height.");
  def_value(scenario, "start", &Scenario::start, "Start cell.");
  def_value(scenario, "goal", &Scenario::goal, "Goal cell.");
  def_value(scenario, "optimal", &Scenario::optimal, "Optimal length (octile costs, no corner cutting).");
  def_value(scenario, "line", &Scenario::line, "Line in the file.");
  m.def("parse_scenarios", &parse_scenarios, "text"_a, "path"_a = "<string>",
        "Parses a .scen ('version 1', then 'bucket map w h sx sy gx gy optimal' rows).");
  m.def("check_scenarios", &check_scenarios, "scenarios"_a, "map"_a, "scen_path"_a, "map_path"_a,
        "ParseError at the first scenario whose map size does not match map.");
  m.def(
      "run_scenarios",
      [](const GridMap& map_, const std::vector<Scenario>& scenarios, const Heuristic& h) {
        py::gil_scoped_release unlocked;
        GridSearch engine(map_, GridMoves{8, true, false});  // the benchmark's rules
        std::vector<GridPath> out;
        out.reserve(scenarios.size());
        for (const Scenario& s : scenarios) out.push_back(engine.search(s.start, s.goal, h));
        return out;
      },
      "map"_a, "scenarios"_a, "heuristic"_a = Heuristic::parse("octile"),
      "Runs every scenario as cspace-grid scen does (8-connected, octile costs, no corner cutting; GIL released): "
      "one GridPath each, in order, to compare with Scenario.optimal.");
  m.def("polygon_map", &polygon_map, "map"_a, release(),
        "The grid as an exact polygon map: bounds [0, width] x [0, height], blocked runs as rectangles O1, O2, ...");
  m.def("cell_centre", &cell_centre, "map"_a, "cell"_a, "The centre of a cell in polygon_map()'s coordinates (exact).");
}

// --- Bug -----------------------------------------------------------------------------------

void bind_bug(py::module_& m) {
  bind_enum<BugAlgorithm>(m, "BugAlgorithm", "Which Bug algorithm (Lumelsky and Stepanov 1987).",
                          {{"bug1", BugAlgorithm::bug1, "circle the obstacle, leave at the point closest to the goal"}, {"bug2", BugAlgorithm::bug2, "leave at the first closer m-line point"}});
  bind_enum<FollowSide>(m, "FollowSide", "Which hand touches the obstacle while following its boundary.",
                        {{"left", FollowSide::left, "obstacle on the left: round it counter-clockwise"}, {"right", FollowSide::right, "obstacle on the right: round it clockwise"}});
  py::class_<BugOptions> options(m, "BugOptions", "Options of run_bug().");
  options.def(py::init([](BugAlgorithm a, FollowSide s) { return BugOptions{a, s}; }), "algorithm"_a = BugAlgorithm::bug2,
              "side"_a = FollowSide::left);
  def_field(options, "algorithm", &BugOptions::algorithm, "Bug 1 or Bug 2.");
  def_field(options, "side", &BugOptions::side, "Following side.");

  py::class_<BugResult> result(m, "BugResult", "What a Bug run did.");
  def_value(result, "status", &BugResult::status, "found, no_path (the algorithm's failure rule), blocked or outside ends.");
  def_value(result, "reason", &BugResult::reason, "Why not, when not found.");
  def_value(result, "trace", &BugResult::trace, "The robot's path, start first, an N x 2 float array.");
  def_value(result, "length", &BugResult::length, "Length of the trace.");
  def_value(result, "hits", &BugResult::hits, "Hit points H1, H2, ..., N x 2.");
  def_value(result, "leaves", &BugResult::leaves, "Leave points L1, L2, ..., N x 2.");
  def_value(result, "distance", &BugResult::distance, "D: start-goal distance.");
  def_value(result, "perimeters", &BugResult::perimeters, "P_i of each obstacle met, in order.");
  def_value(result, "crossings", &BugResult::crossings, "n_i: times the m-line crosses obstacle i's boundary.");
  def_value(result, "bound", &BugResult::bound, "D + 1.5 sum P_i (Bug 1) or D + 0.5 sum n_i P_i (Bug 2).");
  def_value(result, "bound_holds", &BugResult::bound_holds, "length <= bound.");
  m.def("run_bug", &run_bug, "scene"_a, "start"_a, "goal"_a, "options"_a = BugOptions{}, release(),
        "Runs Bug 1 or Bug 2 from start to goal in the scene's free region, in exact geometry.");
}

// --- collision -----------------------------------------------------------------------------

std::vector<Pose2> poses_of(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  if (a.size() == 0) return {};
  if (a.ndim() != 2 || a.shape(1) != 3) throw InvalidArgument("poses must be an N x 3 array of (x, y, yaw) rows, yaw in radians");
  std::vector<Pose2> out(static_cast<std::size_t>(a.shape(0)));
  const double* d = a.data();
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Pose2{{d[3 * i], d[3 * i + 1]}, d[3 * i + 2]};
  return out;
}

void bind_collision(py::module_& m) {
  py::class_<ChainLink> link(m, "ChainLink", "One link of a planar kinematic chain.");
  link.def(py::init([](double length, double width) { return ChainLink{length, width}; }), "length"_a = 1.0, "width"_a = 0.0);
  def_field(link, "length", &ChainLink::length, "Along the link (> 0).");
  def_field(link, "width", &ChainLink::width, "Across it (>= 0; 0 is a segment).");

  py::class_<ChainPose> cpose(m, "ChainPose", "Where a chain stands: its base pose and one joint angle per link (radians, relative).");
  cpose.def(py::init([](Pose2 base, std::vector<double> joints) { return ChainPose{base, std::move(joints)}; }),
            "base"_a = Pose2{}, "joints"_a = std::vector<double>{});
  def_field(cpose, "base", &ChainPose::base, "Position and heading of the base.");
  def_field(cpose, "joints", &ChainPose::joints, "Radians, one per link.");

  m.def(
      "chain_link_ends",
      [](const std::vector<ChainLink>& links, const ChainPose& pose) {
        const auto ends = chain_link_ends(links, pose);
        py::array_t<double> a({static_cast<py::ssize_t>(ends.size()), py::ssize_t{2}, py::ssize_t{2}});
        double* d = a.mutable_data();
        for (std::size_t i = 0; i < ends.size(); ++i) {
          d[4 * i] = ends[i].first.x();
          d[4 * i + 1] = ends[i].first.y();
          d[4 * i + 2] = ends[i].second.x();
          d[4 * i + 3] = ends[i].second.y();
        }
        return a;
      },
      "links"_a, "pose"_a, "Both ends of each link at pose, an N x 2 x 2 float array, base first.");

  py::class_<CollisionRobot> robot(m, "CollisionRobot",
                                   "A planar robot prepared for collision checks: rigid (convex pieces) or a chain. "
                                   "Immutable, cheap to copy.");
  robot.def_static("chain", &CollisionRobot::chain, "links"_a, "A planar chain; InvalidArgument for no or bad links.")
      .def_static("rigid", &CollisionRobot::rigid, "robot"_a, "The robot of a scene; InvalidArgument for a point robot.")
      .def_static("box", &CollisionRobot::box, "width"_a, "height"_a, "A W x H box centred on its reference point.")
      .def("is_chain", &CollisionRobot::is_chain, "True for a chain.")
      .def("links", &CollisionRobot::links, "The chain's links (empty for a rigid robot).")
      .def("name", &CollisionRobot::name, "The robot's name ('rect' for a box).")
      .def("pieces", &CollisionRobot::pieces, "Number of convex pieces.")
      .def("radius", &CollisionRobot::radius, "Largest distance of a robot point from its reference point.")
      .def("__repr__", [](const CollisionRobot& r) { return "CollisionRobot('" + r.name() + "')"; });

  py::class_<CollisionHit> hit(m, "CollisionHit", "What a query hit: nothing, an obstacle, or the walls. True when colliding.");
  def_value(hit, "colliding", &CollisionHit::colliding, "The robot overlaps or touches something.");
  def_value(hit, "obstacle", &CollisionHit::obstacle, "Index in Scene.obstacles when an obstacle was hit, else None.");
  def_value(hit, "what", &CollisionHit::what, "The obstacle's name, 'bounds', 'enclosure'; empty when free.");
  hit.def("__bool__", [](const CollisionHit& h) { return h.colliding; })
      .def("__repr__", [](const CollisionHit& h) { return h.colliding ? "CollisionHit('" + h.what + "')" : std::string("CollisionHit(free)"); });

  py::class_<Clearance> clearance(m, "Clearance", "The distance from a robot to the nearest thing it could hit.");
  def_value(clearance, "distance", &Clearance::distance, "0 when touching or colliding (world units).");
  def_value(clearance, "obstacle", &Clearance::obstacle, "Index of the nearest obstacle, if an obstacle.");
  def_value(clearance, "what", &Clearance::what, "Its name, 'bounds' or 'enclosure'.");
  clearance.def("__repr__", [](const Clearance& c) {
    std::ostringstream s;
    s.precision(17);
    s << "Clearance(" << c.distance << (c.what.empty() ? "" : ", '" + c.what + "'") << ")";
    return s.str();
  });

  bind_enum<MotionCheck>(m, "MotionCheck",
                         "How a straight motion is checked: discrete (states a resolution apart, as OMPL's) or "
                         "certified (steps bounded by the clearance: nothing is missed).",
                         {{"discrete", MotionCheck::discrete, "states a resolution apart: thin obstacles can be stepped over"}, {"certified", MotionCheck::certified, "steps bounded by the clearance: no collision is missed"}});
  py::class_<MotionResult> motion(m, "MotionResult", "The verdict on a motion.");
  def_value(motion, "valid", &MotionResult::valid, "No state of the motion collides.");
  def_value(motion, "checks", &MotionResult::checks, "Collision and clearance queries made.");
  def_value(motion, "last_valid", &MotionResult::last_valid, "Fraction checked free before the first bad state (1 when valid).");
  def_value(motion, "hit", &MotionResult::hit, "What that state hits.");
  motion.def("__bool__", [](const MotionResult& r) { return r.valid; })
      .def("__repr__", [](const MotionResult& r) {
        std::ostringstream s;
        s.precision(17);
        s << "MotionResult(" << (r.valid ? "valid" : "invalid, hits '" + r.hit.what + "'") << ", last_valid=" << r.last_valid
          << ", checks=" << r.checks << ")";
        return s.str();
      });

  using Poses = py::array_t<double, py::array::c_style | py::array::forcecast>;
  py::class_<CollisionWorld> world(m, "CollisionWorld",
                                   "A scene as FCL collision geometry, built once. Queries may run on several threads "
                                   "at once; poses are (x, y, yaw) with yaw in radians.");
  world
      .def(py::init([](const Scene& scene) {
             py::gil_scoped_release unlocked;
             return std::make_unique<CollisionWorld>(scene);
           }),
           "scene"_a, "The world of the scene's obstacles, bounds and enclosures (not its robot).")
      .def("collides", py::overload_cast<const CollisionRobot&, const Pose2&>(&CollisionWorld::collides, py::const_),
           "robot"_a, "pose"_a, release(),
           "Whether robot at pose overlaps or touches an obstacle or a wall (beyond the bounds: the bounds), and what.")
      .def("collides", py::overload_cast<const CollisionRobot&, const ChainPose&>(&CollisionWorld::collides, py::const_),
           "robot"_a, "pose"_a, release(), "Whether a chain at pose hits an obstacle, a wall or itself.")
      .def(
          "collides",
          [](const CollisionWorld& w, const CollisionRobot& r, const Poses& poses) -> py::object {
            if (poses.ndim() == 1 && poses.shape(0) == 3) {  // one pose given as an array
              const double* d = poses.data();
              const Pose2 pose{{d[0], d[1]}, d[2]};
              CollisionHit h;
              {
                py::gil_scoped_release unlocked;
                h = w.collides(r, pose);
              }
              return py::cast(h);
            }
            const std::vector<Pose2> all = poses_of(poses);
            std::vector<bool> hits;
            {
              py::gil_scoped_release unlocked;
              hits = w.collides(r, all);
            }
            py::array_t<bool> out(static_cast<py::ssize_t>(hits.size()));
            bool* d = out.mutable_data();
            for (std::size_t i = 0; i < hits.size(); ++i) d[i] = hits[i];
            return std::move(out);
          },
          "robot"_a, "poses"_a,
          "The batch form: an N x 3 float array of (x, y, yaw) poses gives an N bool array (True = colliding), "
          "checked with the GIL released.")
      .def("collides", py::overload_cast<const Point2&>(&CollisionWorld::collides, py::const_), "p"_a, release(),
           "Whether the point p lies in (or on) an obstacle or beyond (or on) a wall: a point robot.")
      .def("clearance", py::overload_cast<const CollisionRobot&, const Pose2&>(&CollisionWorld::clearance, py::const_),
           "robot"_a, "pose"_a, release(), "Distance from robot at pose to the nearest obstacle or wall; 0 when colliding.")
      .def("clearance", py::overload_cast<const CollisionRobot&, const ChainPose&>(&CollisionWorld::clearance, py::const_),
           "robot"_a, "pose"_a, release(), "Distance from a chain to the nearest obstacle or wall (not to itself).")
      .def("clearance", py::overload_cast<const Point2&>(&CollisionWorld::clearance, py::const_), "p"_a, release(),
           "Distance from the point p to the nearest obstacle or wall; 0 when it collides.")
      .def("motion_valid",
           py::overload_cast<const CollisionRobot&, const Pose2&, const Pose2&, MotionCheck, double>(&CollisionWorld::motion_valid, py::const_),
           "robot"_a, "a"_a, "b"_a, "mode"_a = MotionCheck::certified, "resolution"_a = 0.01, release(),
           "Whether the straight motion from a to b is free (heading the shorter way). resolution: the discrete step "
           "in |dp| + 0.5 |dtheta|.")
      .def("motion_valid",
           py::overload_cast<const CollisionRobot&, const ChainPose&, const ChainPose&, MotionCheck, double>(&CollisionWorld::motion_valid, py::const_),
           "robot"_a, "a"_a, "b"_a, "mode"_a = MotionCheck::certified, "resolution"_a = 0.01, release(),
           "The same for a chain (every joint the shorter way round).")
      .def("motion_valid", py::overload_cast<const Point2&, const Point2&, MotionCheck, double>(&CollisionWorld::motion_valid, py::const_),
           "a"_a, "b"_a, "mode"_a = MotionCheck::certified, "resolution"_a = 0.01, release(),
           "Whether the segment from a to b is free for a point robot.")
      .def("objects", &CollisionWorld::objects, "Number of FCL objects in the world.");
}

}  // namespace

void bind_engines(py::module_& m) {
  bind_minkowski(m);
  bind_overlap(m);
  bind_paths(m);
  bind_grid(m);
  bind_bug(m);
  bind_collision(m);
}

}  // namespace cspace::python
