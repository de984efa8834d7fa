#include "verify_command.hpp"

#include <cmath>

#include "rif/analysis/geometric_check.hpp"

namespace rif::cli {

int run_verify_command(const std::string& out_dir, bool json, double clearance_mm, std::ostream& out,
                       std::ostream& err) {
  if (!std::isfinite(clearance_mm) || clearance_mm < 0) {
    err << "rif verify: --clearance " << clearance_mm << ": must be a length >= 0 (mm)\n";
    return kVerifyBadInput;
  }
  GeometricCheckOptions options;
  options.clearance_mm = clearance_mm;
  GeometricReport report;
  try {
    report = check_output_dir(out_dir, options);
  } catch (const GeometricInputError& e) {
    // Bad input is not a failed check: say which file and why, and print no verdict.
    err << "rif verify: " << e.what() << "\n";
    return kVerifyBadInput;
  }
  if (json)
    out << to_json(report).dump(2) << "\n";
  else
    out << to_text(report);
  return report.ok ? kVerifyOk : kVerifyFailed;
}

}  // namespace rif::cli
