#pragma once
/// @file `connections.stacked`: the recursive connection of cupboard cells put on top of each
/// other, one unit height apart. The cells share the shelf between them: it is the upper cell's
/// bottom, and the lower cell's sides stand under it, each meeting it with a half joint that
/// every shelf has at the same place; the backs of the two cells meet edge to edge. How each of
/// these contacts is made is an option: a joint (planned by the interlocking stage, the same on
/// every instance) or plain.

#include <string>

#include "rif/config/schema.hpp"
#include "rif/model/connection_type.hpp"

namespace rif::plugins::connections {

/// The connection type `connections.stacked` (see the file comment).
class Stacked : public ConnectionType {
 public:
  /// How each contact between boards of the two cells is made: "joint" or "plain".
  struct Options {
    /// The lower cell's sides under the shared shelf.
    std::string sides = "joint";
    /// The two backs, edge to edge.
    std::string backs = "joint";
  };
  /// The options' schema.
  static const config::Schema<Options>& schema();
  /// A connection with these options.
  explicit Stacked(Options options) : options_(std::move(options)) {}
  /// See the file comment.
  ConnectionRule rule() const override;

 private:
  Options options_;
};

}  // namespace rif::plugins::connections
