#pragma once
/// @file `connections.side_by_side`: the recursive connection of cupboard cells put next to each
/// other along x, one unit width apart. The right side of one cell and the left side of the
/// next (two instances of one side part, each turned so that its outer face meets the other's)
/// meet face to face; so do the edges of their backs; a shelf of one column may butt against a
/// side of the next where their heights differ. How each of these contacts is made is an
/// option: a joint (planned by the interlocking stage, the same on every instance) or plain.
/// Shelves of neighbouring columns meet end to end, plainly by default: a joint there ties the
/// top shelves of neighbouring columns, which are the keys, so that neither could leave first.

#include <string>

#include "rif/config/schema.hpp"
#include "rif/model/connection_type.hpp"

namespace rif::plugins::connections {

/// The connection type `connections.side_by_side` (see the file comment).
class SideBySide : public ConnectionType {
 public:
  /// How each contact between boards of the two cells is made: "joint" or "plain".
  struct Options {
    /// The two sides face to face.
    std::string sides = "joint";
    /// The shelves of the two columns, end to end.
    std::string shelves = "plain";
    /// The two backs, edge to edge.
    std::string backs = "joint";
    /// A shelf's end against the other column's side (columns of different heights).
    std::string shelf_side = "joint";
  };
  /// The options' schema.
  static const config::Schema<Options>& schema();
  /// A connection with these options.
  explicit SideBySide(Options options) : options_(std::move(options)) {}
  /// See the file comment.
  ConnectionRule rule() const override;

 private:
  Options options_;
};

}  // namespace rif::plugins::connections
