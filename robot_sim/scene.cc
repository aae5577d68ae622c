#include "robot_sim/scene.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/units.h"

namespace gazed::sim {
namespace {

using nlohmann::json;

struct Reader {
  std::string origin;

  [[noreturn]] void Fail(const std::string& where, const std::string& what) const {
    throw SceneError(origin + ": " + where + ": " + what);
  }

  double Number(const json& node, const std::string& key, const std::string& where,
                double fallback) const {
    if (!node.contains(key)) return fallback;
    const json& value = node.at(key);
    if (!value.is_number() || !std::isfinite(value.get<double>())) {
      Fail(where + "." + key, "must be a finite number, got " + value.dump());
    }
    return value.get<double>();
  }

  double Positive(const json& node, const std::string& key, const std::string& where,
                  double fallback) const {
    const double value = Number(node, key, where, fallback);
    if (value <= 0) Fail(where + "." + key, "must be positive, got " + std::to_string(value));
    return value;
  }

  template <int N>
  Eigen::Matrix<double, N, 1> Vector(const json& node, const std::string& key,
                                     const std::string& where,
                                     const Eigen::Matrix<double, N, 1>& fallback) const {
    if (!node.contains(key)) return fallback;
    const json& value = node.at(key);
    if (!value.is_array() || value.size() != N) {
      Fail(where + "." + key, "must be an array of " + std::to_string(N) + " numbers, got " + value.dump());
    }
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) {
      if (!value[i].is_number() || !std::isfinite(value[i].get<double>())) {
        Fail(where + "." + key, "must hold finite numbers, got " + value.dump());
      }
      out[i] = value[i].get<double>();
    }
    return out;
  }

  Eigen::Vector3f Colour(const json& node, const std::string& where, const Eigen::Vector3f& fallback) const {
    const Eigen::Vector3d rgb = Vector<3>(node, "rgb", where, fallback.cast<double>());
    if ((rgb.array() < 0).any() || (rgb.array() > 1).any()) {
      Fail(where + ".rgb", "colour components must be in [0, 1]");
    }
    return rgb.cast<float>();
  }

  std::string String(const json& node, const std::string& key, const std::string& where,
                     const std::string& fallback) const {
    if (!node.contains(key)) return fallback;
    if (!node.at(key).is_string()) Fail(where + "." + key, "must be a string");
    return node.at(key).get<std::string>();
  }
};

ObjectKind ParseKind(const Reader& reader, const std::string& text, const std::string& where) {
  for (ObjectKind kind : {ObjectKind::kCube, ObjectKind::kCar, ObjectKind::kBottle, ObjectKind::kBall}) {
    if (text == ObjectKindName(kind)) return kind;
  }
  reader.Fail(where + ".kind", "'" + text + "' is not cube, car, bottle or ball");
}

Eigen::Vector3d DefaultSize(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kCube: return {0.06, 0.06, 0.06};
    case ObjectKind::kCar: return {0.12, 0.06, 0.05};
    case ObjectKind::kBottle: return {0.18, 0.07, 0.07};
    case ObjectKind::kBall: return {0.07, 0.07, 0.07};
  }
  return {0.06, 0.06, 0.06};
}

// person.pokes, once the objects they name are known.
void ParsePersonPokes(const Reader& reader, const json& person, SceneSpec* scene) {
  const json pokes = person.value("pokes", json::array());
  if (!pokes.is_array()) reader.Fail("person.pokes", "must be an array");
  double last_s = 0;
  for (size_t i = 0; i < pokes.size(); ++i) {
    const std::string where = "person.pokes[" + std::to_string(i) + "]";
    PersonPokeSpec poke;
    poke.object = reader.String(pokes[i], "object", where, "");
    const bool known = std::any_of(scene->objects.begin(), scene->objects.end(),
                                   [&](const ObjectSpec& object) { return object.id == poke.object; });
    if (!known) reader.Fail(where + ".object", "'" + poke.object + "' is not an object of the scene");
    poke.at_s = reader.Number(pokes[i], "at_s", where, 0);
    if (poke.at_s < last_s) reader.Fail(where + ".at_s", "pokes must be in time order, from 0");
    last_s = poke.at_s;
    poke.direction_deg = reader.Number(pokes[i], "direction_deg", where, poke.direction_deg);
    scene->person.pokes.push_back(poke);
  }
}

}  // namespace

const char* ObjectKindName(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kCube: return "cube";
    case ObjectKind::kCar: return "car";
    case ObjectKind::kBottle: return "bottle";
    case ObjectKind::kBall: return "ball";
  }
  return "?";
}

SceneSpec ParseScene(const std::string& json_text, const std::string& origin) {
  const Reader reader{origin};
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::parse_error& error) {
    throw SceneError(origin + ": not valid JSON: " + error.what());
  }
  if (!root.is_object()) reader.Fail("scene", "must be a JSON object");
  SceneSpec scene;
  if (root.contains("table")) {
    const json& table = root.at("table");
    scene.table.height_m = reader.Positive(table, "height", "table", scene.table.height_m);
    scene.table.x_range = reader.Vector<2>(table, "x_range", "table", scene.table.x_range);
    if (scene.table.x_range[1] <= scene.table.x_range[0]) {
      reader.Fail("table.x_range", "far edge must be beyond the near edge");
    }
    scene.table.half_width_m = reader.Positive(table, "half_width", "table", scene.table.half_width_m);
    scene.table.rgb = reader.Colour(table, "table", scene.table.rgb);
    scene.table.texture = reader.String(table, "texture", "table", "");
  }
  scene.friction = reader.Positive(root, "friction", "scene", scene.friction);
  if (root.contains("person")) {
    const json& node = root.at("person");
    PersonSpec& person = scene.person;
    person.present = true;
    person.head_position = reader.Vector<3>(node, "head_position", "person", person.head_position);
    person.head_radii = reader.Vector<3>(node, "head_radii", "person", person.head_radii);
    if ((person.head_radii.array() <= 0).any()) reader.Fail("person.head_radii", "must be positive");
    person.face = reader.String(node, "face", "person", "");
    if (!person.face.empty()) {
      try {
        person.face_photo = render::FindFace(render::LoadFaceCatalogue(render::DefaultFaceCatalogue()), person.face,
                                             render::DefaultFacesDir());
      } catch (const std::runtime_error& e) {
        reader.Fail("person.face", e.what());
      }
    }
    person.rotation_amplitude_deg =
        reader.Vector<3>(node, "rotation_amplitude_deg", "person", person.rotation_amplitude_deg);
    person.translation_amplitude_m =
        reader.Vector<3>(node, "translation_amplitude_m", "person", person.translation_amplitude_m);
    person.period_s = reader.Positive(node, "period_s", "person", person.period_s);
  }
  std::set<std::string> ids;
  const json objects = root.value("objects", json::array());
  if (!objects.is_array()) reader.Fail("objects", "must be an array");
  for (size_t i = 0; i < objects.size(); ++i) {
    const json& node = objects[i];
    const std::string where = "objects[" + std::to_string(i) + "]";
    ObjectSpec object;
    object.id = reader.String(node, "id", where, "");
    if (object.id.empty()) reader.Fail(where + ".id", "every object needs a non-empty id");
    if (!ids.insert(object.id).second) reader.Fail(where + ".id", "'" + object.id + "' is used twice");
    object.kind = ParseKind(reader, reader.String(node, "kind", where, "cube"), where);
    object.size = reader.Vector<3>(node, "size", where, DefaultSize(object.kind));
    if ((object.size.array() <= 0).any()) reader.Fail(where + ".size", "sizes must be positive");
    object.mass_kg = reader.Positive(node, "mass", where, object.mass_kg);
    object.position_xy = reader.Vector<2>(node, "position", where, object.position_xy);
    object.yaw_rad = Rad(reader.Number(node, "yaw_deg", where, 0));
    object.rgb = reader.Colour(node, where, object.rgb);
    object.texture = reader.String(node, "texture", where, "");
    const auto& xy = object.position_xy;
    if (xy.x() < scene.table.x_range[0] || xy.x() > scene.table.x_range[1] ||
        std::abs(xy.y()) > scene.table.half_width_m) {
      reader.Fail(where + ".position", "must be on the table");
    }
    scene.objects.push_back(object);
  }
  if (root.contains("person")) ParsePersonPokes(reader, root.at("person"), &scene);
  return scene;
}

SceneSpec LoadScene(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw SceneError("cannot read scene file '" + path + "'");
  std::ostringstream text;
  text << file.rdbuf();
  SceneSpec scene = ParseScene(text.str(), path);
  const auto slash = path.rfind('/');
  scene.directory = slash == std::string::npos ? "." : path.substr(0, slash);
  return scene;
}

}  // namespace gazed::sim
