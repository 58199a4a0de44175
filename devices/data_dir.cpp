#include "devices/data_dir.h"

#include <cstdlib>
#include <system_error>

namespace bath {

std::filesystem::path executableDir() {
  std::error_code ec;
  // /proc/self/exe names the binary itself even when it was started through a symbolic link.
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  return exe.parent_path();
}

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("BATH_DATA_DIR"); env && *env) return env;
  const std::filesystem::path exe_dir = executableDir();
  // Without /proc the layout cannot be found; a relative path at least names what was looked for.
  if (exe_dir.empty()) return std::filesystem::path("share") / "bathassist";
  return (exe_dir.parent_path() / "share" / "bathassist").lexically_normal();
}

}  // namespace bath
