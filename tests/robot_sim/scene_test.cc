#include "common/units.h"
#include "robot_sim/scene.h"

#include <gtest/gtest.h>

namespace gazed::sim {
namespace {

std::string ErrorOf(const std::string& json) {
  try {
    ParseScene(json, "s.json");
  } catch (const SceneError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(SceneTest, ShippedScenesLoad) {
  const SceneSpec four = LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json");
  ASSERT_EQ(four.objects.size(), 4u);
  EXPECT_EQ(four.objects[1].id, "car");
  EXPECT_EQ(four.objects[1].kind, ObjectKind::kCar);
  const SceneSpec yellow = LoadScene(std::string(GAZED_SCENE_DIR) + "/yellow_on_yellow.json");
  EXPECT_NEAR(yellow.objects[0].yaw_rad, Rad(20), 1e-12);
  EXPECT_NEAR((yellow.table.rgb - yellow.objects[0].rgb).norm(), 0.1, 0.01) << "yellow on yellow";
}

TEST(SceneTest, ErrorsNameTheField) {
  EXPECT_EQ(ErrorOf("[1]"), "s.json: scene: must be a JSON object");
  EXPECT_EQ(ErrorOf(R"({"objects": [{"kind": "cube"}]})"),
            "s.json: objects[0].id: every object needs a non-empty id");
  EXPECT_EQ(ErrorOf(R"({"objects": [{"id": "a", "kind": "duck"}]})"),
            "s.json: objects[0].kind: 'duck' is not cube, car, bottle or ball");
  EXPECT_EQ(ErrorOf(R"({"objects": [{"id": "a"}, {"id": "a"}]})"),
            "s.json: objects[1].id: 'a' is used twice");
  EXPECT_EQ(ErrorOf(R"({"objects": [{"id": "a", "position": [3, 0]}]})"),
            "s.json: objects[0].position: must be on the table");
  EXPECT_EQ(ErrorOf(R"({"objects": [{"id": "a", "mass": -1}]})"),
            "s.json: objects[0].mass: must be positive, got -1.000000");
  EXPECT_EQ(ErrorOf(R"({"table": {"rgb": [1, 2, 0]}})"),
            "s.json: table.rgb: colour components must be in [0, 1]");
  EXPECT_NE(ErrorOf("{nope").find("s.json: not valid JSON"), std::string::npos);
  EXPECT_THROW(LoadScene("/nonexistent.json"), SceneError);
}

}  // namespace
}  // namespace gazed::sim
