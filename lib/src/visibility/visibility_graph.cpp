// SPDX-License-Identifier: MIT
// VisibilityGraph: the free region's boundary as exact nodes and edges, graph construction by
// the naive test or the rotational sweep, and shortest paths with Boost.Graph.
#include <cspace/error.hpp>
#include <cspace/minkowski.hpp>
#include <cspace/visibility_graph.hpp>

#include "detail/cobstacle.hpp"
#include "detail/rational.hpp"
#include "detail/region_impl.hpp"
#include "detail/scene_checks.hpp"
#include "detail/text.hpp"
#include "visibility/geometry.hpp"
#include "visibility/query_region.hpp"
#include "visibility/search_graph.hpp"

#include <boost/graph/astar_search.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <algorithm>
#include <atomic>
#include <exception>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <system_error>
#include <thread>

namespace cspace {

using detail::CPoint;
using detail::CPolygon;
namespace vis = detail::vis;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

using Graph = vis::SearchGraph;

Point2 approx(const vis::Node& n) { return {n.x, n.y}; }

struct Found {};

// Stops the search when the goal is settled, and counts settled vertices (for Dijkstra's and
// A*'s visitor interfaces alike).
template <class Base>
struct StopAtGoal : Base {
  std::size_t goal;
  std::size_t* settled;
  void examine_vertex(std::size_t v, const Graph&) const {
    ++*settled;
    if (v == goal) throw Found{};
  }
};

using detail::exact_distance;

// A*'s heuristic: the straight-line distance to the goal, from exact differences like the
// edge weights (doubles far from the origin could overestimate it and lose optimality).
class EuclideanToGoal : public boost::astar_heuristic<Graph, double> {
 public:
  EuclideanToGoal(const std::vector<const vis::Node*>& nodes, const vis::Node& start, const vis::Node& goal)
      : nodes_(nodes), start_(start), goal_(goal) {}
  double operator()(std::size_t v) const {
    const vis::Node& at = v < nodes_.size() ? *nodes_[v] : (v == nodes_.size() ? start_ : goal_);
    return exact_distance(at, goal_);
  }

 private:
  const std::vector<const vis::Node*>& nodes_;
  const vis::Node& start_;
  const vis::Node& goal_;
};

}  // namespace

struct VisibilityGraph::Impl {
  std::unique_ptr<detail::QueryRegion> region;  // the free region, its boundary, query placement
  VisibilityMethod method = VisibilityMethod::sweep;
  Pinches pinches = Pinches::open;
  unsigned threads = 0;
  std::vector<int> graph_node;    // graph vertex -> node
  // Closed pinches: a pinch is one graph vertex per free sector (consecutive ids), each with
  // the edges leaving it through its sector; graph vertex -> its sector (Geometry::sector_of),
  // -1 for a vertex that is not split.
  std::vector<int> graph_sector;
  std::vector<Point2> vertex_points;  // graph vertex positions
  std::vector<const vis::Node*> vertex_nodes;  // the node of each graph vertex
  vis::ArcRows rows;              // the edges both ways, with their lengths
  // The sorted edge list of the public API, made from the rows on first use (a graph of
  // millions of edges need not hold it twice).
  mutable std::vector<std::pair<std::size_t, std::size_t>> edges;
  mutable std::once_flag edges_made;
  double build_seconds = 0.0, visibility_seconds = 0.0;

  const std::vector<vis::Node>& nodes() const { return region->outline().nodes(); }
  const std::vector<vis::Edge>& boundary() const { return region->outline().edges(); }
  void find_edges();
  void split_pinches(const vis::Geometry& g);
};

void VisibilityGraph::Impl::find_edges() {
  const auto t0 = Clock::now();
  const std::vector<vis::Node> none;
  const std::vector<vis::Node>& nodes = this->nodes();
  const vis::Geometry g(nodes, boundary(), none, pinches == Pinches::closed);
  const int n = g.size();
  const bool reduced = method == VisibilityMethod::reduced;
  for (int v = 0; v < n; ++v) {
    if (!reduced || g.is_convex_corner(v)) {
      graph_node.push_back(v);
    }
  }
  auto keep = [&](int u, int v) { return !reduced || (g.tangent_at(u, v) && g.tangent_at(v, u)); };
  // Sources are independent and the geometry is read-only: share them out over the cores.
  // (Small graphs are not worth a thread.) Each sweep writes its source's whole row of the
  // graph, neighbours in increasing order with their lengths, so the rows need no transposing
  // afterwards (the naive oracle tests each pair once and mirrors).
  const std::size_t count = graph_node.size();
  unsigned workers = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  if (count < 256) workers = 1;
  rows.targets.assign(count, {});
  rows.weights.assign(count, {});
  std::atomic<std::size_t> next{0};
  // The first exception a worker meets stops every worker and reaches the caller (a thread
  // that lets one escape would terminate the process).
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    try {
      std::vector<char> visible(static_cast<std::size_t>(n));
      // Sources are taken from a shared counter, so a slower core simply does fewer.
      for (std::size_t k; (k = next.fetch_add(1)) < count;) {
        const int u = graph_node[k];
        std::vector<std::uint32_t>& out = rows.targets[k];
        if (method == VisibilityMethod::naive) {
          for (std::size_t j = k + 1; j < count; ++j) {
            if (visible_naive(g, u, graph_node[j])) out.push_back(static_cast<std::uint32_t>(j));
          }
          continue;
        }
        vis::sweep_visibility(g, u, vis::edges_through(g, u), visible, reduced);
        for (std::size_t j = 0; j < count; ++j) {
          const int v = graph_node[j];
          if (j != k && visible[static_cast<std::size_t>(v)] && keep(u, v)) out.push_back(static_cast<std::uint32_t>(j));
        }
        std::vector<double>& lengths = rows.weights[k];
        lengths.reserve(out.size());
        for (std::uint32_t j : out) lengths.push_back(exact_distance(nodes[static_cast<std::size_t>(u)], nodes[static_cast<std::size_t>(graph_node[j])]));
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next.store(count);  // the others stop after their current source
    }
  };
  std::vector<std::thread> pool;
  try {
    for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
  } catch (const std::system_error&) {
    // No more threads to be had: the ones started (and this one) share the work.
  }
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (method == VisibilityMethod::naive) {
    std::vector<std::vector<std::uint32_t>> lower(count);
    for (std::size_t k = 0; k < count; ++k) {
      for (std::uint32_t j : rows.targets[k]) lower[j].push_back(static_cast<std::uint32_t>(k));
    }
    for (std::size_t k = 0; k < count; ++k) {
      std::vector<std::uint32_t>& row = rows.targets[k];
      row.insert(row.begin(), lower[k].begin(), lower[k].end());  // lower ones come in order
      for (std::uint32_t j : row) rows.weights[k].push_back(exact_distance(nodes[static_cast<std::size_t>(graph_node[k])], nodes[static_cast<std::size_t>(graph_node[j])]));
    }
  }
  graph_sector.assign(graph_node.size(), -1);
  if (pinches == Pinches::closed) split_pinches(g);
  for (const auto& row : rows.targets) rows.arc_count += row.size();
  visibility_seconds = seconds_since(t0);
}

void VisibilityGraph::Impl::split_pinches(const vis::Geometry& g) {
  const std::size_t count = graph_node.size();
  std::vector<std::size_t> first(count + 1, 0);  // new id of each vertex's first copy
  for (std::size_t k = 0; k < count; ++k) {
    const std::ptrdiff_t wedges = g.wedges_end(graph_node[k]) - g.wedges_begin(graph_node[k]);
    first[k + 1] = first[k] + static_cast<std::size_t>(wedges >= 2 ? wedges : 1);
  }
  if (first[count] == count) return;  // no pinch
  auto copies = [&](std::size_t k) { return first[k + 1] - first[k]; };
  auto vertex_of = [&](std::size_t k, std::size_t towards) {
    return first[k] + (copies(k) > 1 ? static_cast<std::size_t>(g.sector_of(graph_node[k], graph_node[towards])) : 0);
  };
  std::vector<std::vector<std::pair<std::uint32_t, double>>> split(first[count]);
  for (std::size_t k = 0; k < count; ++k) {
    for (std::size_t i = 0; i < rows.targets[k].size(); ++i) {
      const std::size_t j = rows.targets[k][i];
      split[vertex_of(k, j)].emplace_back(static_cast<std::uint32_t>(vertex_of(j, k)), rows.weights[k][i]);
    }
  }
  vis::ArcRows out;
  out.targets.resize(split.size());
  out.weights.resize(split.size());
  for (std::size_t v = 0; v < split.size(); ++v) {
    std::sort(split[v].begin(), split[v].end());
    for (const auto& [t, w] : split[v]) {
      out.targets[v].push_back(t);
      out.weights[v].push_back(w);
    }
  }
  rows = std::move(out);
  std::vector<int> nodes_of, sectors;
  for (std::size_t k = 0; k < count; ++k) {
    for (std::size_t c = 0; c < copies(k); ++c) {
      nodes_of.push_back(graph_node[k]);
      sectors.push_back(copies(k) > 1 ? static_cast<int>(c) : -1);
    }
  }
  graph_node = std::move(nodes_of);
  graph_sector = std::move(sectors);
}

VisibilityGraph::VisibilityGraph(const Scene& scene_in, const VisibilityOptions& options)
    : impl_(std::make_unique<Impl>()) {
  const auto t0 = Clock::now();
  Impl& m = *impl_;
  m.method = options.method;
  m.pinches = options.pinches;
  m.region = std::make_unique<detail::QueryRegion>(scene_in, options.robot, options.theta_degrees);
  m.threads = options.threads;
  if (m.nodes().size() >= std::numeric_limits<std::uint32_t>::max()) throw InvalidArgument("too many vertices for a visibility graph");
  m.find_edges();
  for (int v : m.graph_node) {
    m.vertex_nodes.push_back(&m.nodes()[static_cast<std::size_t>(v)]);
    m.vertex_points.push_back(approx(*m.vertex_nodes.back()));
  }
  m.build_seconds = seconds_since(t0);
}

VisibilityGraph::~VisibilityGraph() = default;
VisibilityGraph::VisibilityGraph(VisibilityGraph&&) noexcept = default;
VisibilityGraph& VisibilityGraph::operator=(VisibilityGraph&&) noexcept = default;

std::size_t VisibilityGraph::vertex_count() const { return impl_->graph_node.size(); }
std::size_t VisibilityGraph::edge_count() const { return impl_->rows.arc_count / 2; }
const std::vector<Point2>& VisibilityGraph::vertices() const { return impl_->vertex_points; }
const std::vector<std::pair<std::size_t, std::size_t>>& VisibilityGraph::edges() const {
  const Impl& m = *impl_;
  std::call_once(m.edges_made, [&] {
    m.edges.reserve(m.rows.arc_count / 2);
    for (std::size_t k = 0; k < m.rows.targets.size(); ++k) {
      for (std::uint32_t j : m.rows.targets[k]) {
        if (j > k) m.edges.emplace_back(k, j);
      }
    }
  });
  return m.edges;
}
const Region& VisibilityGraph::free_region() const { return impl_->region->free(); }
double VisibilityGraph::build_seconds() const { return impl_->build_seconds; }
double VisibilityGraph::visibility_seconds() const { return impl_->visibility_seconds; }

ShortestPath VisibilityGraph::shortest_path(const ExactPoint2& start, const ExactPoint2& goal,
                                            SearchAlgorithm search) const {
  const Impl& m = *impl_;
  ShortestPath result;
  const auto t0 = Clock::now();
  detail::QueryRegion::Placed placed_start = m.region->locate(start, true), placed_goal = m.region->locate(goal, false);
  for (detail::QueryRegion::Placed* p : {&placed_start, &placed_goal}) {
    if (p->status == PathStatus::found) continue;
    result.status = p->status;
    result.reason = p->reason;
    result.obstacle = p->obstacle;
    return result;
  }
  std::vector<vis::Node> extra{std::move(placed_start.node), std::move(placed_goal.node)};
  const std::size_t n = m.graph_node.size();
  const int s_node = static_cast<int>(m.nodes().size());
  const int g_node = s_node + 1;
  if (start == goal) {
    result.status = PathStatus::found;
    result.points = {start.approx(), goal.approx()};
    return result;
  }

  // The query's own arcs: from the start to what it sees, and into the goal from what sees it.
  std::vector<vis::Arc> from_start;
  std::vector<double> to_goal(n, std::numeric_limits<double>::infinity());
  {
    const vis::Geometry g(m.nodes(), m.boundary(), extra, m.pinches == Pinches::closed);
    std::vector<char> visible(static_cast<std::size_t>(g.size()));
    const bool reduced = m.method == VisibilityMethod::reduced;
    for (const int from : {s_node, g_node}) {
      if (m.method == VisibilityMethod::naive) {
        // The oracle joins its queries by the naive test too, so nothing of the sweep is in it.
        for (int v = 0; v < g.size(); ++v) visible[static_cast<std::size_t>(v)] = v != from && visible_naive(g, from, v);
      } else {
        vis::sweep_visibility(g, from, vis::edges_through(g, from), visible);
      }
      for (std::size_t k = 0; k < n; ++k) {
        const int v = m.graph_node[k];
        if (!visible[static_cast<std::size_t>(v)] || (reduced && !g.tangent_at(v, from))) continue;
        if (m.graph_sector[k] >= 0 && g.sector_of(v, from) != m.graph_sector[k]) continue;  // another sector's copy
        const double w = exact_distance(g.node(from), g.node(v));
        if (from == s_node) from_start.push_back({static_cast<std::uint32_t>(k), w});
        else to_goal[k] = w;
        ++result.query_edges;
      }
      if (from == s_node && visible[static_cast<std::size_t>(g_node)]) {
        from_start.push_back({static_cast<std::uint32_t>(n + 1), exact_distance(g.node(s_node), g.node(g_node))});
        ++result.query_edges;
      }
    }
  }
  result.connect_seconds = seconds_since(t0);

  const auto t1 = Clock::now();
  const Graph graph(m.rows, std::move(from_start), std::move(to_goal));
  const std::size_t s = graph.start(), t = graph.goal();
  const std::size_t total = n + 2;
  std::vector<std::size_t> predecessor(total);
  std::vector<double> distance(total, std::numeric_limits<double>::infinity());
  const boost::typed_identity_property_map<std::size_t> index;
  const auto pred_map = boost::make_iterator_property_map(predecessor.begin(), index);
  const auto dist_map = boost::make_iterator_property_map(distance.begin(), index);
  bool reached = false;
  try {
    if (search == SearchAlgorithm::dijkstra) {
      StopAtGoal<boost::default_dijkstra_visitor> visitor;
      visitor.goal = t;
      visitor.settled = &result.settled;
      boost::dijkstra_shortest_paths(graph, s,
                                     boost::predecessor_map(pred_map).distance_map(dist_map).weight_map(vis::ArcWeight())
                                         .vertex_index_map(index).visitor(visitor));
    } else {
      StopAtGoal<boost::default_astar_visitor> visitor;
      visitor.goal = t;
      visitor.settled = &result.settled;
      std::vector<double> cost(total, std::numeric_limits<double>::infinity());
      boost::astar_search(graph, s, EuclideanToGoal(m.vertex_nodes, extra[0], extra[1]),
                          boost::predecessor_map(pred_map).distance_map(dist_map).weight_map(vis::ArcWeight())
                              .vertex_index_map(index).visitor(visitor)
                              .rank_map(boost::make_iterator_property_map(cost.begin(), index)));
    }
  } catch (const Found&) {
    reached = true;
  }
  result.search_seconds = seconds_since(t1);
  if (!reached) {
    result.status = PathStatus::no_path;
    result.reason = "start and goal are in different components of the free region";
    return result;
  }
  result.status = PathStatus::found;
  // The reported length is the nearest double of the exact sum (the search's sum of rounded
  // edge lengths can be off in the last places).
  auto node_of = [&](std::size_t v) -> const vis::Node& {
    return v < n ? *m.vertex_nodes[v] : extra[v - n];
  };
  std::vector<const detail::ExactNode*> path;
  for (std::size_t v = t;; v = predecessor[v]) {
    // A start or goal at a vertex reaches it by an edge of length zero: list the point once.
    const vis::Node& here = node_of(v);
    if (path.empty() || !detail::same_point(here, *path.back())) {
      path.push_back(&here);
      result.points.push_back(approx(here));
    }
    if (v == s) break;
  }
  std::reverse(path.begin(), path.end());
  std::reverse(result.points.begin(), result.points.end());
  result.length = detail::exact_length(path);
  return result;
}

}  // namespace cspace
