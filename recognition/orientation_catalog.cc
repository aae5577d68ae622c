#include "recognition/orientation_catalog.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

namespace gazed::recognition {
namespace {

constexpr char kMagic[8] = {'G', 'Z', 'O', 'C', 'A', 'T', '0', '1'};
constexpr size_t kEntryBytes = sizeof(uint32_t) + 2 * sizeof(double);
constexpr size_t kBlobBytes = sizeof(kMagic) + sizeof(int64_t) + kAppearances * kEntryBytes + sizeof(uint64_t);

uint64_t Fnv1a(const char* data, size_t size) {
  uint64_t hash = 14695981039346656037ull;
  for (size_t i = 0; i < size; ++i) hash = (hash ^ static_cast<unsigned char>(data[i])) * 1099511628211ull;
  return hash;
}

template <typename T>
void Put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

template <typename T>
T Get(const std::string& in, size_t& at) {
  T value;
  std::memcpy(&value, in.data() + at, sizeof(T));
  at += sizeof(T);
  return value;
}

OrientationEntry EntryOf(double c, double s, double n, double weight) {
  const double resultant = std::hypot(c, s) / n;
  double angle = 0.5 * std::atan2(s, c);
  if (angle < 0) angle += std::numbers::pi;
  return {static_cast<float>(angle), static_cast<float>(weight * resultant * n / (n + 1))};
}

}  // namespace

OrientationCatalog::OrientationCatalog() : count_(kAppearances, 0), cos2_(kAppearances, 0), sin2_(kAppearances, 0) {}

void OrientationCatalog::Add(PatchCode code, double angle_rad) {
  if (!std::isfinite(angle_rad)) throw std::invalid_argument("OrientationCatalog::Add: the angle is not finite");
  ++samples_;
  // The 16 symmetric variants: turns add pi/2, a mirror takes a to pi - a, inversion keeps a.
  for (int mirror = 0; mirror < 2; ++mirror) {
    PatchCode c = mirror ? Mirrored(code) : code;
    double a = mirror ? std::numbers::pi - angle_rad : angle_rad;
    for (int turn = 0; turn < 4; ++turn, c = Rotated(c), a += std::numbers::pi / 2) {
      for (const PatchCode v : {c, Inverted(c)}) {
        ++count_[v];
        cos2_[v] += std::cos(2 * a);
        sin2_[v] += std::sin(2 * a);
      }
    }
  }
}

CatalogCoverage OrientationCatalog::Coverage() const {
  CatalogCoverage coverage;
  for (int code = 0; code < kAppearances; ++code) {
    if (count_[code] > 0) {
      ++coverage.seen;
      continue;
    }
    for (int bit = 0; bit < kPatchSide * kPatchSide; ++bit) {
      if (count_[code ^ (1 << bit)] > 0) {
        ++coverage.within_one;
        break;
      }
    }
  }
  return coverage;
}

std::vector<OrientationEntry> OrientationCatalog::Table() const {
  std::vector<OrientationEntry> table(kAppearances);
  for (int code = 0; code < kAppearances; ++code) {
    if (count_[code] > 0) {
      table[code] = EntryOf(cos2_[code], sin2_[code], count_[code], 1.0);
      continue;
    }
    double c = 0, s = 0, n = 0;
    for (int bit = 0; bit < kPatchSide * kPatchSide; ++bit) {
      const int neighbour = code ^ (1 << bit);
      c += cos2_[neighbour];
      s += sin2_[neighbour];
      n += count_[neighbour];
    }
    if (n > 0) table[code] = EntryOf(c, s, n, 0.5);
  }
  return table;
}

std::string OrientationCatalog::Serialise() const {
  std::string out(kMagic, sizeof(kMagic));
  out.reserve(kBlobBytes);
  Put(out, samples_);
  for (int code = 0; code < kAppearances; ++code) {
    Put(out, count_[code]);
    Put(out, cos2_[code]);
    Put(out, sin2_[code]);
  }
  Put(out, Fnv1a(out.data(), out.size()));
  return out;
}

OrientationCatalog OrientationCatalog::Deserialise(const std::string& bytes) {
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    throw std::runtime_error("not an orientation catalog (its header is missing or of another format)");
  }
  if (bytes.size() != kBlobBytes) {
    throw std::runtime_error("orientation catalog of " + std::to_string(bytes.size()) + " bytes, not " +
                             std::to_string(kBlobBytes) + ": truncated or padded");
  }
  size_t at = kBlobBytes - sizeof(uint64_t);
  if (Get<uint64_t>(bytes, at) != Fnv1a(bytes.data(), kBlobBytes - sizeof(uint64_t))) {
    throw std::runtime_error("orientation catalog is corrupt: its checksum does not match");
  }
  OrientationCatalog catalog;
  at = sizeof(kMagic);
  catalog.samples_ = Get<int64_t>(bytes, at);
  for (int code = 0; code < kAppearances; ++code) {
    catalog.count_[code] = Get<uint32_t>(bytes, at);
    catalog.cos2_[code] = Get<double>(bytes, at);
    catalog.sin2_[code] = Get<double>(bytes, at);
  }
  return catalog;
}

}  // namespace gazed::recognition
