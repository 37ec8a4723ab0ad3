// SPDX-License-Identifier: MIT
// Private (visibility module): the visibility graph in compressed sparse rows, and the graph a
// query searches, seen by Boost.Graph: the shared rows plus the query's own start and goal arcs.
// Nothing shared is modified by a query, so queries on one graph may run at the same time.
#pragma once

#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/iterator_facade.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace cspace::detail::vis {

/// An arc of the graph: its head and its length.
struct Arc {
  std::uint32_t target;
  double weight;
};

/// Undirected edges stored both ways: row v holds v's neighbours in increasing order and the
/// lengths of those edges (each row written by the sweep from v, so rows need no transposing).
struct ArcRows {
  std::vector<std::vector<std::uint32_t>> targets;
  std::vector<std::vector<double>> weights;
  std::size_t arc_count = 0;
  std::size_t vertices() const { return targets.size(); }
};

/// The graph one query searches: the shared rows (vertices 0..n-1), the start n and the goal
/// n + 1. The start's arcs and the arcs into the goal belong to the query.
class SearchGraph {
 public:
  SearchGraph(const ArcRows& rows, std::vector<Arc> from_start, std::vector<double> to_goal)
      : rows_(&rows), from_start_(std::move(from_start)), to_goal_(std::move(to_goal)) {}

  std::size_t start() const { return rows_->vertices(); }
  std::size_t goal() const { return rows_->vertices() + 1; }

  // Boost.Graph's view (graph_traits reads these).
  using vertex_descriptor = std::size_t;
  struct edge_descriptor {
    std::size_t source, target;
    double weight;
    friend bool operator==(const edge_descriptor& a, const edge_descriptor& b) {
      return a.source == b.source && a.target == b.target && a.weight == b.weight;
    }
    friend bool operator!=(const edge_descriptor& a, const edge_descriptor& b) { return !(a == b); }
  };
  class out_edge_iterator
      : public boost::iterator_facade<out_edge_iterator, edge_descriptor, std::forward_iterator_tag, edge_descriptor> {
   public:
    out_edge_iterator() = default;
    out_edge_iterator(const SearchGraph* g, std::size_t v, std::size_t i) : g_(g), v_(v), i_(i) {}

   private:
    friend class boost::iterator_core_access;
    edge_descriptor dereference() const { return g_->arc(v_, i_); }
    bool equal(const out_edge_iterator& o) const { return i_ == o.i_ && v_ == o.v_; }
    void increment() { ++i_; }
    const SearchGraph* g_ = nullptr;
    std::size_t v_ = 0, i_ = 0;
  };
  using vertex_iterator = boost::counting_iterator<std::size_t>;
  using directed_category = boost::directed_tag;
  using edge_parallel_category = boost::allow_parallel_edge_tag;
  struct traversal_category : boost::incidence_graph_tag, boost::vertex_list_graph_tag {};
  using vertices_size_type = std::size_t;
  using edges_size_type = std::size_t;
  using degree_size_type = std::size_t;
  static vertex_descriptor null_vertex() { return std::numeric_limits<std::size_t>::max(); }

  std::size_t vertex_count() const { return rows_->vertices() + 2; }
  std::size_t degree(std::size_t v) const {
    if (v == start()) return from_start_.size();
    if (v == goal()) return 0;
    return rows_->targets[v].size() + (std::isfinite(to_goal_[v]) ? 1 : 0);
  }
  edge_descriptor arc(std::size_t v, std::size_t i) const {
    if (v == start()) return {v, from_start_[i].target, from_start_[i].weight};
    if (i < rows_->targets[v].size()) return {v, rows_->targets[v][i], rows_->weights[v][i]};
    return {v, goal(), to_goal_[v]};
  }

 private:
  const ArcRows* rows_;
  std::vector<Arc> from_start_;  // including start -> goal when they see each other
  std::vector<double> to_goal_;  // per shared vertex: the arc into the goal, or infinity
};

inline std::pair<SearchGraph::out_edge_iterator, SearchGraph::out_edge_iterator> out_edges(std::size_t v,
                                                                                         const SearchGraph& g) {
  return {SearchGraph::out_edge_iterator(&g, v, 0), SearchGraph::out_edge_iterator(&g, v, g.degree(v))};
}
inline std::size_t out_degree(std::size_t v, const SearchGraph& g) { return g.degree(v); }
inline std::size_t source(const SearchGraph::edge_descriptor& e, const SearchGraph&) { return e.source; }
inline std::size_t target(const SearchGraph::edge_descriptor& e, const SearchGraph&) { return e.target; }
inline std::pair<SearchGraph::vertex_iterator, SearchGraph::vertex_iterator> vertices(const SearchGraph& g) {
  return {SearchGraph::vertex_iterator(0), SearchGraph::vertex_iterator(g.vertex_count())};
}
inline std::size_t num_vertices(const SearchGraph& g) { return g.vertex_count(); }

/// The arcs' lengths, as a Boost property map.
struct ArcWeight {
  using key_type = SearchGraph::edge_descriptor;
  using value_type = double;
  using reference = double;
  using category = boost::readable_property_map_tag;
};
inline double get(ArcWeight, const SearchGraph::edge_descriptor& e) { return e.weight; }

}  // namespace cspace::detail::vis
