#include "vtol/common/paths.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace vtol {

namespace fs = std::filesystem;

std::string config_dir() {
  if (const char* env = std::getenv("VTOL_CONFIG_DIR"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside_build = exe.parent_path() / ".." / ".." / "config";
    if (fs::is_directory(beside_build, ec)) return fs::canonical(beside_build, ec).string();
  }
  return "config";
}

std::string config_path(const std::string& relative) {
  const fs::path p(relative);
  std::error_code ec;
  if (p.is_absolute() || fs::exists(p, ec)) return relative;
  const std::string stripped = relative.rfind("config/", 0) == 0 ? relative.substr(7) : relative;
  return (fs::path(config_dir()) / stripped).string();
}

}  // namespace vtol
