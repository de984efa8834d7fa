#pragma once
/// @file Cupboards built from tileable boards (paper section 7, "Extensible and hierarchical
/// assemblies", Figs. 14 and 15): a layout is a grid of cells, each cell a rectangle of unit
/// cells, and every board is an instance of a part that other cells, of this cupboard or of
/// another layout of the same set, use too. Boards of neighbouring cells touch; where they do,
/// a half joint of one instance meets a half joint of another instance of the same (or another)
/// part: the paper's recursive connections. The joint planner gives each half joint one free
/// direction, so what holds for one tiling of the parts holds for all of them.
///
/// The boards of a cell c spanning columns [i, i + a) and rows [j, j + b) of a unit grid with
/// pitch (W, H), depth D and board thickness t (world frame, x to the right, y to the back, z up):
/// - bottom: x in [iW, (i+a)W], y in [0, D], z in [jH, jH + t]: the shelf the cell stands on,
///   and the top shelf of the cells below it (shelves are shared between rows);
/// - left and right sides: t wide at the cell's x edges, y in [0, D], z in [jH + t, (j+b)H]:
///   between the cell's bottom and the shelf above it (sides are doubled between columns, so
///   that each column stands on its own);
/// - back (when the unit has one): x in [iW, (i+a)W], y in [D, D + t], z in [jH, (j+b)H]:
///   behind the sides and the bottom shelf;
/// - top: wherever no cell stands on c, a shelf covering that stretch of its top edge.
///
/// Parts are the distinct boards: a shelf per width a, a side per height b, a back per (a, b).
/// Their frames: a shelf is (aW, D, t), a side (t, D, bH - t), a back (aW, t, bH); every board
/// is placed by a translation, except right sides, which are sides turned half a turn about z
/// (so that a side's inner face is always its +x face).
///
/// ```cpp
/// rif::CupboardUnit unit{400'000, 400'000, 300'000, 18'000, true};
/// std::vector<rif::CupboardLayout> layouts = {rif::grid_layout("wide", 4, 1), rif::grid_layout("tower", 1, 3)};
/// rif::TiledCupboards set = rif::make_cupboards(unit, layouts, {rif::side_by_side_rule(), rif::stacked_rule()});
/// // set.decomposition: the common parts and, per layout, its boards as cages.
/// ```

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rif/geometry/box.hpp"
#include "rif/geometry/vec.hpp"
#include "rif/model/cages.hpp"
#include "rif/model/decomposition.hpp"

namespace rif {

/// The dimensions every cell of a cupboard shares (integer micrometres).
struct CupboardUnit {
  /// The pitch of a unit cell along x: its outer width, sides included.
  Length width = 0;
  /// The pitch along z: from one shelf's underside to the next one's.
  Length height = 0;
  /// The depth of shelves and sides (y); a back adds its thickness behind them.
  Length depth = 0;
  /// The thickness of every board.
  Length thickness = 0;
  /// Whether each cell has a back panel (false: open at the back).
  bool back = true;
};

/// One cell of a layout: a rectangle of unit cells.
struct CupboardCell {
  /// Its name: the character that marks it in the layout.
  std::string name;
  /// Its leftmost unit column (0: the cupboard's left end).
  int column = 0;
  /// Its lowest unit row (0: on the floor).
  int row = 0;
  /// How many unit columns it spans.
  int columns = 1;
  /// How many unit rows it spans.
  int rows = 1;
};

/// A cupboard: its cells, which do not overlap.
struct CupboardLayout {
  /// The design's name.
  std::string name;
  /// The cells, in any order (cupboard_boards orders them).
  std::vector<CupboardCell> cells;
};

/// A `columns` x `rows` grid of unit cells named by their position ("c0r0" ... ).
CupboardLayout grid_layout(std::string name, int columns, int rows);

/// What kind of board it is, whatever its span.
enum class BoardFamily : std::uint8_t { Shelf, Side, Back };
/// "shelf", "side", "back".
std::string_view to_string(BoardFamily family);

/// What a board is in its cell.
enum class BoardRole : std::uint8_t { Bottom, Left, Right, Back, Top };
/// "bottom", "left", "right", "back", "top".
std::string_view to_string(BoardRole role);
/// The family of a role (bottom and top are shelves).
BoardFamily family_of(BoardRole role);

/// How two touching boards are held together.
enum class ContactMaking : std::uint8_t {
  /// By a joint: a half joint on each board, planned by the interlocking stage.
  Joint,
  /// By nothing but the contact: the boards butt against each other (each blocks the other
  /// only from pushing into it).
  Plain,
};

/// A recursive connection: how the boards of two neighbouring cells meet when cells are put
/// next to each other along one axis (a connections.* plugin gives one).
struct ConnectionRule {
  /// The plugin that gave it ("connections.side_by_side").
  std::string name;
  /// The axis along which the next cell is put: 0 (x, side by side) or 2 (z, stacked).
  int axis = 0;
  /// How boards of the two families meet across it, indexed by BoardFamily (symmetric).
  std::array<std::array<ContactMaking, 3>, 3> making{};
};

/// Cells side by side along x: the outer faces of the two sides between them, the backs' edges
/// and a shelf's end against a side are joined; shelves butt end to end.
ConnectionRule side_by_side_rule();
/// Cells stacked along z: the sides under a shelf and the backs' edges are joined.
ConnectionRule stacked_rule();

/// One board of a layout.
struct CupboardBoard {
  /// The cell it belongs to (index into the layout's cells in cupboard_boards' order).
  std::size_t cell = 0;
  /// Its role there.
  BoardRole role = BoardRole::Bottom;
  /// Its span in unit cells: along x for shelves and backs, along z for sides and backs.
  int columns = 1;
  /// See columns.
  int rows = 1;
  /// Its box (world frame).
  Box box;
  /// "<cell>.<role>" ("A.left"; top boards "A.top", "A.top2", ... when a cell has several).
  std::string label;
};

/// The boards of `layout` on `unit`, cell by cell (cells from the highest top edge down, then left
/// to right; in a cell: its top boards from left to right, back, left, right, bottom: the order
/// in which a cupboard comes apart from the top). The layout must be valid (check_layout).
std::vector<CupboardBoard> cupboard_boards(const CupboardUnit& unit, const CupboardLayout& layout);

/// Everything wrong with `unit` (empty when sound): boards thinner than 3 mm, or a pitch or
/// depth under three board thicknesses (a board there could not hold its joints).
std::vector<std::string> check_unit(const CupboardUnit& unit);

/// Everything wrong with `layout` as a cupboard with the rules given, one sentence each (empty
/// when sound): no cell, cells that overlap or have no positive span, cells off the grid, two
/// cells of one name, a cell standing over empty space (every cell not on the floor rests on
/// cells below across its whole width), cells not joined to the rest (side by side or stacked),
/// and cells put side by side or on top of each other with no rule for it.
std::vector<std::string> check_layout(const CupboardLayout& layout, const std::vector<ConnectionRule>& rules);

/// The artifact "tiling_windows": which designs of a tiled set are certificate windows
/// (certificate_windows) and the keys each must have, for the interlocking stage to hold them
/// to it (made by generators.cupboard).
struct TilingWindows {
  /// Its name in needs()/provides().
  static constexpr const char* kArtifact = "tiling_windows";
  /// The window designs (indices into the decomposition's designs).
  std::vector<DesignId> designs;
  /// Per window (parallel to `designs`), the cages that must be its keys: its top boards.
  std::vector<std::vector<CageId>> expected_keys;
};

/// What make_cupboards gives.
struct TiledCupboards {
  /// The common parts (DecompositionPart::tileable) and one design per layout, then one per
  /// certificate window: its boards as cages, in cupboard_boards order, each filled by its
  /// part. A part's joint locations are merged where its instances share a place on it.
  Decomposition decomposition;
  /// The same designs' boards as cages (the artifact "cages").
  CageSet cages;
  /// The window designs and their expected keys.
  TilingWindows windows;
};

/// The layouts that certify that every rectangular grid of unit cells interlocks when they do
/// (see the README's "Extensible cupboards"), named "tile_<columns>x<rows>": the unit cell, and
/// two cells side by side, two stacked and 2 x 2, as far as `rules` allow cells side by side and
/// stacked.
std::vector<CupboardLayout> certificate_windows(const std::vector<ConnectionRule>& rules);

/// Builds the parts and designs of `layouts` (each valid under check_layout, on a unit valid
/// under check_unit), followed by `windows` as designs of the same set. Contacts between boards
/// of one cell are joints; between boards of different cells they are made as the rule of the
/// contact's axis says (DecomposedDesign::plain_contacts lists the plain ones). Throws
/// std::invalid_argument when a layout needs a rule that `rules` lacks.
TiledCupboards make_cupboards(const CupboardUnit& unit, const std::vector<CupboardLayout>& layouts,
                              const std::vector<ConnectionRule>& rules,
                              const std::vector<CupboardLayout>& windows = {});

/// Reads a layout drawn as rows of characters, top row first: each letter or digit is a unit of
/// the cell it names, and a cell's characters must form a filled rectangle; '+' is a unit cell of
/// its own (named "c<column>r<row>" like grid_layout's, so that large grids need no names); '.'
/// is an empty unit; spaces and tabs are ignored. Problems go to
/// `problems` as (row, column, message), row and column 0-based in the text as given (column
/// counting characters); nothing is returned when there is one.
std::optional<CupboardLayout> parse_layout(std::string name, const std::vector<std::string>& rows,
                                           std::vector<std::pair<std::pair<int, int>, std::string>>& problems);

}  // namespace rif
