#include "robot_sim/render/mesh.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

namespace gazed::render {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

void Require(bool condition, const char* function, const std::string& what) {
  if (!condition) {
    throw std::invalid_argument(std::string("gazed::render::") + function + ": " + what);
  }
}

std::string Text(const Eigen::Vector3f& v) {
  std::ostringstream out;
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

uint32_t AddVertex(Mesh* mesh, const Eigen::Vector3f& p, const Eigen::Vector3f& n,
                   const Eigen::Vector2f& uv) {
  mesh->positions.push_back(p);
  mesh->normals.push_back(n.normalized());
  mesh->uvs.push_back(uv);
  return static_cast<uint32_t>(mesh->positions.size() - 1);
}

void AddTriangle(Mesh* mesh, uint32_t a, uint32_t b, uint32_t c) {
  mesh->indices.insert(mesh->indices.end(), {a, b, c});
}

// A latitude-longitude grid: row i at polar angle theta = pi i / stacks from +z, column j
// at azimuth phi = -pi + 2 pi j / slices (column 0 and column `slices` coincide on -x, the
// texture seam). `vertex` fills in position, normal and uv for (theta, phi, i, j).
using GridVertex = std::function<void(float theta, float phi, int i, int j,
                                      Eigen::Vector3f* p, Eigen::Vector3f* n,
                                      Eigen::Vector2f* uv)>;

Mesh MakeLatitudeLongitudeGrid(int slices, int stacks, const GridVertex& vertex) {
  Mesh mesh;
  const int columns = slices + 1;
  for (int i = 0; i <= stacks; ++i) {
    for (int j = 0; j <= slices; ++j) {
      const float theta = kPi * static_cast<float>(i) / static_cast<float>(stacks);
      const float phi = -kPi + 2 * kPi * static_cast<float>(j) / static_cast<float>(slices);
      Eigen::Vector3f p, n;
      Eigen::Vector2f uv;
      vertex(theta, phi, i, j, &p, &n, &uv);
      AddVertex(&mesh, p, n, uv);
    }
  }
  // Seen from outside, column j+1 is to the right of column j and row i+1 below row i.
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto top_left = static_cast<uint32_t>(i * columns + j);
      const auto bottom_left = static_cast<uint32_t>((i + 1) * columns + j);
      if (i != stacks - 1) AddTriangle(&mesh, bottom_left, bottom_left + 1, top_left + 1);
      if (i != 0) AddTriangle(&mesh, bottom_left, top_left + 1, top_left);
    }
  }
  return mesh;
}

}  // namespace

bool Mesh::IsValid(std::string* error) const {
  std::ostringstream why;
  if (normals.size() != positions.size()) {
    why << normals.size() << " normals for " << positions.size() << " positions";
  } else if (!uvs.empty() && uvs.size() != positions.size()) {
    why << uvs.size() << " uvs for " << positions.size() << " positions (give one per "
        << "position, or none)";
  } else if (indices.empty() || indices.size() % 3 != 0) {
    why << indices.size() << " indices: need a positive multiple of 3 (a triangle list)";
  } else {
    for (std::size_t k = 0; k < indices.size(); ++k) {
      if (indices[k] >= positions.size()) {
        why << "indices[" << k << "] = " << indices[k] << " is out of range for "
            << positions.size() << " positions";
        break;
      }
    }
  }
  const std::string text = why.str();
  if (error != nullptr) *error = text;
  return text.empty();
}

Mesh MakeBox(const Eigen::Vector3f& half_extents) {
  Require((half_extents.array() > 0).all(), "MakeBox",
          "half_extents must be > 0, got " + Text(half_extents));
  // Each face: outward normal n, texture-up t, texture-right r = t x n.
  const Eigen::Vector3f x = Eigen::Vector3f::UnitX(), y = Eigen::Vector3f::UnitY(),
                        z = Eigen::Vector3f::UnitZ();
  const std::pair<Eigen::Vector3f, Eigen::Vector3f> faces[] = {
      {x, z}, {-x, z}, {y, z}, {-y, z}, {z, -x}, {-z, x}};
  Mesh mesh;
  for (const auto& face : faces) {
    const Eigen::Vector3f &n = face.first, &t = face.second, r = t.cross(n);
    auto corner = [&](float s, float q) {  // s, q in {-1, 1}: along r and t
      const Eigen::Vector3f p = (n + s * r + q * t).cwiseProduct(half_extents);
      return AddVertex(&mesh, p, n, Eigen::Vector2f((s + 1) / 2, (1 - q) / 2));
    };
    const uint32_t bottom_left = corner(-1, -1), bottom_right = corner(1, -1),
                   top_right = corner(1, 1), top_left = corner(-1, 1);
    AddTriangle(&mesh, bottom_left, bottom_right, top_right);
    AddTriangle(&mesh, bottom_left, top_right, top_left);
  }
  return mesh;
}

Mesh MakeSphere(float radius, int slices, int stacks) {
  Require(radius > 0 && slices >= 3 && stacks >= 2, "MakeSphere",
          "need radius > 0, slices >= 3, stacks >= 2; got radius " + std::to_string(radius) +
              ", slices " + std::to_string(slices) + ", stacks " + std::to_string(stacks));
  return MakeLatitudeLongitudeGrid(
      slices, stacks,
      [&](float theta, float phi, int i, int j, Eigen::Vector3f* p, Eigen::Vector3f* n,
          Eigen::Vector2f* uv) {
        *n = Eigen::Vector3f(std::sin(theta) * std::cos(phi),
                             std::sin(theta) * std::sin(phi), std::cos(theta));
        *p = radius * *n;
        *uv = Eigen::Vector2f(static_cast<float>(j) / static_cast<float>(slices),
                              static_cast<float>(i) / static_cast<float>(stacks));
      });
}

Mesh MakeEllipsoid(const Eigen::Vector3f& radii, int slices, int stacks) {
  Require((radii.array() > 0).all() && slices >= 3 && stacks >= 2, "MakeEllipsoid",
          "need radii > 0, slices >= 3, stacks >= 2; got radii " + Text(radii) +
              ", slices " + std::to_string(slices) + ", stacks " + std::to_string(stacks));
  return MakeLatitudeLongitudeGrid(
      slices, stacks,
      [&](float theta, float phi, int, int j, Eigen::Vector3f* p, Eigen::Vector3f* n,
          Eigen::Vector2f* uv) {
        const Eigen::Vector3f unit(std::sin(theta) * std::cos(phi),
                                   std::sin(theta) * std::sin(phi), std::cos(theta));
        *p = unit.cwiseProduct(radii);
        *n = unit.cwiseQuotient(radii);  // gradient of the implicit surface
        *uv = Eigen::Vector2f(static_cast<float>(j) / static_cast<float>(slices),
                              (1 - std::cos(theta)) / 2);
      });
}

Mesh MakeCylinder(float radius, float length, int slices) {
  Require(radius > 0 && length > 0 && slices >= 3, "MakeCylinder",
          "need radius > 0, length > 0, slices >= 3; got radius " + std::to_string(radius) +
              ", length " + std::to_string(length) + ", slices " + std::to_string(slices));
  Mesh mesh;
  const float half = length / 2;
  auto ring = [&](int j) {
    const float phi = -kPi + 2 * kPi * static_cast<float>(j) / static_cast<float>(slices);
    return Eigen::Vector2f(std::cos(phi), std::sin(phi));
  };
  // Side: a top and a bottom vertex per column j = 0 .. slices (the last on the seam).
  const auto side = static_cast<uint32_t>(mesh.positions.size());
  for (int j = 0; j <= slices; ++j) {
    const Eigen::Vector2f c = ring(j);
    const float u = static_cast<float>(j) / static_cast<float>(slices);
    for (const float z : {half, -half}) {
      AddVertex(&mesh, Eigen::Vector3f(radius * c.x(), radius * c.y(), z),
                Eigen::Vector3f(c.x(), c.y(), 0), Eigen::Vector2f(u, z > 0 ? 0 : 1));
    }
  }
  for (uint32_t j = 0; j < static_cast<uint32_t>(slices); ++j) {
    const uint32_t top_left = side + 2 * j, bottom_left = top_left + 1;
    AddTriangle(&mesh, bottom_left, bottom_left + 2, top_left + 2);
    AddTriangle(&mesh, bottom_left, top_left + 2, top_left);
  }
  for (const float sign : {1.0f, -1.0f}) {  // caps: +z, then -z; a centre and a ring
    const Eigen::Vector3f n(0, 0, sign);
    auto cap = [&](const Eigen::Vector2f& c) {  // c: unit disc coordinates (x, y)
      return AddVertex(&mesh, Eigen::Vector3f(radius * c.x(), radius * c.y(), sign * half),
                       n, Eigen::Vector2f((1 + c.y()) / 2, (1 + sign * c.x()) / 2));
    };
    const uint32_t centre = cap(Eigen::Vector2f::Zero());
    for (int j = 0; j <= slices; ++j) cap(ring(j));
    for (uint32_t j = 0; j < static_cast<uint32_t>(slices); ++j) {
      const uint32_t a = centre + 1 + j, b = a + 1;
      if (sign > 0) AddTriangle(&mesh, centre, a, b);
      else AddTriangle(&mesh, centre, b, a);
    }
  }
  return mesh;
}

}  // namespace gazed::render
