#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gazed::render {

/// A triangle mesh in its object frame O, metres.
///
/// Vertex i has positions[i], normals[i] (unit, outward) and, when uvs is not empty, uvs[i].
/// Every three entries of indices make one triangle, wound counter-clockwise seen from
/// outside the object: the renderer culls back faces, so a triangle seen from behind is
/// not drawn.
///
/// Texture coordinates (u, v) are image coordinates scaled to [0, 1]: u = column / width
/// runs left to right, v = row / height runs top to bottom, so (0, 0) is the top-left
/// corner of the texture image (not OpenGL's bottom-left).
struct Mesh {
  /// Vertex positions in O, metres.
  std::vector<Eigen::Vector3f> positions;
  /// Unit outward vertex normals in O; one per position.
  std::vector<Eigen::Vector3f> normals;
  /// Texture coordinates, one per position, or empty for an untextured mesh.
  std::vector<Eigen::Vector2f> uvs;
  /// Triangle list: indices into positions, three per triangle.
  std::vector<uint32_t> indices;

  /// True if the arrays agree (normals and uvs sized as positions or uvs empty, indices a
  /// multiple of 3 and in range, at least one triangle); else false with the reason.
  bool IsValid(std::string* error) const;
};

/// A box centred on O with faces normal to its axes; `half_extents` > 0 in metres.
///
/// 24 vertices (flat normals), each face mapped onto the whole texture [0, 1]^2. The four
/// side faces stand upright, +z towards the top of the texture, read the right way round
/// from outside (on the +x face, u grows towards +y). The top (+z) and bottom (-z) faces
/// continue the +x face as on an unfolded die: u grows towards +y on both, and the edge
/// shared with the +x face is the bottom of the top face's texture and the top of the
/// bottom face's.
Mesh MakeBox(const Eigen::Vector3f& half_extents);

/// A UV sphere centred on O; `radius` > 0 in metres, `slices` >= 3 around z, `stacks` >= 2
/// from pole to pole.
///
/// Equirectangular texture mapping: u = 0.5 + atan2(y, x) / (2 pi), so the texture's centre
/// column lies on +x and the seam on -x, and u grows eastwards (counter-clockwise about
/// +z, read the right way round from outside); v = polar angle from +z / pi, 0 at the +z
/// pole.
Mesh MakeSphere(float radius, int slices = 32, int stacks = 16);

/// A closed cylinder along z centred on O: `radius` > 0 and `length` > 0 in metres
/// (z from -length/2 to +length/2), `slices` >= 3 around z.
///
/// Side: u as MakeSphere's (centre column on +x), v = (length/2 - z) / length (0 at the top
/// rim). Caps: a planar map of the disc onto [0, 1]^2 oriented as MakeBox's top and bottom
/// faces (u grows towards +y; the +x rim is at the bottom of the top cap's texture).
Mesh MakeCylinder(float radius, float length, int slices = 32);

/// An ellipsoid centred on O with semi-axes `radii` (x, y, z) > 0 in metres, e.g. a head
/// with +x forward (through the face) and +z up; `slices` >= 3, `stacks` >= 2.
///
/// Cylindrical texture mapping around z: u = 0.5 + atan2(y, x) / (2 pi) as MakeSphere's,
/// v = (1 - z / radii.z()) / 2 (linear in height, 0 at the top). A frontal face photo
/// therefore goes in the middle half of the texture's width (u in [0.25, 0.75] covers the
/// front hemisphere x > 0, the face's right ear towards -y at u = 0.25) over its full
/// height; the outer quarters wrap around the back of the head.
Mesh MakeEllipsoid(const Eigen::Vector3f& radii, int slices = 48, int stacks = 24);

}  // namespace gazed::render
