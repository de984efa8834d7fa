#include "rif/pipeline/context.hpp"

#include <algorithm>
#include <cstdlib>
#include <thread>

#include <cxxabi.h>

namespace rif::pipeline {

namespace {

// FNV-1a: a fixed, documented hash. std::hash is not guaranteed to be the same across standard
// libraries (or even runs), which would make "reproducible" depend on the build.
std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

// splitmix64's finaliser: spreads nearby seeds (1, 2, 3, ...) over unrelated values.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

std::string type_name(const std::type_info& type) {
  int status = 0;
  char* demangled = abi::__cxa_demangle(type.name(), nullptr, nullptr, &status);
  std::string out = (status == 0 && demangled) ? demangled : type.name();
  std::free(demangled);
  return out;
}

Context::Context(config::ExperimentConfig config, RunOptions options)
    : config_(std::move(config)), options_(std::move(options)) {
  seed_ = options_.seed.value_or(config_.seed);
  if (options_.threads > 0) {
    threads_ = options_.threads;
  } else {
    threads_ = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
}

std::uint64_t Context::derive_seed(std::string_view stream) const { return mix(seed_ ^ mix(fnv1a(stream))); }

std::mt19937_64 Context::rng(std::string_view stream) const {
  // Feed all 128 bits of (seed, stream hash) through seed_seq rather than seeding with one
  // 64-bit value, so that the engine's whole state depends on both.
  const std::uint64_t h = fnv1a(stream);
  std::seed_seq seq{static_cast<std::uint32_t>(seed_), static_cast<std::uint32_t>(seed_ >> 32),
                    static_cast<std::uint32_t>(h), static_cast<std::uint32_t>(h >> 32)};
  return std::mt19937_64(seq);
}

const Registry& Context::registry() const {
  if (!options_.registry) throw std::logic_error("pipeline context: no plugin registry was given (RunOptions::registry)");
  return *options_.registry;
}

void Context::warn(std::string message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (options_.on_warning) options_.on_warning(message);
  warnings_.push_back(std::move(message));
}

void Context::info(std::string_view message) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (options_.on_info) options_.on_info(message);
}

Progress Context::progress(std::string task, std::optional<std::size_t> total) const {
  return Progress(options_.on_progress, stage_, std::move(task), total);
}

void Context::throw_missing(const std::type_info& type) {
  throw std::logic_error("pipeline context has no artifact of type " + type_name(type) +
                         " (no earlier stage put one)");
}

}  // namespace rif::pipeline
