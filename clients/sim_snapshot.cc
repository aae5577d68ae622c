// sim-snapshot: renders the simulated robot's eyes for a scene and writes PNGs of what
// each eye sees and of its ground-truth object ids (each id its own colour). See
// `sim-snapshot --help`.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "clients/tools/flags.h"
#include "robot_sim/scene.h"
#include "robot_sim/sim_cameras.h"

namespace {

constexpr const char* kUsage = R"(usage: sim-snapshot [--scene FILE] [--seconds S] [--out DIR]

Runs the simulated robot's world for S seconds of sim time and writes what each eye sees
and its ground-truth object ids (each id its own colour) as PNGs into DIR: left_eye.png,
left_eye_ids.png, right_eye.png, right_eye_ids.png.

  --scene FILE   the scene (default )" GAZED_SCENE_DIR R"(/four_objects.json)
  --seconds S    sim time before the snapshot, 0..600 (default 0.3)
  --out DIR      where to write (default the current directory; created if missing)
)";

// A distinct hue per id, dark grey for the table, black for the background.
cv::Mat ColourIds(const cv::Mat& ids) {
  cv::Mat hsv(ids.size(), CV_8UC3, cv::Scalar(0, 0, 0));
  for (int r = 0; r < ids.rows; ++r) {
    for (int c = 0; c < ids.cols; ++c) {
      const unsigned id = ids.at<uint16_t>(r, c);
      if (id == gazed::sim::kTableTruthId) {
        hsv.at<cv::Vec3b>(r, c) = cv::Vec3b(0, 0, 70);
      } else if (id != 0) {
        hsv.at<cv::Vec3b>(r, c) = cv::Vec3b(static_cast<uchar>((id * 47) % 180), 220, 240);
      }
    }
  }
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr;
}

int Run(const gazed::tools::Flags& flags) {
  const std::string out = flags.String("out", ".");
  std::filesystem::create_directories(out);
  gazed::sim::SimWorld world(gazed::sim::LoadScene(flags.String("scene", std::string(GAZED_SCENE_DIR) + "/four_objects.json")));
  world.Step(static_cast<int>(flags.Double("seconds", 0.3, 0, 600) * 1000));
  gazed::sim::SimCameras cameras(world, {});
  for (auto eye : {gazed::sim::Eye::kLeft, gazed::sim::Eye::kRight}) {
    const gazed::sim::EyeImage image = cameras.Render(eye);
    const std::string name = out + (eye == gazed::sim::Eye::kLeft ? "/left_eye" : "/right_eye");
    cv::Mat bgr;
    cv::cvtColor(image.rgb, bgr, cv::COLOR_RGB2BGR);
    if (!cv::imwrite(name + ".png", bgr) || !cv::imwrite(name + "_ids.png", ColourIds(image.truth_ids))) {
      throw std::runtime_error("cannot write " + name + ".png in '" + out + "'");
    }
    std::printf("%s.png, %s_ids.png (t = %.3f s)\n", name.c_str(), name.c_str(), image.sim_time_s);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gazed::tools::RunTool("sim-snapshot", kUsage, argc, argv, {"scene", "seconds", "out"}, {}, Run);
}
