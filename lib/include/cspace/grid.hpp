// SPDX-License-Identifier: MIT
// Occupancy grids, grid search (A*, Dijkstra, weighted A*) with named heuristics, a heuristic
// audit against the true cost-to-go, and MovingAI scenarios.
#pragma once

#include <cspace/export.hpp>
#include <cspace/scene.hpp>
#include <cspace/status.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cspace {

/// A grid cell: column x (0 at the left) and row y (0 at the top), as in MovingAI maps.
struct Cell {
  int x = 0;  ///< column
  int y = 0;  ///< row, downwards
  friend bool operator==(const Cell& a, const Cell& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }
};

/// A rectangular occupancy grid.
class CSPACE_EXPORT GridMap {
 public:
  /// A width x height grid of free cells; InvalidArgument unless both are positive and the
  /// grid has at most 2^28 cells.
  GridMap(int width, int height);

  /// Parses a MovingAI `.map` (`type octile`, `height H`, `width W`, `map`, then H rows of W
  /// characters: `.` and `G` free, `@`, `O`, `T` blocked). ParseError on anything else.
  static GridMap parse_movingai(std::string_view text, const std::string& path = "<string>");
  /// Parses plain ASCII: rows of equal length, `.` and `G` free, `#`, `@`, `O`, `T` blocked.
  static GridMap parse_ascii(std::string_view text, const std::string& path = "<string>");
  /// Rasterises a scene's bounds at `cell_size` (world units, exact): cell (x, y) covers
  /// [xmin + x s, xmin + (x+1) s] x [ymax - (y+1) s, ymax - y s] (row 0 at the top) and is
  /// blocked when it meets an obstacle's interior (decided exactly); a last column or row may
  /// reach past the bounds, and the part outside counts as free. InvalidArgument without
  /// bounds or for a non-positive cell size or more than 2^28 cells.
  static GridMap rasterize(const Scene& scene, const Decimal& cell_size);
  /// Reads a file: `.map` as MovingAI, anything else as plain ASCII.
  static GridMap read(const std::string& path);

  int width() const noexcept { return width_; }    ///< columns
  int height() const noexcept { return height_; }  ///< rows
  /// True for a cell inside the grid that is free.
  bool free(int x, int y) const noexcept {
    return x >= 0 && y >= 0 && x < width_ && y < height_ && cells_[static_cast<std::size_t>(y) * width_ + x] == 0;
  }
  /// Blocks or frees a cell (InvalidArgument outside the grid).
  void set_blocked(int x, int y, bool blocked);
  /// The grid as plain ASCII (`.` free, `@` blocked), one row a line.
  std::string to_ascii() const;
  /// The grid as a MovingAI `.map`.
  std::string to_movingai() const;

 private:
  int width_, height_;
  std::vector<std::uint8_t> cells_;  // 0 free, 1 blocked, row-major from the top row
};

/// Which moves a grid allows and what they cost.
struct GridMoves {
  int connectivity = 8;         ///< 4 or 8
  bool octile = true;           ///< octile costs (diagonal √2); false: uniform, every move 1
  bool corner_cutting = false;  ///< allow a diagonal past a blocked side cell
};

/// A heuristic as a function of |dx|, |dy| to the goal, by name: `zero`, `manhattan`,
/// `chebyshev`, `octile`, `euclidean`, `H/K` (H divided by a positive number K, e.g.
/// `euclidean/2` or `manhattan/2`, which is (|dx|+|dy|)/2) and `max(H1,H2)`.
class CSPACE_EXPORT Heuristic {
 public:
  /// Parses a name; InvalidArgument naming the problem otherwise.
  static Heuristic parse(std::string_view name);
  /// The value for offsets |dx|, |dy| (cells) to the goal.
  double operator()(int dx, int dy) const;
  /// The canonical name.
  std::string name() const;

  struct Node;  ///< private: the expression
  /// Private: the expression, for cspace's own search loops.
  const Node& node() const { return *node_; }

 private:
  explicit Heuristic(std::shared_ptr<const Node> node) : node_(std::move(node)) {}
  std::shared_ptr<const Node> node_;
};

/// The result of a grid search.
struct GridPath {
  /// found; no_path; start_blocked / goal_blocked (a blocked cell); start_outside /
  /// goal_outside (off the grid).
  PathStatus status = PathStatus::no_path;
  std::string reason;                       ///< why not found, e.g. "start (0, 0) is blocked"
  double cost = 0.0;                        ///< path cost under the cost model
  std::vector<Cell> cells;                  ///< start to goal
  std::size_t expansions = 0;               ///< nodes expanded (closed)
  double seconds = 0.0;                     ///< search time
};

/// A* on a grid with preallocated per-cell arrays: memory proportional to the number of cells,
/// no allocation per expanded node, and repeated searches reuse everything (a generation stamp
/// resets the cells in O(1)). Ties in f are broken towards larger g. Weight 1 is A*, a zero
/// heuristic is Dijkstra, weight w > 1 is weighted A* (cost at most w times optimal for an
/// admissible heuristic). Not thread-safe: one engine per thread.
class CSPACE_EXPORT GridSearch {
 public:
  /// An engine for `map` and `moves`. The engine copies the cells it needs (with a blocked
  /// border), so `map` may be destroyed or changed afterwards.
  GridSearch(const GridMap& map, const GridMoves& moves);
  ~GridSearch();
  GridSearch(GridSearch&&) noexcept;
  GridSearch& operator=(GridSearch&&) noexcept;

  /// Searches from start to goal. A start or goal off the grid or on a blocked cell is a status
  /// (start_outside, start_blocked, ...); InvalidArgument when the weight is below 1 or not
  /// finite.
  GridPath search(const Cell& start, const Cell& goal, const Heuristic& heuristic, double weight = 1.0);
  /// After a search: was the cell expanded by it?
  bool expanded(int x, int y) const;
  /// Bytes held for the per-cell arrays and the open list (constant across searches).
  std::size_t memory_bytes() const;

  struct Impl;  ///< private

 private:
  std::unique_ptr<Impl> impl_;
};

/// What an audit found for one heuristic.
struct HeuristicAudit {
  std::size_t reachable = 0;          ///< cells that can reach the goal
  bool admissible = true;             ///< h <= h* on every reachable cell
  std::size_t inadmissible = 0;       ///< cells where h > h*
  Cell worst_cell;                    ///< the cell with the largest h - h*
  double worst_h = 0, worst_hstar = 0;
  bool consistent = true;             ///< h(n) <= c(n, n') + h(n') on every move between reachable cells
  std::size_t inconsistent = 0;       ///< moves that break it
  Cell worst_from, worst_to;          ///< the move with the largest h(n) - c - h(n')
  double worst_excess = 0;            ///< that largest value (<= 0 when consistent)
};

/// The true cost-to-go h* of every cell (reverse Dijkstra from the goal; moves are symmetric),
/// infinity where the goal cannot be reached. InvalidArgument for a blocked or outside goal.
CSPACE_EXPORT std::vector<double> cost_to_go(const GridMap& map, const GridMoves& moves, const Cell& goal);
/// Audits `heuristic` for `goal` against h* (differences above 1e-9 count as violations).
CSPACE_EXPORT HeuristicAudit audit(const GridMap& map, const GridMoves& moves, const Cell& goal,
                                   const Heuristic& heuristic);

/// One MovingAI scenario line.
struct Scenario {
  int bucket = 0;
  std::string map;       ///< the map name as written
  int width = 0, height = 0;
  Cell start, goal;
  double optimal = 0;    ///< optimal length (octile costs, no corner cutting)
  std::size_t line = 0;  ///< line in the file
};

/// Parses a `.scen` (`version 1`, then `bucket map w h sx sy gx gy optimal` rows).
CSPACE_EXPORT std::vector<Scenario> parse_scenarios(std::string_view text, const std::string& path = "<string>");

/// Checks that every scenario's map size matches `map`; ParseError at the first that does not.
CSPACE_EXPORT void check_scenarios(const std::vector<Scenario>& scenarios, const GridMap& map,
                                   const std::string& scen_path, const std::string& map_path);

/// The grid as an exact polygon map: bounds [0, width] x [0, height] and the blocked cells as
/// axis-aligned rectangle obstacles (each maximal run of blocked cells in a row, merged with
/// identical runs of the rows below it), named O1, O2, ... Row 0 is at the top, as in
/// rasterize(): cell (x, y) is the square [x, x + 1] x [height - y - 1, height - y], so the free
/// cell (x, y) has its centre at (x + 0.5, height - y - 0.5) (cell_centre()). The bounds are walls,
/// as the grid's edge is. Touching rectangles are merged by the engines' exact union.
CSPACE_EXPORT Scene polygon_map(const GridMap& map);

/// The centre of a cell in polygon_map()'s coordinates: (x + 0.5, height - y - 0.5), exact.
CSPACE_EXPORT ExactPoint2 cell_centre(const GridMap& map, const Cell& cell);

}  // namespace cspace
