#include "rif/config/diagnostics.hpp"

#include <utility>

#include <yaml-cpp/yaml.h>

namespace rif::config {

namespace {

std::string join_formatted(const std::vector<Diagnostic>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += '\n';
    out += items[i].format();
  }
  return out;
}

}  // namespace

std::string Diagnostic::format() const {
  std::string out;
  if (!mark.file.empty()) {
    out += mark.file;
    if (mark.line > 0) {
      out += ':' + std::to_string(mark.line);
      if (mark.column > 0) out += ':' + std::to_string(mark.column);
    }
    out += ": ";
  }
  if (!path.empty()) out += path + ": ";
  out += message;
  return out;
}

void Diagnostics::error(SourceMark mark, std::string path, std::string message) {
  items_.push_back(Diagnostic{std::move(mark), std::move(path), std::move(message)});
}

void Diagnostics::add(Diagnostic diagnostic) { items_.push_back(std::move(diagnostic)); }

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

std::string Diagnostics::format() const { return join_formatted(items_); }

void Diagnostics::throw_if_any() const {
  if (!items_.empty()) throw ConfigError(items_);
}

ConfigError::ConfigError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_formatted(diagnostics)), diagnostics_(std::move(diagnostics)) {}

SourceMark mark_of(const YAML::Node& node, const std::string& file) {
  SourceMark mark{file, 0, 0};
  // Mark() throws on a zombie node (the result of looking up a missing key), so ask first.
  if (!node.IsDefined()) return mark;
  const YAML::Mark m = node.Mark();
  if (m.is_null() || m.line < 0) return mark;
  mark.line = m.line + 1;
  mark.column = m.column >= 0 ? m.column + 1 : 0;
  return mark;
}

}  // namespace rif::config
