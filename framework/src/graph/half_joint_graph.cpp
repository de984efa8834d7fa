#include "rif/graph/half_joint_graph.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>

namespace rif {

namespace {

struct StoredConnection {
  HalfJointConnection connection;
  // Insertion rank: the public lists promise connect() order, and this makes that independent of
  // how Boost happens to store its edge list.
  std::size_t index = 0;
};

// vecS out-edge lists accept parallel edges (one pair joined in several designs) and self-loops
// (one half joint joined to itself on two instances of its part), both of which the paper's
// tileable connections need; a setS list would silently drop them.
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, HalfJointNode,
                                    StoredConnection>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

// Same connection in the same design, in either orientation: the unordered pair of
// (half joint, instance) ends is what identifies it.
bool same_connection(const HalfJointConnection& x, const HalfJointConnection& y) {
  if (x.design != y.design) return false;
  const bool direct = x.a == y.a && x.instance_a == y.instance_a && x.b == y.b &&
                      x.instance_b == y.instance_b;
  const bool mirrored = x.a == y.b && x.instance_a == y.instance_b && x.b == y.a &&
                        x.instance_b == y.instance_a;
  return direct || mirrored;
}

}  // namespace

struct HalfJointGraph::Impl {
  Graph g;
  std::size_t next_index = 0;

  Vertex vertex(HalfJointId id) const {
    if (!id.valid() || id.value >= boost::num_vertices(g)) {
      throw std::out_of_range("HalfJointGraph: no half joint " + std::to_string(id.value));
    }
    return static_cast<Vertex>(id.value);
  }

  std::vector<const StoredConnection*> sorted_connections() const {
    std::vector<const StoredConnection*> out;
    out.reserve(boost::num_edges(g));
    for (auto [it, end] = boost::edges(g); it != end; ++it) out.push_back(&g[*it]);
    std::sort(out.begin(), out.end(), [](const StoredConnection* x, const StoredConnection* y) {
      return x->index < y->index;
    });
    return out;
  }

  // Component label per vertex, relabelled so that labels follow the smallest member; this is
  // the order subgraphs() promises and subgraph_of() indexes into.
  std::vector<std::size_t> components() const {
    const std::size_t n = boost::num_vertices(g);
    std::vector<int> raw(n);
    const int count = n == 0 ? 0 : boost::connected_components(g, raw.data());
    std::vector<std::size_t> remap(static_cast<std::size_t>(count), n);
    std::size_t next = 0;
    std::vector<std::size_t> label(n);
    for (std::size_t v = 0; v < n; ++v) {
      std::size_t& slot = remap[static_cast<std::size_t>(raw[v])];
      if (slot == n) slot = next++;
      label[v] = slot;
    }
    return label;
  }
};

HalfJointGraph::HalfJointGraph() : impl_(std::make_unique<Impl>()) {}
HalfJointGraph::~HalfJointGraph() = default;
HalfJointGraph::HalfJointGraph(const HalfJointGraph& other)
    : impl_(std::make_unique<Impl>(*other.impl_)) {}
HalfJointGraph& HalfJointGraph::operator=(const HalfJointGraph& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
HalfJointGraph::HalfJointGraph(HalfJointGraph&& other) noexcept = default;
HalfJointGraph& HalfJointGraph::operator=(HalfJointGraph&& other) noexcept = default;

HalfJointId HalfJointGraph::add_half_joint(PartId part) {
  if (!part.valid()) throw std::invalid_argument("HalfJointGraph: invalid part id");
  const auto id = HalfJointId(static_cast<HalfJointId::value_type>(boost::num_vertices(impl_->g)));
  boost::add_vertex(HalfJointNode{part, id}, impl_->g);
  return id;
}

void HalfJointGraph::connect(HalfJointId a, HalfJointId b, DesignId design, InstanceId instance_a,
                             InstanceId instance_b) {
  const Vertex va = impl_->vertex(a);
  const Vertex vb = impl_->vertex(b);
  if (!design.valid() || !instance_a.valid() || !instance_b.valid()) {
    throw std::invalid_argument("HalfJointGraph::connect: invalid design or instance id");
  }
  // Joining two half joints of one part is fine across instances (a tileable connection), but on
  // a single instance it would join a part to itself.
  if (impl_->g[va].part == impl_->g[vb].part && instance_a == instance_b) {
    throw std::invalid_argument("HalfJointGraph::connect: half joints " + std::to_string(a.value) +
                                " and " + std::to_string(b.value) +
                                " are on the same instance of one part");
  }
  const HalfJointConnection c{a, b, design, instance_a, instance_b};
  for (auto [it, end] = boost::out_edges(va, impl_->g); it != end; ++it) {
    if (same_connection(impl_->g[*it].connection, c)) {
      throw std::invalid_argument("HalfJointGraph::connect: connection " + std::to_string(a.value) +
                                  "-" + std::to_string(b.value) + " already exists in design " +
                                  std::to_string(design.value));
    }
  }
  boost::add_edge(va, vb, StoredConnection{c, impl_->next_index++}, impl_->g);
}

std::size_t HalfJointGraph::half_joint_count() const { return boost::num_vertices(impl_->g); }
std::size_t HalfJointGraph::connection_count() const { return boost::num_edges(impl_->g); }

const HalfJointNode& HalfJointGraph::half_joint(HalfJointId id) const {
  return impl_->g[impl_->vertex(id)];
}
PartId HalfJointGraph::part_of(HalfJointId id) const { return half_joint(id).part; }

std::vector<HalfJointId> HalfJointGraph::half_joints_of(PartId part) const {
  std::vector<HalfJointId> out;
  for (Vertex v = 0; v < boost::num_vertices(impl_->g); ++v) {
    if (impl_->g[v].part == part) out.push_back(impl_->g[v].id);
  }
  return out;
}

std::vector<HalfJointConnection> HalfJointGraph::connections() const {
  std::vector<HalfJointConnection> out;
  for (const StoredConnection* s : impl_->sorted_connections()) out.push_back(s->connection);
  return out;
}

std::vector<HalfJointConnection> HalfJointGraph::connections_in(DesignId design) const {
  std::vector<HalfJointConnection> out;
  for (const StoredConnection* s : impl_->sorted_connections()) {
    if (s->connection.design == design) out.push_back(s->connection);
  }
  return out;
}

std::vector<HalfJointConnection> HalfJointGraph::connections_of(HalfJointId id) const {
  const Vertex v = impl_->vertex(id);
  // An undirected self-loop shows up twice among a vertex's out-edges (once per end); collect by
  // insertion rank and drop the repeat.
  std::vector<const StoredConnection*> found;
  for (auto [it, end] = boost::out_edges(v, impl_->g); it != end; ++it) {
    found.push_back(&impl_->g[*it]);
  }
  std::sort(found.begin(), found.end(), [](const StoredConnection* x, const StoredConnection* y) {
    return x->index < y->index;
  });
  found.erase(std::unique(found.begin(), found.end(),
                          [](const StoredConnection* x, const StoredConnection* y) {
                            return x->index == y->index;
                          }),
              found.end());
  std::vector<HalfJointConnection> out;
  for (const StoredConnection* s : found) out.push_back(s->connection);
  return out;
}

std::vector<std::vector<HalfJointId>> HalfJointGraph::subgraphs() const {
  const std::vector<std::size_t> label = impl_->components();
  std::vector<std::vector<HalfJointId>> out;
  for (std::size_t v = 0; v < label.size(); ++v) {
    if (label[v] >= out.size()) out.resize(label[v] + 1);
    out[label[v]].push_back(impl_->g[v].id);
  }
  return out;
}

std::size_t HalfJointGraph::subgraph_count() const {
  const std::vector<std::size_t> label = impl_->components();
  return label.empty() ? 0 : *std::max_element(label.begin(), label.end()) + 1;
}

std::size_t HalfJointGraph::subgraph_of(HalfJointId id) const {
  const Vertex v = impl_->vertex(id);
  return impl_->components()[v];
}

double HalfJointGraph::log10_search_space(int directions_per_subgraph,
                                          const std::vector<int>& pose_choices_per_part) const {
  if (directions_per_subgraph < 1) {
    throw std::invalid_argument("HalfJointGraph::log10_search_space: directions must be >= 1");
  }
  // m^g * prod(l_i) outgrows 64-bit integers after about 32 factors of 4 and a double after
  // about 512, and a large multi-design assembly has that many; only the logarithm is formed.
  double total = static_cast<double>(subgraph_count()) *
                 std::log10(static_cast<double>(directions_per_subgraph));
  for (int l : pose_choices_per_part) {
    if (l < 1) {
      throw std::invalid_argument("HalfJointGraph::log10_search_space: pose choices must be >= 1");
    }
    total += std::log10(static_cast<double>(l));
  }
  return total;
}

}  // namespace rif
