#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "rif/plugin/builtin.hpp"

namespace rif::test {

DesignCages design(const std::string& name, const std::vector<std::pair<std::string, Box>>& cages) {
  std::vector<Cage> list;
  for (const auto& [label, b] : cages) list.push_back(Cage{CageId{}, label, b});
  DesignCages d = make_design_cages(name, std::move(list));
  EXPECT_TRUE(validate_cages(d).empty()) << name;
  return d;
}

Registry builtin_registry() {
  Registry registry;
  plugins::register_all(registry);
  return registry;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace rif::test
