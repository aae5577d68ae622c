#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "robot_sim/scene.h"

namespace gazed::poke_eval {

/// The scene types the issue scores active segmentation on.
enum class SceneType {
  kPlain,       ///< four_objects.json's table and person; its four objects (figure 7-1) in turn
  kYellow,      ///< yellow_on_yellow.json: the thesis' hard case
  kCamouflage,  ///< an object the colour of its table
  kClutter,     ///< the same four in turn on a table covered by a cluttered street photograph
  kTen,         ///< ten_objects.json's eleven objects in turn: shared colours, shapes and textures, for recognition
};

const char* SceneTypeName(SceneType type);
/// @throws std::invalid_argument naming the choices for an unknown name.
SceneType ParseSceneType(const std::string& name);

/// One poke's scene and what to strike in it.
struct PokeScene {
  sim::SceneSpec scene;
  std::string target;  ///< an object id of `scene`
};

/// The scene of poke `seed` of `type`: one object on the table (for the scenes of several,
/// each in turn, alone, so the scripted arm's path meets nothing else), moved up to 3 cm
/// and turned at random, so no two pokes see the same view.
/// Deterministic in `seed`. @throws sim::SceneError if a scene file or the clutter photo
/// (libdlib-dev's example image) is missing.
PokeScene MakePokeScene(SceneType type, uint32_t seed);

}  // namespace gazed::poke_eval
