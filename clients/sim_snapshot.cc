// sim-snapshot: renders the simulated robot's eyes for a scene and writes PNGs of what
// each eye sees and of its ground-truth object ids (each id its own colour).
//
//   sim-snapshot [--scene FILE] [--seconds S] [--out DIR]
#include <cstdio>
#include <cstdlib>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "robot_sim/scene.h"
#include "robot_sim/sim_cameras.h"

namespace {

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

}  // namespace

int main(int argc, char** argv) {
  std::string scene = std::string(GAZED_SCENE_DIR) + "/four_objects.json", out = ".";
  double seconds = 0.3;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--scene") scene = argv[i + 1];
    else if (flag == "--seconds") seconds = std::atof(argv[i + 1]);
    else if (flag == "--out") out = argv[i + 1];
    else {
      std::fprintf(stderr, "sim-snapshot: unknown option '%s'\n", flag.c_str());
      return 2;
    }
  }
  try {
    gazed::sim::SimWorld world(gazed::sim::LoadScene(scene));
    world.Step(static_cast<int>(seconds * 1000));
    gazed::sim::SimCameras cameras(world, {});
    for (auto eye : {gazed::sim::Eye::kLeft, gazed::sim::Eye::kRight}) {
      const gazed::sim::EyeImage image = cameras.Render(eye);
      const std::string name = out + (eye == gazed::sim::Eye::kLeft ? "/left_eye" : "/right_eye");
      cv::Mat bgr;
      cv::cvtColor(image.rgb, bgr, cv::COLOR_RGB2BGR);
      if (!cv::imwrite(name + ".png", bgr) || !cv::imwrite(name + "_ids.png", ColourIds(image.truth_ids))) {
        std::fprintf(stderr, "sim-snapshot: cannot write %s.png in '%s'\n", name.c_str(), out.c_str());
        return 1;
      }
      std::printf("%s.png, %s_ids.png (t = %.3f s)\n", name.c_str(), name.c_str(), image.sim_time_s);
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "sim-snapshot: %s\n", error.what());
    return 1;
  }
  return 0;
}
