#include "support/paths.hpp"

#include <atomic>
#include <filesystem>

#include <unistd.h>

namespace rif::test {

std::string source_dir() { return RIF_SOURCE_DIR; }
std::string source_path(const std::string& relative) { return std::string(RIF_SOURCE_DIR) + "/" + relative; }
std::string binary_dir() { return RIF_BINARY_DIR; }

std::string scratch_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(RIF_BINARY_DIR) / "test-scratch" /
                       (tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

}  // namespace rif::test
