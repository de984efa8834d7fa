#include "rif/graph/parts_graph.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>

#include "rif/geometry/direction.hpp"

namespace rif {

namespace {

// The edge as stored: already in the public orientation, so edges() is a plain copy.
// The explicit initialiser matters: Boost default-initialises a temporary edge property when it
// copies a graph, and BoxContact's normal has no initialiser of its own.
struct StoredEdge {
  PartsGraphEdge edge{CageId{}, CageId{}, BoxContact{Direction::PosX, Box{}}};
};

// setS out-edge lists make the graph simple by construction and keep has_edge logarithmic; vecS
// vertices give dense descriptors equal to the CageId values (nodes are never removed).
using Graph = boost::adjacency_list<boost::setS, boost::vecS, boost::undirectedS, PartsGraphNode,
                                    StoredEdge>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

}  // namespace

struct PartsGraph::Impl {
  Graph g;

  Vertex vertex(CageId id) const {
    if (!id.valid() || id.value >= boost::num_vertices(g)) {
      throw std::out_of_range("PartsGraph: no node " + std::to_string(id.value));
    }
    return static_cast<Vertex>(id.value);
  }

  std::vector<Vertex> sorted_neighbours(Vertex v) const {
    std::vector<Vertex> out;
    for (auto [it, end] = boost::adjacent_vertices(v, g); it != end; ++it) out.push_back(*it);
    std::sort(out.begin(), out.end());
    return out;
  }
};

PartsGraph::PartsGraph() : impl_(std::make_unique<Impl>()) {}
PartsGraph::~PartsGraph() = default;
PartsGraph::PartsGraph(const PartsGraph& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
PartsGraph& PartsGraph::operator=(const PartsGraph& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
PartsGraph::PartsGraph(PartsGraph&& other) noexcept = default;
PartsGraph& PartsGraph::operator=(PartsGraph&& other) noexcept = default;

PartsGraph PartsGraph::from_boxes(const std::vector<Box>& boxes) {
  PartsGraph graph;
  for (const Box& b : boxes) graph.add_node(b);
  for (const IndexedContact& c : face_contacts(boxes))
    graph.add_edge(CageId(static_cast<CageId::value_type>(c.a)), CageId(static_cast<CageId::value_type>(c.b)), c.contact);
  return graph;
}

CageId PartsGraph::add_node(const Box& box) {
  const Vertex v = boost::add_vertex(PartsGraphNode{box, std::nullopt}, impl_->g);
  return CageId(static_cast<CageId::value_type>(v));
}

void PartsGraph::add_edge(CageId a, CageId b, const BoxContact& contact) {
  const Vertex va = impl_->vertex(a);
  const Vertex vb = impl_->vertex(b);
  if (va == vb) {
    throw std::invalid_argument("PartsGraph: self-loop on node " + std::to_string(a.value));
  }
  if (boost::edge(va, vb, impl_->g).second) {
    throw std::invalid_argument("PartsGraph: duplicate edge " + std::to_string(a.value) + "-" +
                                std::to_string(b.value));
  }
  // Normalise once here so that every reader sees the same orientation whatever order the caller
  // used; the rectangle is symmetric, only the normal depends on the order.
  PartsGraphEdge e{a, b, contact};
  if (b < a) {
    std::swap(e.a, e.b);
    e.contact.normal = opposite(contact.normal);
  }
  boost::add_edge(va, vb, StoredEdge{e}, impl_->g);
}

std::size_t PartsGraph::node_count() const { return boost::num_vertices(impl_->g); }
std::size_t PartsGraph::edge_count() const { return boost::num_edges(impl_->g); }

const PartsGraphNode& PartsGraph::node(CageId id) const { return impl_->g[impl_->vertex(id)]; }
const Box& PartsGraph::box(CageId id) const { return node(id).box; }
void PartsGraph::set_part(CageId id, PartId part) { impl_->g[impl_->vertex(id)].part = part; }
void PartsGraph::clear_part(CageId id) { impl_->g[impl_->vertex(id)].part.reset(); }

std::vector<CageId> PartsGraph::neighbours(CageId id) const {
  std::vector<CageId> out;
  for (Vertex w : impl_->sorted_neighbours(impl_->vertex(id))) {
    out.emplace_back(static_cast<CageId::value_type>(w));
  }
  return out;
}

bool PartsGraph::has_edge(CageId a, CageId b) const {
  const Vertex va = impl_->vertex(a);
  const Vertex vb = impl_->vertex(b);
  return va != vb && boost::edge(va, vb, impl_->g).second;
}

std::optional<PartsGraphEdge> PartsGraph::edge(CageId a, CageId b) const {
  const Vertex va = impl_->vertex(a);
  const Vertex vb = impl_->vertex(b);
  if (va == vb) return std::nullopt;
  auto [e, found] = boost::edge(va, vb, impl_->g);
  if (!found) return std::nullopt;
  return impl_->g[e].edge;
}

std::vector<PartsGraphEdge> PartsGraph::edges() const {
  std::vector<PartsGraphEdge> out;
  out.reserve(edge_count());
  for (auto [it, end] = boost::edges(impl_->g); it != end; ++it) out.push_back(impl_->g[*it].edge);
  // The undirected edge list is in insertion order; sort so that the order does not depend on
  // how the graph was built.
  std::sort(out.begin(), out.end(), [](const PartsGraphEdge& x, const PartsGraphEdge& y) {
    return std::pair(x.a, x.b) < std::pair(y.a, y.b);
  });
  return out;
}

std::vector<std::vector<CageId>> PartsGraph::connected_components() const {
  const std::size_t n = node_count();
  std::vector<int> component(n);
  const int count = n == 0 ? 0 : boost::connected_components(impl_->g, component.data());
  // Boost numbers components in the order its DFS first meets them, which starts from vertex 0
  // and goes up; remap explicitly by smallest member anyway so the documented order never hinges
  // on that implementation detail.
  std::vector<int> remap(static_cast<std::size_t>(count), -1);
  std::vector<std::vector<CageId>> out;
  for (std::size_t v = 0; v < n; ++v) {
    int& slot = remap[static_cast<std::size_t>(component[v])];
    if (slot < 0) {
      slot = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[static_cast<std::size_t>(slot)].emplace_back(static_cast<CageId::value_type>(v));
  }
  return out;
}

std::vector<std::vector<CageId>> PartsGraph::cycles(std::size_t max_length) const {
  std::vector<std::vector<CageId>> out;
  if (max_length < 3) return out;
  const std::size_t n = node_count();
  std::vector<std::vector<Vertex>> adj(n);
  for (Vertex v = 0; v < n; ++v) adj[v] = impl_->sorted_neighbours(v);

  // Depth-limited search for paths that start at their smallest node s and use only nodes above
  // s; a path closes into a cycle when its last node is adjacent to s. Each cycle is met exactly
  // twice this way (once per direction around it); keeping only the direction whose second node
  // is smaller than its last yields the canonical form and lists each cycle once. Tiernan's
  // algorithm in Boost would report the same cycles but without a length bound on the search,
  // which is what keeps this cheap for the paper's max_length = 4.
  std::vector<Vertex> path;
  std::vector<char> on_path(n, 0);
  auto extend = [&](auto&& self, Vertex s) -> void {
    const Vertex v = path.back();
    for (Vertex w : adj[v]) {
      if (w == s) {
        if (path.size() >= 3 && path[1] < path.back()) {
          std::vector<CageId> cycle;
          cycle.reserve(path.size());
          for (Vertex p : path) cycle.emplace_back(static_cast<CageId::value_type>(p));
          out.push_back(std::move(cycle));
        }
        continue;
      }
      if (w < s || on_path[w] || path.size() >= max_length) continue;
      path.push_back(w);
      on_path[w] = 1;
      self(self, s);
      on_path[w] = 0;
      path.pop_back();
    }
  };
  for (Vertex s = 0; s < n; ++s) {
    path.assign(1, s);
    on_path[s] = 1;
    extend(extend, s);
    on_path[s] = 0;
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) {
    if (x.size() != y.size()) return x.size() < y.size();
    return x < y;
  });
  return out;
}

std::vector<PartsGraphEdge> PartsGraph::edges_in_no_short_cycle() const {
  // Checked edge by edge from neighbourhoods rather than by listing all 4-cycles: an edge {u, v}
  // is in a triangle when u and v share a neighbour, and in a 4-cycle u-v-y-x when some
  // neighbour x != v of u is adjacent to some neighbour y != u of v with x != y. This costs
  // O(deg^2) per edge, while the number of 4-cycles can grow like n^4.
  const Graph& g = impl_->g;
  std::vector<PartsGraphEdge> out;
  for (const PartsGraphEdge& e : edges()) {
    const Vertex u = e.a.value;
    const Vertex v = e.b.value;
    const std::vector<Vertex> nu = impl_->sorted_neighbours(u);
    const std::vector<Vertex> nv = impl_->sorted_neighbours(v);
    bool in_short_cycle = false;
    for (Vertex x : nu) {
      if (x == v) continue;
      if (std::binary_search(nv.begin(), nv.end(), x)) {
        in_short_cycle = true;  // triangle u-v-x
        break;
      }
      for (Vertex y : nv) {
        if (y == u || y == x) continue;
        if (boost::edge(x, y, g).second) {
          in_short_cycle = true;  // 4-cycle u-v-y-x
          break;
        }
      }
      if (in_short_cycle) break;
    }
    if (!in_short_cycle) out.push_back(e);
  }
  return out;
}

}  // namespace rif
