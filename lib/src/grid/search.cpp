// SPDX-License-Identifier: MIT
// Grid A* with preallocated arrays on a padded grid, the reverse-Dijkstra cost-to-go, and the
// heuristic audit.
#include <cspace/error.hpp>
#include <cspace/grid.hpp>

#include "detail/rational.hpp"
#include "grid/heuristic_node.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

namespace cspace {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The grid with a one-cell blocked border, so neighbours never need bounds checks.
struct Padded {
  int width = 0, height = 0;  // padded sizes
  std::vector<std::uint8_t> free;
  struct Move {
    int offset, dx, dy;
    double cost;
    int side_a, side_b;  // offsets of the two side cells of a diagonal (0 for straight moves)
  };
  std::vector<Move> moves;
  bool corner_cutting = false;

  Padded(const GridMap& map, const GridMoves& m) : width(map.width() + 2), height(map.height() + 2) {
    if (m.connectivity != 4 && m.connectivity != 8) throw InvalidArgument("connectivity must be 4 or 8");
    free.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
    for (int y = 0; y < map.height(); ++y) {
      for (int x = 0; x < map.width(); ++x) free[index(x, y)] = map.free(x, y) ? 1 : 0;
    }
    corner_cutting = m.corner_cutting;
    const int straight[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& d : straight) moves.push_back({d[1] * width + d[0], d[0], d[1], 1.0, 0, 0});
    if (m.connectivity == 8) {
      const int diagonal[4][2] = {{1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
      for (const auto& d : diagonal) {
        moves.push_back({d[1] * width + d[0], d[0], d[1], m.octile ? kSqrt2 : 1.0, d[0], d[1] * width});
      }
    }
  }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y + 1) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x + 1);
  }
  bool allowed(std::size_t n, const Move& m) const {
    const std::size_t to = n + static_cast<std::size_t>(static_cast<std::ptrdiff_t>(m.offset));
    if (!free[to]) return false;
    if (m.side_a == 0 || corner_cutting) return true;
    return free[n + static_cast<std::size_t>(static_cast<std::ptrdiff_t>(m.side_a))] &&
           free[n + static_cast<std::size_t>(static_cast<std::ptrdiff_t>(m.side_b))];
  }
};

void check_cell(const GridMap& map, const Cell& c, const char* what) {
  if (c.x < 0 || c.y < 0 || c.x >= map.width() || c.y >= map.height()) {
    throw InvalidArgument(std::string(what) + " (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
                          ") is outside the " + std::to_string(map.width()) + " x " + std::to_string(map.height()) +
                          " grid");
  }
  if (!map.free(c.x, c.y)) {
    throw InvalidArgument(std::string(what) + " (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ") is blocked");
  }
}

}  // namespace

struct GridSearch::Impl {
  int width, height;  // of the map (the engine keeps its own padded copy of the cells)
  Padded grid;
  // Per padded cell; valid only where stamp == generation.
  std::vector<double> g, f;
  std::vector<std::int32_t> parent, heap_pos;
  std::vector<std::uint32_t> stamp;
  std::vector<std::uint8_t> closed;
  std::vector<std::int32_t> heap;  // binary heap of cells, (f, -g) ascending
  std::uint32_t generation = 0;
  bool octile;

  Impl(const GridMap& m, const GridMoves& moves)
      : width(m.width()), height(m.height()), grid(m, moves), octile(moves.octile) {
    const std::size_t n = grid.free.size();
    g.resize(n);
    f.resize(n);
    parent.resize(n);
    heap_pos.resize(n);
    stamp.assign(n, 0);
    closed.resize(n);
    heap.reserve(n);
  }

  bool before(std::int32_t a, std::int32_t b) const {
    const std::size_t ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
    return f[ia] < f[ib] || (f[ia] == f[ib] && g[ia] > g[ib]);  // ties: larger g first
  }
  void sift_up(std::size_t i) {
    const std::int32_t v = heap[i];
    while (i > 0) {
      const std::size_t parent_index = (i - 1) / 2;
      if (!before(v, heap[parent_index])) break;
      heap[i] = heap[parent_index];
      heap_pos[static_cast<std::size_t>(heap[i])] = static_cast<std::int32_t>(i);
      i = parent_index;
    }
    heap[i] = v;
    heap_pos[static_cast<std::size_t>(v)] = static_cast<std::int32_t>(i);
  }
  void sift_down(std::size_t i) {
    const std::int32_t v = heap[i];
    const std::size_t size = heap.size();
    while (true) {
      std::size_t child = 2 * i + 1;
      if (child >= size) break;
      if (child + 1 < size && before(heap[child + 1], heap[child])) ++child;
      if (!before(heap[child], v)) break;
      heap[i] = heap[child];
      heap_pos[static_cast<std::size_t>(heap[i])] = static_cast<std::int32_t>(i);
      i = child;
    }
    heap[i] = v;
    heap_pos[static_cast<std::size_t>(v)] = static_cast<std::int32_t>(i);
  }
  std::int32_t pop() {
    const std::int32_t top = heap.front();
    heap.front() = heap.back();
    heap.pop_back();
    if (!heap.empty()) sift_down(0);
    heap_pos[static_cast<std::size_t>(top)] = -1;
    return top;
  }
};

GridSearch::GridSearch(const GridMap& map, const GridMoves& moves) : impl_(std::make_unique<Impl>(map, moves)) {}
GridSearch::~GridSearch() = default;
GridSearch::GridSearch(GridSearch&&) noexcept = default;
GridSearch& GridSearch::operator=(GridSearch&&) noexcept = default;

GridPath GridSearch::search(const Cell& start, const Cell& goal, const Heuristic& heuristic, double weight) {
  Impl& m = *impl_;
  if (!(weight >= 1.0) || !std::isfinite(weight)) throw InvalidArgument("the weight must be a finite number >= 1");
  // A start or goal off the grid or on a blocked cell is an outcome, with the reason.
  for (const auto& [c, is_start] : {std::pair{start, true}, std::pair{goal, false}}) {
    const char* what = is_start ? "start" : "goal";
    const std::string where = std::string(what) + " (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
    GridPath refused;
    if (c.x < 0 || c.y < 0 || c.x >= m.width || c.y >= m.height) {
      refused.status = is_start ? PathStatus::start_outside : PathStatus::goal_outside;
      refused.reason = where + " is outside the " + std::to_string(m.width) + " x " + std::to_string(m.height) + " grid";
      return refused;
    }
    if (!m.grid.free[m.grid.index(c.x, c.y)]) {
      refused.status = is_start ? PathStatus::start_blocked : PathStatus::goal_blocked;
      refused.reason = where + " is blocked";
      return refused;
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (++m.generation == 0) {  // the stamp wrapped: clear it once every 2^32 searches
    std::fill(m.stamp.begin(), m.stamp.end(), 0);
    m.generation = 1;
  }
  const std::uint32_t gen = m.generation;
  const Padded& grid = m.grid;
  const int width = grid.width;
  const std::size_t s = grid.index(start.x, start.y), t = grid.index(goal.x, goal.y);
  const int gx = goal.x + 1, gy = goal.y + 1;
  const Heuristic::Node& root = heuristic.node();
  using Kind = Heuristic::Node::Kind;
  // The common heuristics inline; composed ones through the expression.
  auto h = [&](std::size_t n) -> double {
    const int x = static_cast<int>(n % static_cast<std::size_t>(width)), y = static_cast<int>(n / static_cast<std::size_t>(width));
    const int dx = x > gx ? x - gx : gx - x, dy = y > gy ? y - gy : gy - y;
    switch (root.kind) {
      case Kind::zero: return 0.0;
      case Kind::octile: return dx > dy ? dx + 0.41421356237309504880 * dy : dy + 0.41421356237309504880 * dx;
      case Kind::manhattan: return dx + dy;
      case Kind::chebyshev: return dx > dy ? dx : dy;
      default: return root.evaluate(dx, dy);
    }
  };
  m.heap.clear();
  m.stamp[s] = gen;
  m.g[s] = 0.0;
  m.f[s] = weight * h(s);
  m.parent[s] = -1;
  m.closed[s] = 0;
  m.heap.push_back(static_cast<std::int32_t>(s));
  m.heap_pos[s] = 0;

  GridPath result;
  bool found = false;
  while (!m.heap.empty()) {
    const std::size_t n = static_cast<std::size_t>(m.pop());
    m.closed[n] = 1;
    ++result.expansions;
    if (n == t) {
      found = true;
      break;
    }
    const double gn = m.g[n];
    for (const Padded::Move& move : grid.moves) {
      if (!grid.allowed(n, move)) continue;
      const std::size_t to = n + static_cast<std::size_t>(static_cast<std::ptrdiff_t>(move.offset));
      const double g2 = gn + move.cost;
      if (m.stamp[to] != gen) {
        m.stamp[to] = gen;
        m.g[to] = g2;
        m.f[to] = g2 + weight * h(to);
        m.parent[to] = static_cast<std::int32_t>(n);
        m.closed[to] = 0;
        m.heap.push_back(static_cast<std::int32_t>(to));
        m.sift_up(m.heap.size() - 1);
      } else if (g2 < m.g[to] - 1e-12) {
        // A better way in: update an open cell, reopen a closed one (inconsistent heuristics).
        const double hv = m.f[to] - m.g[to];
        m.g[to] = g2;
        m.f[to] = g2 + hv;
        m.parent[to] = static_cast<std::int32_t>(n);
        if (m.closed[to]) {
          m.closed[to] = 0;
          m.heap.push_back(static_cast<std::int32_t>(to));
          m.sift_up(m.heap.size() - 1);
        } else {
          m.sift_up(static_cast<std::size_t>(m.heap_pos[to]));
        }
      }
    }
  }
  if (!found) result.reason = "the goal cannot be reached from the start";
  if (found) {
    result.status = PathStatus::found;
    result.cost = m.g[t];
    for (std::int32_t v = static_cast<std::int32_t>(t); v >= 0; v = m.parent[static_cast<std::size_t>(v)]) {
      result.cells.push_back({v % width - 1, v / width - 1});
    }
    std::reverse(result.cells.begin(), result.cells.end());
    // The cost as the double nearest a + b·√2 (a straight moves, b diagonal ones under octile
    // costs), not the search's running sum of rounded √2s.
    if (impl_->octile) {
      long straight = 0, diagonal = 0;
      for (std::size_t i = 1; i < result.cells.size(); ++i) {
        const bool both = result.cells[i].x != result.cells[i - 1].x && result.cells[i].y != result.cells[i - 1].y;
        (both ? diagonal : straight) += 1;
      }
      result.cost = detail::nearest_root_sum({{mpq_class(straight), 1}, {mpq_class(diagonal), 2}});
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

bool GridSearch::expanded(int x, int y) const {
  if (x < 0 || y < 0 || x >= impl_->width || y >= impl_->height) return false;
  const std::size_t n = impl_->grid.index(x, y);
  return impl_->stamp[n] == impl_->generation && impl_->closed[n];
}

std::size_t GridSearch::memory_bytes() const {
  const Impl& m = *impl_;
  return m.grid.free.capacity() + (m.g.capacity() + m.f.capacity()) * sizeof(double) +
         (m.parent.capacity() + m.heap_pos.capacity() + m.heap.capacity()) * sizeof(std::int32_t) +
         m.stamp.capacity() * sizeof(std::uint32_t) + m.closed.capacity();
}

namespace {

// Reverse Dijkstra from the goal over the padded grid; with `counts`, also the number of moves
// and of diagonal moves of each cell's best path (for its exact cost a + b·√2).
std::vector<double> reverse_dijkstra(const Padded& grid, const Cell& goal,
                                     std::vector<std::pair<std::int32_t, std::int32_t>>* counts) {
  std::vector<double> dist(grid.free.size(), kInf);
  if (counts) counts->assign(grid.free.size(), {0, 0});
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const std::size_t t = grid.index(goal.x, goal.y);
  dist[t] = 0;
  open.push({0.0, t});
  // Moves are symmetric (a diagonal needs the same two side cells both ways), so distances from
  // the goal are costs to the goal.
  while (!open.empty()) {
    const auto [d, n] = open.top();
    open.pop();
    if (d > dist[n]) continue;
    for (const Padded::Move& move : grid.moves) {
      if (!grid.allowed(n, move)) continue;
      const std::size_t to = n + static_cast<std::size_t>(static_cast<std::ptrdiff_t>(move.offset));
      if (d + move.cost < dist[to]) {
        dist[to] = d + move.cost;
        open.push({dist[to], to});
        if (counts) (*counts)[to] = {(*counts)[n].first + 1, (*counts)[n].second + (move.dx != 0 && move.dy != 0)};
      }
    }
  }
  return dist;
}

}  // namespace

std::vector<double> cost_to_go(const GridMap& map, const GridMoves& moves, const Cell& goal) {
  check_cell(map, goal, "goal");
  const Padded grid(map, moves);
  const std::vector<double> dist = reverse_dijkstra(grid, goal, nullptr);
  std::vector<double> out(static_cast<std::size_t>(map.width()) * static_cast<std::size_t>(map.height()));
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) out[static_cast<std::size_t>(y) * map.width() + x] = dist[grid.index(x, y)];
  }
  return out;
}

HeuristicAudit audit(const GridMap& map, const GridMoves& moves, const Cell& goal, const Heuristic& heuristic) {
  constexpr double kTolerance = 1e-9;
  check_cell(map, goal, "goal");
  const Padded grid(map, moves);
  std::vector<std::pair<std::int32_t, std::int32_t>> counts;
  const std::vector<double> padded_hstar = reverse_dijkstra(grid, goal, &counts);
  std::vector<double> hstar(static_cast<std::size_t>(map.width()) * static_cast<std::size_t>(map.height()));
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) hstar[static_cast<std::size_t>(y) * map.width() + x] = padded_hstar[grid.index(x, y)];
  }
  HeuristicAudit a;
  double worst_gap = -kInf, worst_excess = -kInf;
  auto at = [&](int x, int y) { return hstar[static_cast<std::size_t>(y) * map.width() + x]; };
  auto h = [&](int x, int y) { return heuristic(x - goal.x, y - goal.y); };
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const double hs = at(x, y);
      if (!std::isfinite(hs)) continue;
      ++a.reachable;
      const double hv = h(x, y);
      if (hv - hs > kTolerance) {
        a.admissible = false;
        ++a.inadmissible;
      }
      if (hv - hs > worst_gap) {
        worst_gap = hv - hs;
        a.worst_cell = {x, y};
        a.worst_h = hv;
        a.worst_hstar = hs;
      }
      const std::size_t n = grid.index(x, y);
      for (const Padded::Move& move : grid.moves) {
        if (!grid.allowed(n, move)) continue;
        const int x2 = x + move.dx, y2 = y + move.dy;
        const double excess = hv - move.cost - h(x2, y2);
        if (excess > kTolerance) {
          a.consistent = false;
          ++a.inconsistent;
        }
        if (excess > worst_excess) {
          worst_excess = excess;
          a.worst_from = {x, y};
          a.worst_to = {x2, y2};
        }
      }
    }
  }
  a.worst_excess = std::isfinite(worst_excess) ? worst_excess : 0.0;
  // The worst cell's values as the doubles nearest their exact values (h* = a + b·√2 from the
  // moves of its best path under octile costs; the running sums above can be an ulp off).
  if (a.reachable > 0) {
    const auto [steps, diagonal] = counts[grid.index(a.worst_cell.x, a.worst_cell.y)];
    a.worst_hstar = moves.octile ? detail::nearest_root_sum({{mpq_class(steps - diagonal), 1}, {mpq_class(diagonal), 2}})
                                 : static_cast<double>(steps);
    a.worst_h = heuristic.node().nearest(a.worst_cell.x - goal.x, a.worst_cell.y - goal.y);
  }
  return a;
}

}  // namespace cspace
