#include "rif/io/analysis_report.hpp"

#include <sstream>

#include "rif/analysis/assembly_analysis.hpp"

namespace rif::io {

AnalysisReport analyze(const Assembly& assembly) {
  AnalysisReport r;
  r.name = assembly.name;
  for (const auto& p : assembly.parts) r.part_names.push_back(p.name);
  const BlockingGraphs graphs = blocking_graphs(assembly);
  r.interlocking = analyze_interlocking(graphs);
  r.disassembly = plan_disassembly(assembly);
  r.declared_keys = assembly.declared_keys;
  if (!r.declared_keys.empty()) {
    PartSet declared(assembly.parts.size());
    for (std::size_t k : r.declared_keys) declared.insert(k);
    r.interlocking_with_declared_keys = is_interlocking(graphs, declared);
  }
  return r;
}

AnalysisReport analyze(const VoxelAssembly& assembly, const VoxelPlanOptions& options) {
  AnalysisReport r;
  for (std::size_t i = 0; i < assembly.part_count(); ++i) r.part_names.push_back(assembly.name(i));
  r.interlocking = analyze_interlocking(blocking_graphs(assembly));
  r.disassembly = plan_disassembly(assembly, options);
  return r;
}

namespace {

std::vector<std::string> names(const AnalysisReport& r, const std::vector<std::size_t>& parts) {
  std::vector<std::string> out;
  for (std::size_t p : parts) out.push_back(r.part_names[p]);
  return out;
}

std::string join(const std::vector<std::string>& items, const char* sep = " ") {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : sep) + i;
  return s;
}

}  // namespace

nlohmann::ordered_json to_json(const AnalysisReport& r) {
  nlohmann::ordered_json j;
  j["name"] = r.name;
  j["parts"] = r.part_names.size();
  j["keys"] = names(r, r.interlocking.keys.members());
  j["interlocking"] = r.interlocking.interlocking;
  if (!r.declared_keys.empty()) {
    j["declared_keys"] = names(r, r.declared_keys);
    j["interlocking_with_declared_keys"] = r.interlocking_with_declared_keys;
  }
  nlohmann::ordered_json movable = nlohmann::ordered_json::object();
  for (Direction d : kAllDirections) {
    nlohmann::ordered_json groups = nlohmann::ordered_json::array();
    for (const PartSet& g : r.interlocking.movable[index(d)]) groups.push_back(names(r, g.members()));
    movable[std::string(to_string(d))] = groups;
  }
  j["movable"] = movable;
  nlohmann::ordered_json moves = nlohmann::ordered_json::array();
  for (const DisassemblyMove& m : r.disassembly.moves) {
    nlohmann::ordered_json mj;
    mj["parts"] = names(r, m.parts);
    mj["direction"] = std::string(to_string(m.direction));
    mj["distance"] = m.distance ? nlohmann::ordered_json(*m.distance) : nlohmann::ordered_json(nullptr);
    moves.push_back(mj);
  }
  j["disassembly"] = {{"status", std::string(to_string(r.disassembly.status))},
                      {"states", r.disassembly.states},
                      {"moves", moves}};
  if (r.disassembly.status != DisassemblyStatus::Disassembled) {
    j["disassembly"]["stuck_parts"] = names(r, r.disassembly.stuck_parts);
  }
  return j;
}

std::string to_text(const AnalysisReport& r) {
  std::ostringstream out;
  out << (r.name.empty() ? std::string("assembly") : r.name) << ": " << r.part_names.size() << " parts\n";
  const auto keys = names(r, r.interlocking.keys.members());
  out << "  keys: " << (keys.empty() ? "none (no part can move alone)" : join(keys)) << "\n";
  out << "  interlocking: " << (r.interlocking.interlocking ? "yes" : "no");
  if (r.interlocking.interlocking && keys.empty()) out << " (locked solid: no key)";
  out << "\n";
  if (!r.declared_keys.empty()) {
    out << "  declared keys: " << join(names(r, r.declared_keys)) << " -> "
        << (r.interlocking_with_declared_keys ? "interlocking with them" : "NOT interlocking with them") << "\n";
  }
  out << "  movable (smallest side of each minimal split, by the direction it moves):\n";
  for (Direction d : kAllDirections) {
    std::vector<std::string> groups;
    for (const PartSet& g : r.interlocking.movable[index(d)]) groups.push_back("{" + join(names(r, g.members()), ", ") + "}");
    out << "    " << to_string(d) << ": " << (groups.empty() ? "-" : join(groups)) << "\n";
  }
  const auto& plan = r.disassembly;
  out << "  disassembly: " << to_string(plan.status) << " (" << plan.states << " states";
  if (plan.status == DisassemblyStatus::NotFound) out << ", search bound reached";
  if (plan.status == DisassemblyStatus::Deadlocked) out << ", search exhausted";
  out << ")\n";
  for (std::size_t i = 0; i < plan.moves.size(); ++i) {
    const auto& m = plan.moves[i];
    out << "    " << (i + 1) << ". " << join(names(r, m.parts), "+") << " " << to_string(m.direction) << " "
        << (m.distance ? std::to_string(*m.distance) + (*m.distance == 1 ? " cell" : " cells") : std::string("out")) << "\n";
  }
  if (plan.status != DisassemblyStatus::Disassembled && !plan.stuck_parts.empty()) {
    out << "    stuck: " << join(names(r, plan.stuck_parts)) << "\n";
  }
  return out.str();
}

}  // namespace rif::io
