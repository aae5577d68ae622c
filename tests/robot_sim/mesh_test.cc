#include "robot_sim/render/mesh.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace gazed::render {
namespace {

struct Shape {
  std::string name;
  std::function<Mesh()> make;
};

std::vector<Shape> Shapes() {
  return {{"box", [] { return MakeBox({0.1f, 0.2f, 0.3f}); }},
          {"sphere", [] { return MakeSphere(0.25f, 12, 7); }},
          {"cylinder", [] { return MakeCylinder(0.1f, 0.4f, 10); }},
          {"ellipsoid", [] { return MakeEllipsoid({0.09f, 0.075f, 0.12f}, 16, 9); }}};
}

// Every shape is convex and centred on O, so outward means away from O.
TEST(MeshTest, ShapesAreValidClosedOutwardAndWoundCounterClockwise) {
  for (const Shape& shape : Shapes()) {
    SCOPED_TRACE(shape.name);
    const Mesh mesh = shape.make();
    std::string error;
    EXPECT_TRUE(mesh.IsValid(&error)) << error;
    ASSERT_EQ(mesh.uvs.size(), mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      EXPECT_NEAR(mesh.normals[i].norm(), 1, 1e-5);
      EXPECT_GT(mesh.normals[i].dot(mesh.positions[i]), 0) << "vertex " << i;
      EXPECT_TRUE((mesh.uvs[i].array() >= 0).all() && (mesh.uvs[i].array() <= 1).all());
    }
    float area_vector_length = 0;
    Eigen::Vector3f area_vector = Eigen::Vector3f::Zero();  // zero for a closed surface
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
      const Eigen::Vector3f& a = mesh.positions[mesh.indices[t]];
      const Eigen::Vector3f& b = mesh.positions[mesh.indices[t + 1]];
      const Eigen::Vector3f& c = mesh.positions[mesh.indices[t + 2]];
      const Eigen::Vector3f face = (b - a).cross(c - a);
      ASSERT_GT(face.norm(), 0) << "degenerate triangle " << t / 3;
      EXPECT_GT(face.dot(a + b + c), 0) << "triangle " << t / 3 << " wound clockwise";
      area_vector += face;
      area_vector_length += face.norm();
    }
    EXPECT_LT(area_vector.norm(), 1e-5 * area_vector_length);
  }
}

TEST(MeshTest, BoxHasFlatFacesAtItsHalfExtents) {
  const Mesh box = MakeBox({0.1f, 0.2f, 0.3f});
  EXPECT_EQ(box.positions.size(), 24u);
  EXPECT_EQ(box.indices.size(), 36u);
  for (std::size_t i = 0; i < box.positions.size(); ++i) {
    EXPECT_NEAR(box.positions[i].cwiseAbs().x(), 0.1f, 1e-7);
    EXPECT_NEAR(box.positions[i].cwiseAbs().z(), 0.3f, 1e-7);
    EXPECT_NEAR(box.normals[i].cwiseAbs().sum(), 1, 1e-7);  // axis-aligned
  }
}

// Top and bottom faces continue the +x face as an unfolded die: u grows towards +y, the
// +x edge is the bottom of the top face's texture and the top of the bottom face's.
TEST(MeshTest, TopAndBottomTexturesContinueThePlusXFace) {
  auto uv_at = [](const Mesh& mesh, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      if (mesh.positions[i].isApprox(p, 1e-5f) && mesh.normals[i].isApprox(n, 1e-5f)) {
        return mesh.uvs[i];
      }
    }
    ADD_FAILURE() << "no vertex at " << p.transpose() << " with normal " << n.transpose();
    return Eigen::Vector2f(-1, -1);
  };
  const Mesh box = MakeBox({1, 2, 3});
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  EXPECT_EQ(uv_at(box, {1, -2, 3}, up), Eigen::Vector2f(0, 1));
  EXPECT_EQ(uv_at(box, {-1, 2, 3}, up), Eigen::Vector2f(1, 0));
  EXPECT_EQ(uv_at(box, {1, -2, -3}, -up), Eigen::Vector2f(0, 0));
  EXPECT_EQ(uv_at(box, {1, -2, 3}, Eigen::Vector3f::UnitX()), Eigen::Vector2f(0, 0));
  const Mesh cylinder = MakeCylinder(1, 2, 4);
  EXPECT_TRUE(uv_at(cylinder, {1, 0, 1}, up).isApprox(Eigen::Vector2f(0.5f, 1)));
  EXPECT_TRUE(uv_at(cylinder, {0, 1, -1}, -up).isApprox(Eigen::Vector2f(1, 0.5f)));
  EXPECT_TRUE(uv_at(cylinder, {1, 0, 1}, Eigen::Vector3f::UnitX()).isApprox(
      Eigen::Vector2f(0.5f, 0)));
}

// The documented mapping: the texture's centre column lies on +x, u grows towards +y
// there, and v = 0 is the top.
TEST(MeshTest, RoundShapesPutTheTextureCentreOnPlusX) {
  for (const Mesh& mesh : {MakeSphere(1.0f, 8, 4), MakeEllipsoid({1.0f, 2.0f, 3.0f}, 8, 4)}) {
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const Eigen::Vector3f unit = mesh.positions[i].normalized();
      if (unit.isApprox(Eigen::Vector3f::UnitX(), 1e-5f)) {
        EXPECT_NEAR(mesh.uvs[i].x(), 0.5f, 1e-6);
        EXPECT_NEAR(mesh.uvs[i].y(), 0.5f, 1e-6);
      }
      if (unit.isApprox(Eigen::Vector3f::UnitY(), 1e-5f)) {
        EXPECT_NEAR(mesh.uvs[i].x(), 0.75f, 1e-6);
      }
      if (unit.z() > 0.99999f) {
        EXPECT_EQ(mesh.uvs[i].y(), 0);
      }
    }
  }
}

TEST(MeshTest, IsValidExplainsTheFault) {
  Mesh mesh = MakeBox({1, 1, 1});
  std::string error;
  mesh.indices.push_back(0);
  EXPECT_FALSE(mesh.IsValid(&error));
  EXPECT_EQ(error, "37 indices: need a positive multiple of 3 (a triangle list)");
  mesh.indices.back() = 24;
  mesh.indices.insert(mesh.indices.end(), {0, 0});
  EXPECT_FALSE(mesh.IsValid(&error));
  EXPECT_EQ(error, "indices[36] = 24 is out of range for 24 positions");
  mesh = MakeBox({1, 1, 1});
  mesh.normals.pop_back();
  EXPECT_FALSE(mesh.IsValid(&error));
  EXPECT_EQ(error, "23 normals for 24 positions");
}

TEST(MeshTest, MakersRejectBadArguments) {
  try {
    MakeBox({0.1f, 0, 0.1f});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "gazed::render::MakeBox: half_extents must be > 0, got (0.1, 0, 0.1)");
  }
  EXPECT_THROW(MakeSphere(1, 2, 4), std::invalid_argument);
  EXPECT_THROW(MakeCylinder(1, -1), std::invalid_argument);
  EXPECT_THROW(MakeEllipsoid({1, 1, 1}, 8, 1), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::render
