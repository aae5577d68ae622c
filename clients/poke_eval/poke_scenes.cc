#include "clients/poke_eval/poke_scenes.h"

#include <filesystem>
#include <random>
#include <stdexcept>

#include "common/units.h"

namespace gazed::poke_eval {
namespace {

// A street photograph with cars and people: real clutter under the objects.
constexpr const char* kClutterPhoto = "/usr/share/doc/libdlib19.1/examples/mmod_cars_test_image.jpg";

std::string SceneFile(const char* name) { return std::string(GAZED_SCENE_DIR) + "/" + name; }

}  // namespace

const char* SceneTypeName(SceneType type) {
  switch (type) {
    case SceneType::kPlain: return "plain";
    case SceneType::kYellow: return "yellow";
    case SceneType::kCamouflage: return "camouflage";
    case SceneType::kClutter: return "clutter";
    case SceneType::kTen: return "ten";
  }
  return "?";
}

SceneType ParseSceneType(const std::string& name) {
  for (SceneType t : {SceneType::kPlain, SceneType::kYellow, SceneType::kCamouflage, SceneType::kClutter, SceneType::kTen}) {
    if (name == SceneTypeName(t)) return t;
  }
  throw std::invalid_argument("unknown scene type '" + name + "' (plain, yellow, camouflage, clutter, ten)");
}

PokeScene MakePokeScene(SceneType type, uint32_t seed) {
  PokeScene out;
  switch (type) {
    case SceneType::kPlain:
    case SceneType::kClutter:
      out.scene = sim::LoadScene(SceneFile("four_objects.json"));
      break;
    case SceneType::kYellow:
      out.scene = sim::LoadScene(SceneFile("yellow_on_yellow.json"));
      break;
    case SceneType::kTen:
      out.scene = sim::LoadScene(SceneFile("ten_objects.json"));
      break;
    case SceneType::kCamouflage: {
      out.scene = sim::LoadScene(SceneFile("yellow_on_yellow.json"));
      out.scene.table.rgb = {0.35f, 0.45f, 0.40f};
      out.scene.objects[0].rgb = out.scene.table.rgb;  // a grey-green cube on a grey-green table: only shading tells it
      break;
    }
  }
  if (type == SceneType::kClutter) {
    if (!std::filesystem::exists(kClutterPhoto)) {
      throw sim::SceneError(std::string("the clutter photo ") + kClutterPhoto + " is missing (apt-get install libdlib-dev)");
    }
    out.scene.table.texture = kClutterPhoto;
  }
  std::mt19937 random(seed);
  sim::ObjectSpec target = out.scene.objects[seed % out.scene.objects.size()];
  std::uniform_real_distribution<double> jitter(-0.03, 0.03), yaw(-Rad(180), Rad(180));
  target.position_xy += Eigen::Vector2d(jitter(random), jitter(random));
  target.yaw_rad = yaw(random);
  out.target = target.id;
  out.scene.objects = {target};
  return out;
}

}  // namespace gazed::poke_eval
