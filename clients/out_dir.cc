#include "clients/out_dir.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace gazectl {

namespace fs = std::filesystem;

std::optional<fs::path> MakeOutDir(const std::string& out) {
  std::error_code error;
  fs::create_directories(out, error);
  if (error || !fs::is_directory(out)) {
    std::fprintf(stderr, "gazectl: cannot create the --out directory '%s': %s\n", out.c_str(),
                 error ? error.message().c_str() : "it is not a directory");
    return std::nullopt;
  }
  return fs::absolute(out).lexically_normal();
}

void WriteFile(const fs::path& path, const std::string& bytes) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.close();
  if (!file) throw std::runtime_error("cannot write '" + path.string() + "'");
}

}  // namespace gazectl
