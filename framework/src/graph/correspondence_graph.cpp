#include "rif/graph/correspondence_graph.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <boost/graph/adjacency_list.hpp>

namespace rif {

namespace {

struct StoredEdge {
  double score = 0.0;
  Rotation rotation;
};

// Vertices are never removed (a split retires a node but keeps it as history), so vecS vertex
// descriptors stay equal to the node ids. setS out-edges forbid parallel correspondences and make
// edge lookup logarithmic; remove_edge on setS does not invalidate other edges.
using Graph = boost::adjacency_list<boost::setS, boost::vecS, boost::undirectedS,
                                    CorrespondenceNode, StoredEdge>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

const char* side_name(Side s) { return s == Side::Left ? "left" : "right"; }

}  // namespace

struct CorrespondenceGraph::Impl {
  Graph g;

  Vertex vertex(CorrespondenceNodeId id) const {
    if (!id.valid() || id.value >= boost::num_vertices(g)) {
      throw std::out_of_range("CorrespondenceGraph: no node " + std::to_string(id.value));
    }
    return static_cast<Vertex>(id.value);
  }

  Vertex vertex_on(Side side, CorrespondenceNodeId id) const {
    const Vertex v = vertex(id);
    if (g[v].side != side) {
      throw std::invalid_argument("CorrespondenceGraph: node " + std::to_string(id.value) +
                                  " is not on the " + side_name(side) + " side");
    }
    return v;
  }

  Vertex leaf_on(Side side, CorrespondenceNodeId id) const {
    const Vertex v = vertex_on(side, id);
    if (g[v].children) {
      throw std::invalid_argument("CorrespondenceGraph: node " + std::to_string(id.value) +
                                  " has been split");
    }
    return v;
  }

  // Edges are undirected in Boost, so the endpoints of a descriptor come back in either order;
  // the side of each endpoint tells which is the left one.
  CorrespondenceEdge make_edge(boost::graph_traits<Graph>::edge_descriptor e) const {
    Vertex a = boost::source(e, g);
    Vertex b = boost::target(e, g);
    if (g[a].side != Side::Left) std::swap(a, b);
    return CorrespondenceEdge{CorrespondenceNodeId(static_cast<CorrespondenceNodeId::value_type>(a)),
                              CorrespondenceNodeId(static_cast<CorrespondenceNodeId::value_type>(b)),
                              g[e].score, g[e].rotation};
  }
};

CorrespondenceGraph::CorrespondenceGraph() : impl_(std::make_unique<Impl>()) {}
CorrespondenceGraph::~CorrespondenceGraph() = default;
CorrespondenceGraph::CorrespondenceGraph(const CorrespondenceGraph& other)
    : impl_(std::make_unique<Impl>(*other.impl_)) {}
CorrespondenceGraph& CorrespondenceGraph::operator=(const CorrespondenceGraph& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
CorrespondenceGraph::CorrespondenceGraph(CorrespondenceGraph&& other) noexcept = default;
CorrespondenceGraph& CorrespondenceGraph::operator=(CorrespondenceGraph&& other) noexcept = default;

std::optional<Rotation> CorrespondenceGraph::aligning_rotation(const Vec3i& from, const Vec3i& to) {
  // A rotation permutes and negates the axes; sizes are extents, so the signs it introduces are
  // irrelevant and the per-axis absolute value is what must match.
  for (const Rotation& r : Rotation::all()) {
    const Vec3i v = r.apply(from);
    if (std::llabs(v.x) == to.x && std::llabs(v.y) == to.y && std::llabs(v.z) == to.z) return r;
  }
  return std::nullopt;
}

CorrespondenceGraph CorrespondenceGraph::exact_matches(const std::vector<Box>& left,
                                                       const std::vector<Box>& right) {
  CorrespondenceGraph graph;
  std::vector<CorrespondenceNodeId> l;
  std::vector<CorrespondenceNodeId> r;
  for (std::size_t i = 0; i < left.size(); ++i) {
    l.push_back(graph.add_node(Side::Left, left[i], CageId(static_cast<CageId::value_type>(i))));
  }
  for (std::size_t j = 0; j < right.size(); ++j) {
    r.push_back(graph.add_node(Side::Right, right[j], CageId(static_cast<CageId::value_type>(j))));
  }
  for (std::size_t i = 0; i < left.size(); ++i) {
    for (std::size_t j = 0; j < right.size(); ++j) {
      if (auto rot = aligning_rotation(left[i].size(), right[j].size())) {
        graph.add_edge(l[i], r[j], 1.0, *rot);
      }
    }
  }
  return graph;
}

CorrespondenceNodeId CorrespondenceGraph::add_node(Side side, const Box& box, CageId origin) {
  CorrespondenceNode n;
  n.side = side;
  n.box = box;
  n.origin = origin;
  const Vertex v = boost::add_vertex(n, impl_->g);
  return CorrespondenceNodeId(static_cast<CorrespondenceNodeId::value_type>(v));
}

std::pair<CorrespondenceNodeId, CorrespondenceNodeId> CorrespondenceGraph::split(
    Side side, CorrespondenceNodeId node, int axis, Length offset) {
  const Vertex v = impl_->leaf_on(side, node);
  if (axis < 0 || axis > 2) {
    throw std::invalid_argument("CorrespondenceGraph::split: axis must be 0, 1 or 2");
  }
  const Box parent_box = impl_->g[v].box;
  if (offset <= 0 || offset >= parent_box.size()[axis]) {
    throw std::invalid_argument("CorrespondenceGraph::split: offset " + std::to_string(offset) +
                                " is not strictly inside the box along axis " +
                                std::to_string(axis));
  }
  const Length plane = parent_box.min[axis] + offset;
  Box lower = parent_box;
  Box upper = parent_box;
  lower.max[axis] = plane;
  upper.min[axis] = plane;

  // Correspondences were made for the whole cage; neither half inherits them.
  boost::clear_vertex(v, impl_->g);

  const CageId origin = impl_->g[v].origin;
  const CorrespondenceNodeId a = add_node(side, lower, origin);
  const CorrespondenceNodeId b = add_node(side, upper, origin);
  // add_vertex may reallocate the vertex storage, so re-index rather than keep a reference.
  impl_->g[a.value].parent = node;
  impl_->g[b.value].parent = node;
  CorrespondenceNode& p = impl_->g[v];
  p.children = std::pair(a, b);
  p.split_axis = axis;
  p.split_offset = offset;
  return {a, b};
}

std::size_t CorrespondenceGraph::node_count() const { return boost::num_vertices(impl_->g); }
std::size_t CorrespondenceGraph::edge_count() const { return boost::num_edges(impl_->g); }

const CorrespondenceNode& CorrespondenceGraph::node(CorrespondenceNodeId id) const {
  return impl_->g[impl_->vertex(id)];
}
Side CorrespondenceGraph::side(CorrespondenceNodeId id) const { return node(id).side; }
const Box& CorrespondenceGraph::box(CorrespondenceNodeId id) const { return node(id).box; }
CageId CorrespondenceGraph::origin(CorrespondenceNodeId id) const { return node(id).origin; }
std::optional<CorrespondenceNodeId> CorrespondenceGraph::parent(CorrespondenceNodeId id) const {
  return node(id).parent;
}
bool CorrespondenceGraph::is_leaf(CorrespondenceNodeId id) const {
  return !node(id).children.has_value();
}

std::vector<CorrespondenceNodeId> CorrespondenceGraph::leaves(Side side) const {
  std::vector<CorrespondenceNodeId> out;
  for (Vertex v = 0; v < boost::num_vertices(impl_->g); ++v) {
    const CorrespondenceNode& n = impl_->g[v];
    if (n.side == side && !n.children) {
      out.emplace_back(static_cast<CorrespondenceNodeId::value_type>(v));
    }
  }
  return out;
}

void CorrespondenceGraph::add_edge(CorrespondenceNodeId left, CorrespondenceNodeId right,
                                   double score, const Rotation& rotation) {
  const Vertex l = impl_->leaf_on(Side::Left, left);
  const Vertex r = impl_->leaf_on(Side::Right, right);
  if (boost::edge(l, r, impl_->g).second) {
    throw std::invalid_argument("CorrespondenceGraph: duplicate edge " +
                                std::to_string(left.value) + "-" + std::to_string(right.value));
  }
  boost::add_edge(l, r, StoredEdge{score, rotation}, impl_->g);
}

bool CorrespondenceGraph::has_edge(CorrespondenceNodeId left, CorrespondenceNodeId right) const {
  return edge(left, right).has_value();
}

std::optional<CorrespondenceEdge> CorrespondenceGraph::edge(CorrespondenceNodeId left,
                                                            CorrespondenceNodeId right) const {
  const Vertex l = impl_->vertex_on(Side::Left, left);
  const Vertex r = impl_->vertex_on(Side::Right, right);
  auto [e, found] = boost::edge(l, r, impl_->g);
  if (!found) return std::nullopt;
  return impl_->make_edge(e);
}

bool CorrespondenceGraph::remove_edge(CorrespondenceNodeId left, CorrespondenceNodeId right) {
  const Vertex l = impl_->vertex_on(Side::Left, left);
  const Vertex r = impl_->vertex_on(Side::Right, right);
  auto [e, found] = boost::edge(l, r, impl_->g);
  if (!found) return false;
  boost::remove_edge(e, impl_->g);
  return true;
}

void CorrespondenceGraph::set_score(CorrespondenceNodeId left, CorrespondenceNodeId right,
                                    double score) {
  const Vertex l = impl_->vertex_on(Side::Left, left);
  const Vertex r = impl_->vertex_on(Side::Right, right);
  auto [e, found] = boost::edge(l, r, impl_->g);
  if (!found) {
    throw std::invalid_argument("CorrespondenceGraph::set_score: no edge " +
                                std::to_string(left.value) + "-" + std::to_string(right.value));
  }
  impl_->g[e].score = score;
}

std::vector<CorrespondenceEdge> CorrespondenceGraph::edges() const {
  std::vector<CorrespondenceEdge> out;
  out.reserve(edge_count());
  for (auto [it, end] = boost::edges(impl_->g); it != end; ++it) {
    out.push_back(impl_->make_edge(*it));
  }
  std::sort(out.begin(), out.end(), [](const CorrespondenceEdge& x, const CorrespondenceEdge& y) {
    return std::pair(x.left, x.right) < std::pair(y.left, y.right);
  });
  return out;
}

std::vector<CorrespondenceEdge> CorrespondenceGraph::edges_of(Side side,
                                                              CorrespondenceNodeId node) const {
  const Vertex v = impl_->vertex_on(side, node);
  std::vector<CorrespondenceEdge> out;
  for (auto [it, end] = boost::out_edges(v, impl_->g); it != end; ++it) {
    out.push_back(impl_->make_edge(*it));
  }
  const bool left = side == Side::Left;
  std::sort(out.begin(), out.end(), [left](const CorrespondenceEdge& x, const CorrespondenceEdge& y) {
    return left ? x.right < y.right : x.left < y.left;
  });
  return out;
}

}  // namespace rif
