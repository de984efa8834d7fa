#include "side_by_side.hpp"

namespace rif::plugins::connections {

namespace {

ContactMaking making(const std::string& text) { return text == "plain" ? ContactMaking::Plain : ContactMaking::Joint; }

void set(ConnectionRule& r, BoardFamily a, BoardFamily b, ContactMaking m) {
  r.making[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = m;
  r.making[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)] = m;
}

}  // namespace

const config::Schema<SideBySide::Options>& SideBySide::schema() {
  static const config::Schema<Options> schema = [] {
    config::Schema<Options> s("connections.side_by_side options");
    s.field("sides", &Options::sides, "the two sides between the cells, face to face: joint or plain")
        .one_of({"joint", "plain"});
    s.field("shelves", &Options::shelves, "the shelves of the two columns, end to end: joint or plain")
        .one_of({"joint", "plain"});
    s.field("backs", &Options::backs, "the two backs, edge to edge: joint or plain").one_of({"joint", "plain"});
    s.field("shelf_side", &Options::shelf_side,
            "a shelf's end against the neighbouring column's side (columns of different heights): joint or plain")
        .one_of({"joint", "plain"});
    return s;
  }();
  return schema;
}

ConnectionRule SideBySide::rule() const {
  ConnectionRule r = side_by_side_rule();
  set(r, BoardFamily::Side, BoardFamily::Side, making(options_.sides));
  set(r, BoardFamily::Shelf, BoardFamily::Shelf, making(options_.shelves));
  set(r, BoardFamily::Back, BoardFamily::Back, making(options_.backs));
  set(r, BoardFamily::Shelf, BoardFamily::Side, making(options_.shelf_side));
  return r;
}

}  // namespace rif::plugins::connections

namespace rif::plugins {

void register_connections_side_by_side(Registry& registry) {
  registry.add_plugin<connections::SideBySide>(
      PluginKind::Connection, "side_by_side",
      "cupboard cells side by side along x: sides face to face, backs edge to edge, shelves end to end");
}

}  // namespace rif::plugins
