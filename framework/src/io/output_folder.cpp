#include "rif/io/output_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace rif::io {

namespace fs = std::filesystem;

namespace {

// run.json is a few kilobytes; a larger file is not one rif wrote.
constexpr std::uintmax_t kMaxRunJsonBytes = 16u << 20;

// `p` without "." / ".." and without a trailing separator ("out/" names the folder out).
fs::path without_trailing_separator(fs::path p) {
  p = p.lexically_normal();
  while (!p.has_filename() && p.has_relative_path()) p = p.parent_path();
  return p;
}

// Whether `inner` is `outer` or lies below it (both absolute and normal).
bool is_within(const fs::path& inner, const fs::path& outer) {
  return std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end()).first == outer.end();
}

std::optional<fs::path> canonical_or_none(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::canonical(p, ec);
  if (ec) return std::nullopt;
  return c;
}

// Why the existing `dir` may not be replaced by a run's output, or "" when it may.
std::string why_not_replaceable(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (ec || !fs::exists(st)) return "";
  if (!fs::is_directory(st)) return "exists and is not a folder";
  if (fs::is_empty(dir, ec) && !ec) return "";
  if (written_by_rif(dir)) return "";
  return "is a folder that rif did not write (it has no run.json of rif's), so replacing it could delete files "
         "of yours; name a new folder, or an empty one";
}

// The nearest folder at or above `p` that exists, or nothing.
std::optional<fs::path> nearest_existing(fs::path p) {
  std::error_code ec;
  while (!fs::exists(p, ec)) {
    if (!p.has_relative_path()) return std::nullopt;
    p = p.parent_path();
  }
  return p;
}

// What is wrong with writing the folder `target`, or "".
std::string why_refused(const fs::path& target, const std::string& config_path) {
  if (!target.has_relative_path()) return "is the root folder; name a folder of its own for the output";
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (!ec) {
    const fs::path here = canonical_or_none(cwd).value_or(cwd);
    if (here == target) return "is the current folder; name a folder of its own for the output (e.g. -o out)";
    if (is_within(here, target)) return "holds the current folder; name a folder of its own for the output";
  }
  if (const auto config = canonical_or_none(fs::absolute(config_path, ec))) {
    if (is_within(config->parent_path(), target)) return "holds the config " + config_path + "; name a folder of its own for the output";
  }
  if (std::string why = why_not_replaceable(target); !why.empty()) return why;
  fs::path failed = target;
  failed += ".failed";
  if (std::string why = why_not_replaceable(failed); !why.empty()) {
    return "a failed check would keep the output in " + failed.string() + ", which " + why;
  }
  const auto base = nearest_existing(target.parent_path());
  if (!base) return "no folder above it exists";
  if (!fs::is_directory(*base, ec)) return "cannot be made: " + base->string() + " is not a folder";
  if (::access(base->c_str(), W_OK | X_OK) != 0) return "cannot be written: " + base->string() + ": " + std::strerror(errno);
  return "";
}

// The pid of a folder named `stem + tag + PID` or `stem + tag + PID-N`, or -1.
long pid_in_name(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return -1;
  long pid = 0;
  std::size_t i = prefix.size();
  for (; i < name.size() && name[i] >= '0' && name[i] <= '9'; ++i) {
    pid = pid * 10 + (name[i] - '0');
    if (pid > 1'000'000'000) return -1;
  }
  if (i == prefix.size()) return -1;
  if (i < name.size()) {
    if (name[i] != '-' || i + 1 == name.size()) return -1;
    for (++i; i < name.size(); ++i)
      if (name[i] < '0' || name[i] > '9') return -1;
  }
  return pid;
}

std::string command_name(const std::string& pid) {
  std::ifstream in("/proc/" + pid + "/comm");
  std::string name;
  std::getline(in, name);
  return name;
}

// Whether the run that named a folder with `pid` may still be writing it: the process exists
// and, where /proc tells, runs the same program as this one (a pid reused by another program
// does not keep a dead run's folder alive).
bool run_alive(long pid) {
  if (pid == static_cast<long>(::getpid())) return true;
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return false;
  const std::string theirs = command_name(std::to_string(pid));
  const std::string ours = command_name("self");
  return theirs.empty() || ours.empty() || theirs == ours;
}

void remove_all_retrying(const fs::path& dir) noexcept {
  // A stage still writing (from another thread) can add a file while the folder is removed.
  for (int attempt = 0; attempt < 5; ++attempt) {
    std::error_code ec;
    fs::remove_all(dir, ec);
    if (!ec && !fs::exists(fs::symlink_status(dir, ec))) return;
  }
}

std::string with_suffix(const fs::path& p, const std::string& suffix) {
  fs::path out = p;
  out += suffix;
  return out.string();
}

}  // namespace

bool written_by_rif(const fs::path& dir) {
  const fs::path run = dir / "run.json";
  std::error_code ec;
  if (!fs::is_regular_file(run, ec)) return false;
  const std::uintmax_t size = fs::file_size(run, ec);
  if (ec || size > kMaxRunJsonBytes) return false;
  std::ifstream in(run, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (!j.is_object()) return false;
  const auto format = j.find("format");
  return format != j.end() && format->is_string() && format->get<std::string>().rfind("rif-run/", 0) == 0;
}

std::optional<fs::path> resolve_output_folder(const std::string& out, const std::string& config_path,
                                              config::Diagnostics& diags) {
  const config::SourceMark mark{out, 0, 0};
  if (out.empty()) {
    diags.error(mark, "-o", "the output folder must not be empty");
    return std::nullopt;
  }
  std::error_code ec;
  fs::path target = fs::absolute(out, ec);
  if (!ec) target = fs::weakly_canonical(target, ec);
  if (ec) {
    diags.error(mark, "-o", "cannot resolve the output folder: " + ec.message());
    return std::nullopt;
  }
  target = without_trailing_separator(target);
  if (const std::string why = why_refused(target, config_path); !why.empty()) {
    diags.error(mark, "-o", (target.string() == out ? "" : target.string() + " ") + why);
    return std::nullopt;
  }
  return target;
}

std::vector<std::string> clean_stale_staging(const fs::path& target) {
  std::vector<std::string> done;
  const fs::path dir = target.parent_path();
  const std::string name = target.filename().string();
  std::error_code ec;
  if (name.empty() || !fs::is_directory(dir, ec)) return done;
  std::vector<std::pair<fs::path, bool>> stale;  // (folder, is an old output left aside)
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    const long partial = pid_in_name(entry, name + ".partial-");
    const long old = pid_in_name(entry, name + ".old-");
    const long pid = partial >= 0 ? partial : old;
    if (pid < 0 || run_alive(pid) || !it->is_directory(ec)) continue;
    stale.emplace_back(it->path(), old >= 0);
  }
  for (const auto& [path, is_old] : stale) {
    if (is_old && !fs::exists(fs::symlink_status(target, ec))) {
      fs::rename(path, target, ec);
      if (!ec) {
        done.push_back("restored " + target.string() + " from " + path.string() + ", left aside by a run that was killed");
        continue;
      }
    }
    remove_all_retrying(path);
    done.push_back("removed " + path.string() + ", left by a run that was killed");
  }
  return done;
}

void replace_folder(const fs::path& fresh, const fs::path& target, const fs::path& aside,
                    const ReplaceOptions& options) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target, ec))) {
    fs::rename(fresh, target, ec);
    if (ec) throw std::runtime_error("cannot rename " + fresh.string() + " to " + target.string() + ": " + ec.message());
    return;
  }
  if (options.allow_exchange) {
    // One step: OUT names the old output until the instant it names the new one.
    if (::renameat2(AT_FDCWD, fresh.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
      remove_all_retrying(fresh);
      return;
    }
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP && errno != EPERM)
      throw std::runtime_error("cannot exchange " + fresh.string() + " and " + target.string() + ": " + std::strerror(errno));
  }
  fs::rename(target, aside, ec);
  if (ec) throw std::runtime_error("cannot rename " + target.string() + " to " + aside.string() + ": " + ec.message());
  if (options.between_renames) options.between_renames();
  fs::rename(fresh, target, ec);
  if (ec) {
    std::error_code back;
    fs::rename(aside, target, back);
    throw std::runtime_error("cannot rename " + fresh.string() + " to " + target.string() + ": " + ec.message());
  }
  remove_all_retrying(aside);
}

OutputFolder::OutputFolder(fs::path target) : target_(std::move(target)) {
  cleaned_ = clean_stale_staging(target_);
  for (std::string& s : clean_stale_staging(with_suffix(target_, ".failed"))) cleaned_.push_back(std::move(s));
  const config::SourceMark mark{target_.string(), 0, 0};
  std::error_code ec;
  fs::create_directories(target_.parent_path(), ec);
  if (ec) {
    config::Diagnostics diags;
    diags.error(mark, "-o", "cannot create " + target_.parent_path().string() + ": " + ec.message());
    diags.throw_if_any();
  }
  const std::string base = with_suffix(target_, ".partial-" + std::to_string(::getpid()));
  for (int n = 0;; ++n) {
    staging_ = n == 0 ? fs::path(base) : fs::path(base + "-" + std::to_string(n));
    if (fs::create_directory(staging_, ec) && !ec) return;
    if (ec || n > 1000) {
      config::Diagnostics diags;
      diags.error(mark, "-o", "cannot create the staging folder " + staging_.string() + ": " +
                                  (ec ? ec.message() : std::string("too many exist")));
      diags.throw_if_any();
    }
  }
}

OutputFolder::~OutputFolder() { discard(); }

void OutputFolder::commit(const ReplaceOptions& options) { commit_as(target_, options); }

void OutputFolder::commit_as(const fs::path& other, const ReplaceOptions& options) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (done_) throw std::logic_error("the staging folder " + staging_.string() + " was already committed or removed");
  replace_folder(staging_, other, with_suffix(other, ".old-" + std::to_string(::getpid())), options);
  done_ = true;
}

void OutputFolder::discard() noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  if (done_) return;
  remove_all_retrying(staging_);
  done_ = true;
}

}  // namespace rif::io
