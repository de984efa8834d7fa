#pragma once
/// @file The connection-type interface: a connections.* plugin is a recursive connection (paper
/// section 7): the rule by which two neighbouring cells of a tiled cupboard meet when one is put
/// next to the other along an axis (their boards are instances of the same parts, so a half
/// joint of one instance meets a half joint of another instance). Generators (generators.*)
/// read the rules named in their options to know which tilings are allowed and how each contact
/// between boards of two cells is made: by a joint the interlocking stage plans, or plainly.

#include "rif/model/cupboard.hpp"
#include "rif/plugin/registry.hpp"

namespace rif {

/// A connection type (see the file comment). Stateless apart from its options.
class ConnectionType : public Plugin {
 public:
  ~ConnectionType() override = default;
  /// The rule, with the plugin's full name in ConnectionRule::name.
  virtual ConnectionRule rule() const = 0;
};

}  // namespace rif
