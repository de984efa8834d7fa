#include "random_b1.hpp"

#include "rif/plugin/registry.hpp"

namespace rif::plugins {

void register_interlocking_random_b1(Registry& registry) {
  registry.add_plugin<interlocking::RandomB1>(
      PluginKind::Interlocking, "random_b1",
      "baseline B1 (paper section 7): one random joint-geometry direction per half joint, first valid plan kept");
}

}  // namespace rif::plugins
