// Thesis figure 7-3 in numbers: scripted pokes of each object from random directions, at
// random object orientations, and the direction each moved relative to its principal axis
// (0 deg = along it, 90 deg = across). Also the simulator's real-time factor.
//
//   rolling_bench [--pokes N] [--seed S]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <string>

#include "common/units.h"
#include "robot_sim/scene.h"
#include "robot_sim/scripted_poke.h"
#include "robot_sim/sim_cameras.h"

namespace {

using gazed::sim::Arm;

// Sim seconds per wall second over 3 s of sim time, one thread; with `cameras`, both eyes
// render every 33 ms of sim time, as in gazed. Also returns the mean render time per image.
double RealTimeFactor(bool cameras, double* render_ms) {
  gazed::sim::SimWorld world(
      gazed::sim::LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json"));
  std::optional<gazed::sim::SimCameras> eyes;
  if (cameras) eyes.emplace(world, gazed::sim::SimCameras::Options{});
  double rendering = 0;
  int images = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int step = 1; step <= 3000; ++step) {
    world.Step(1);
    if (eyes && step % 33 == 0) {
      const auto render_start = std::chrono::steady_clock::now();
      for (auto eye : {gazed::sim::Eye::kLeft, gazed::sim::Eye::kRight}) eyes->Render(eye);
      rendering += std::chrono::duration<double>(std::chrono::steady_clock::now() - render_start).count();
      images += 2;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (render_ms != nullptr) *render_ms = images > 0 ? 1000 * rendering / images : 0;
  return world.time_s() / wall;
}

}  // namespace

int main(int argc, char** argv) {
  int pokes = 50;
  unsigned seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--pokes") pokes = std::stoi(argv[i + 1]);
    if (std::string(argv[i]) == "--seed") seed = static_cast<unsigned>(std::stoul(argv[i + 1]));
  }
  setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0);
  double render_ms = 0;
  const double physics_only = RealTimeFactor(false, nullptr);
  const double with_cameras = RealTimeFactor(true, &render_ms);
  std::printf("real-time factor (sim s per wall s, one thread), four objects, arms and head servoing:\n"
              "  physics only %.2f; with both eyes rendering at 30 Hz %.2f (%.2f ms per 320x240 image)\n",
              physics_only, with_cameras, render_ms);
  std::printf("\n%d pokes per object; share of motion by angle from the principal axis\n", pokes);
  std::printf("%-7s %7s %7s %7s %7s %7s %7s   moved(mean m)  sim s/poke  wall s/poke\n", "object", "0-15",
              "15-30", "30-45", "45-60", "60-75", "75-90");
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> yaw(0, 180), direction(-120, 0);
  for (const char* kind : {"cube", "car", "bottle", "ball"}) {
    int bins[6] = {};
    double moved = 0, sim_s = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < pokes; ++i) {
      gazed::sim::SimWorld world(gazed::sim::ParseScene(
          std::string(R"({"objects": [{"id": "it", "kind": ")") + kind +
              R"(", "position": [0.45, 0.15], "yaw_deg": )" + std::to_string(yaw(random)) + "}]}",
          "bench"));
      world.Step(200);
      const auto poke = gazed::sim::ScriptedPoke(world, Arm::kLeft, "it", gazed::Rad(direction(random)));
      const double angle = gazed::Deg(std::atan2(poke.path_across_m, poke.path_along_m));
      ++bins[std::min(5, static_cast<int>(angle / 15))];
      moved += poke.displacement_W.norm();
      sim_s += poke.duration_s;
      std::fprintf(stderr, "\r%s %d/%d", kind, i + 1, pokes);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "\r");
    std::printf("%-7s", kind);
    for (int bin : bins) std::printf(" %6.0f%%", 100.0 * bin / pokes);
    std::printf("   %.3f          %.1f         %.1f\n", moved / pokes, sim_s / pokes, wall / pokes);
    std::fflush(stdout);
  }
  return 0;
}
