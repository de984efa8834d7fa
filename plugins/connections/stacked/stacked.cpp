#include "stacked.hpp"

namespace rif::plugins::connections {

namespace {

ContactMaking making(const std::string& text) { return text == "plain" ? ContactMaking::Plain : ContactMaking::Joint; }

void set(ConnectionRule& r, BoardFamily a, BoardFamily b, ContactMaking m) {
  r.making[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = m;
  r.making[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)] = m;
}

}  // namespace

const config::Schema<Stacked::Options>& Stacked::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("connections.stacked options");
    s.field("sides", &Options::sides, "the lower cell's sides under the shared shelf: joint or plain")
        .one_of({"joint", "plain"});
    s.field("backs", &Options::backs, "the two backs, edge to edge: joint or plain").one_of({"joint", "plain"});
    return s;
  }();
  return schema;
}

ConnectionRule Stacked::rule() const {
  ConnectionRule r = stacked_rule();
  set(r, BoardFamily::Side, BoardFamily::Shelf, making(options_.sides));
  set(r, BoardFamily::Back, BoardFamily::Back, making(options_.backs));
  return r;
}

}  // namespace rif::plugins::connections

namespace rif::plugins {

void register_connections_stacked(Registry& registry) {
  registry.add_plugin<connections::Stacked>(PluginKind::Connection, "stacked",
                                            "cupboard cells on top of each other: the shelf between them shared, "
                                            "backs edge to edge");
}

}  // namespace rif::plugins
