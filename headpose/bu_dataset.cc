#include "headpose/bu_dataset.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace gazed::headpose {

std::vector<std::string> BuSequenceNames() {
  std::vector<std::string> names;
  for (const char* subject : {"jam", "jim", "llm", "ssm", "vam"})
    for (int i = 1; i <= 9; ++i) names.push_back(subject + std::to_string(i));
  return names;
}

std::vector<BuSequence> ListBuSequences(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(dir, error)) throw std::runtime_error("'" + dir + "' is not a directory");
  std::vector<BuSequence> sequences;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (entry.path().extension() != ".avi") continue;
    fs::path truth = entry.path();
    truth.replace_extension(".dat");
    if (!fs::exists(truth)) continue;
    sequences.push_back({entry.path().stem().string(), entry.path().string(), truth.string()});
  }
  if (error) throw std::runtime_error("cannot list '" + dir + "': " + error.message());
  if (sequences.empty())
    throw std::runtime_error("no sequence in '" + dir + "' (expected NAME.avi with NAME.dat beside it)");
  std::sort(sequences.begin(), sequences.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return sequences;
}

std::vector<BuPoseRow> ReadBuTruth(const std::string& path, int frames) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read ground truth '" + path + "'");
  std::vector<BuPoseRow> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    double v[7];
    int count = 0;
    while (count < 7 && fields >> v[count]) ++count;
    if (count < 7 || !std::all_of(v, v + 7, [](double x) { return std::isfinite(x); }))
      throw std::runtime_error(path + ":" + std::to_string(number) +
                               ": expected 7 finite numbers (stamp x y z roll yaw pitch): '" + line + "'");
    rows.push_back({v[0], {v[1], v[2], v[3]}, {-v[5], v[6], -v[4]}});
  }
  if (frames > 0) {
    const auto n = static_cast<size_t>(frames);
    if (rows.size() == n + 1) rows.erase(rows.begin());
    if (rows.size() != n)
      throw std::runtime_error(path + ": " + std::to_string(rows.size()) + " rows for a video of " +
                               std::to_string(frames) + " frames (expected " + std::to_string(frames) + " or " +
                               std::to_string(frames + 1) + ")");
  }
  return rows;
}

void WriteBuTruth(const std::string& path, const std::vector<BuPoseRow>& rows) {
  std::ofstream out(path);
  auto write = [&](const BuPoseRow& r, double stamp) {
    out << std::fixed << std::setprecision(4) << stamp << ' ' << r.position.x() << ' ' << r.position.y() << ' '
        << r.position.z() << ' ' << -r.angles.roll << ' ' << -r.angles.yaw << ' ' << r.angles.pitch << '\n';
  };
  if (!rows.empty()) write(rows.front(), 0);
  for (const BuPoseRow& r : rows) write(r, r.stamp);
  out.close();
  if (!out) throw std::runtime_error("cannot write ground truth '" + path + "' (disk full or not writable?)");
}

}  // namespace gazed::headpose
