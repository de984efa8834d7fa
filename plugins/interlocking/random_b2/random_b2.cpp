#include "random_b2.hpp"

#include "rif/plugin/registry.hpp"

namespace rif::plugins {

void register_interlocking_random_b2(Registry& registry) {
  registry.add_plugin<interlocking::RandomB2>(
      PluginKind::Interlocking, "random_b2",
      "baseline B2 (paper section 7): one random Eq. 3 solution per half-joint subgraph, first valid plan kept");
}

}  // namespace rif::plugins
