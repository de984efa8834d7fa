#pragma once
/// @file `rif verify OUT [--json] [--clearance MM]`: the independent geometric check of a run's
/// output (rif/analysis/geometric_check.hpp) as a command. It reads only OUT/parts/*.stl and the
/// placements, keys and disassembly of OUT/result.json.

#include <ostream>
#include <string>

namespace rif::cli {

/// Exit code: every design passes.
inline constexpr int kVerifyOk = 0;
/// Exit code: some check fails (an overlap, wrong keys, not interlocking, a colliding step...).
inline constexpr int kVerifyFailed = 1;
/// Exit code: unreadable or malformed input; `err` names the file and the reason.
inline constexpr int kVerifyBadInput = 2;

/// Checks `out_dir` with a per-side clearance of `clearance_mm` and prints the text report (or,
/// with `json`, the JSON report of rif::to_json) to `out`; input errors go to `err` as
/// "rif verify: FILE: REASON". Returns kVerifyOk, kVerifyFailed or kVerifyBadInput.
int run_verify_command(const std::string& out_dir, bool json, double clearance_mm, std::ostream& out,
                       std::ostream& err);

}  // namespace rif::cli
