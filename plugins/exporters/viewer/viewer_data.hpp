#pragma once
/// @file What exporters.viewer tells the page (`window.RIF_DATA`, format "rif-viewer/1"),
/// lengths in mm:
///
/// ```
/// { "format": "rif-viewer/1", "name": "...", "units": "mm",
///   "parts": [ { "id": "P1", "colour": "#e6a05c", "size": [x, y, z], "qty": 1, "extra": false,
///                "vertices": [x, y, z, ...], "triangles": [i, j, k, ...],          // part frame
///                "cutlist": { "source": "fabrication/cutlist.csv", "columns": [...], "row": [...] } | null,
///                "used": [ { "design": "chair", "placement": "P1", "cage": "cage_1", "key": false } ] } ],
///   "designs": [ { "name": "chair", "joints": 15, "interlocking": true, "status": "disassembled",
///                  "bounds": [[x0, y0, z0], [x1, y1, z1]],
///                  "placements": [ { "name": "P1", "part": 0, "cage": "cage_1", "key": false,
///                                    "rotation": [9 numbers, row by row], "translation": [x, y, z],
///                                    "centre": [x, y, z] } ],                      // world = R p + t
///                  "steps": [ { "placements": [i], "staying": [j], "direction": "-x",
///                               "vector": [-1, 0, 0], "distance": 520, "gone": [i] } ],
///                  "exploded": [[dx, dy, dz], ...], "complete": true } ] }
/// ```

#include <string>

#include <nlohmann/json.hpp>

#include "rif/model/joint_plan.hpp"
#include "rif/model/part_solids.hpp"

namespace rif::plugins::exporters {

/// The data of `plan` (see the file comment); `solids` may be null; `cutlist_csv` is the text
/// of the run's cut list ("" when there is none).
nlohmann::ordered_json viewer_data(const JointPlan& plan, const PartSolids* solids, const std::string& name,
                                   const std::string& cutlist_csv);

/// The rows of an RFC 4180 CSV text (quoted fields, doubled quotes, CRLF or LF).
std::vector<std::vector<std::string>> parse_csv(const std::string& text);

}  // namespace rif::plugins::exporters
