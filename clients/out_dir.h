#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace gazectl {

/// The --out directory `out`, created if missing, as an absolute path; nullopt (having
/// said why on stderr) if it cannot be made. Called before gazed is asked, so a bad --out
/// fails before anything is done.
std::optional<std::filesystem::path> MakeOutDir(const std::string& out);

/// `bytes` as the file `path`. @throws std::runtime_error naming it.
void WriteFile(const std::filesystem::path& path, const std::string& bytes);

}  // namespace gazectl
