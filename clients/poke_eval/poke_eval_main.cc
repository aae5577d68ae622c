// poke-eval: active segmentation by poking, scored on the simulated robot. Records pokes
// of each scene type, runs first contact and active segmentation on what the left eye saw,
// and GrabCut on the frame before contact as the baseline; prints IoU, failures, contact
// precision and recall, timing and the figure 3-13 shape features. See `poke-eval --help`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "clients/poke_eval/poke_recording.h"
#include "clients/poke_eval/poke_scoring.h"
#include "clients/poke_eval/shape_classes.h"
#include "clients/tools/flags.h"
#include "clients/tools/progress_bar.h"

namespace {

constexpr const char* kUsage = R"(usage: poke-eval [--scenes LIST] [--pokes N] [--poker robot|person] [--split dev|held-out] [--out DIR]

Pokes objects on the simulated robot and scores active segmentation (thesis ch. 3)
against GrabCut seeded with the fixation's box, on the same pokes. The head fixates the
target and holds still; it is struck with push-away, side-tap left or side-tap right
in turn, by the arm on the side the sweep comes from (for push-away, the
target's). Frames are noised and JPEG-compressed as a camera's are.

  --scenes LIST   plain,yellow,camouflage,clutter,ten (default the first four; ten: the
                  eleven objects of ten_objects.json in turn, for recognition's views)
  --pokes N       pokes per scene type, 1..10000 (default 100)
  --skip K        start at the split's K-th seed, 0..100000 (default 0): to replay one poke
  --poker P       robot (its arm) or person (the person's hand across the table, thesis
                  6.4: found by vision alone, as the robot's) (default robot)
  --split S       dev (seeds from 0: tune on these) or held-out (seeds from 200000:
                  report these) (default held-out)
  --out DIR       per-poke CSV and a figure 3-11 strip per object (default ./poke-eval)
  --significance S  apparent motion above S standard deviations is motion (default 5)
  --refine N      GrabCut iterations that move the mask's edge to the contact frame's
                  colour edges, 0..10; 0: the motion cut's edge (default 2)
  --no-convex     leave the mask as cut, not filled out to its convex hull
  --every-strip   a strip for every poke that found a contact, refused ones too, named
                  by scene and seed: to see why a poke failed
  --views DIR     every poke's view as recognition learns it: the contact frame and its
                  active mask, SCENE_SEED_OBJECT_rgb.png and _mask.png (for catalog-eval)
)";

using gazed::poke_eval::PokeScore;

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::floor(q * static_cast<double>(v.size() - 1)))];
}

void WritePng(const std::string& path, const cv::Mat& rgb) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  if (!cv::imwrite(path, bgr)) throw std::runtime_error("cannot write '" + path + "'");
}

int Run(const gazed::tools::Flags& flags) {
  using namespace gazed::poke_eval;
  const int pokes = flags.Int("pokes", 100, 1, 10000);
  const std::string split = flags.String("split", "held-out");
  if (split != "dev" && split != "held-out") throw gazed::tools::UsageError("--split is dev or held-out, not '" + split + "'");
  // Seeds 100000 on were the held-out split until the arm choice was changed on what they showed.
  const uint32_t first_seed = (split == "dev" ? 0 : 200000) + static_cast<uint32_t>(flags.Int("skip", 0, 0, 100000));
  const Poker poker = ParsePoker(flags.String("poker", "robot"));
  const std::string out = flags.String("out", "poke-eval");
  std::filesystem::create_directories(out);
  std::ofstream csv(out + "/pokes.csv");
  csv << "scene,poker,seed,target,action,truth_contact,found_contact,contact_right,active_iou,grabcut_iou,arm_fraction,"
         "manipulator_iou,failure,segment_ms,grabcut_ms,area_px,hu2\n";
  const RecordingOptions recording;
  ScoringOptions scoring;
  scoring.watch.contact.significance = scoring.watch.segmentation.significance =
      flags.Double("significance", scoring.watch.segmentation.significance, 0.5, 50);
  scoring.watch.segmentation.refine.iterations = flags.Int("refine", scoring.watch.segmentation.refine.iterations, 0, 10);
  scoring.watch.segmentation.convex = !flags.Has("no-convex");
  const bool every_strip = flags.Has("every-strip");
  const std::string views = flags.String("views", "");
  if (!views.empty()) std::filesystem::create_directories(views);
  std::vector<ShapeSample> shapes;
  std::printf("%-11s %5s | %-13s | %-13s | %5s %5s %5s %5s | %9s %5s | %5s | %7s %7s %6s\n", "scene", "pokes",
              "active med/p10", "grabcut m/p10", "noctc", "arm", "view", "refus", "contact P", "R", "manip", "ms/mask",
              "/grabct", "sim s");
  for (const std::string& name : flags.List("scenes", {"plain", "yellow", "camouflage", "clutter"})) {
    const SceneType type = ParseSceneType(name);
    std::vector<double> active, grabcut, ms, grabcut_ms, sim_s, manipulator;
    std::map<std::string, int> failures;
    int true_positive = 0, false_positive = 0, truth_contacts = 0;
    std::map<std::string, bool> strip_written;
    gazed::tools::ProgressBar bar(name, pokes, "pokes");
    for (int i = 0; i < pokes; ++i) {
      const uint32_t seed = first_seed + static_cast<uint32_t>(i);
      const PokeScene scene = MakePokeScene(type, seed);
      const auto action = static_cast<PokeAction>(seed / 4 % kPokeActions);  // every object meets every action
      const RecordedPoke poke = RecordPoke(scene, action, poker, recording, seed);
      const PokeScore s = ScorePoke(poke, scoring);
      if (s.found_contact >= 0) manipulator.push_back(std::max(0.0, s.manipulator_iou));  // refused counts 0
      active.push_back(s.active_iou);
      grabcut.push_back(s.grabcut_iou);
      sim_s.push_back(poke.sim_s);
      if (s.segment_ms > 0) ms.push_back(s.segment_ms);
      if (s.grabcut_ms > 0) grabcut_ms.push_back(s.grabcut_ms);
      if (!s.failure.empty()) ++failures[s.failure.substr(0, s.failure.find(':'))];
      truth_contacts += s.truth_contact >= 0;
      true_positive += s.contact_right;
      false_positive += s.found_contact >= 0 && !s.contact_right;
      if (s.failure.empty()) shapes.push_back({scene.target, s.features.area_px, s.features.hu[1]});
      if (s.failure.empty() && !views.empty()) {  // the truth's name only labels the files, for scoring
        const std::string stem = views + "/" + name + "_" + std::to_string(seed) + "_" + scene.target;
        WritePng(stem + "_rgb.png", s.contact_rgb);
        if (!cv::imwrite(stem + "_mask.png", s.mask)) throw std::runtime_error("cannot write '" + stem + "_mask.png'");
      }
      if (!s.strip.empty() && every_strip) {
        WritePng(out + "/" + PokerName(poker) + "_" + name + "_" + std::to_string(seed) + ".png", s.strip);
      } else if (!s.strip.empty() && s.failure.empty() && !strip_written[scene.target]) {
        WritePng(out + "/" + (poker == Poker::kPerson ? "person_" : "") + name + "_" + scene.target + "_strip.png", s.strip);
        strip_written[scene.target] = true;
      }
      csv << name << ',' << PokerName(poker) << ',' << seed << ',' << scene.target << ',' << PokeActionName(action) << ',' << s.truth_contact << ','
          << s.found_contact << ',' << s.contact_right << ',' << s.active_iou << ',' << s.grabcut_iou << ','
          << s.arm_fraction << ',' << s.manipulator_iou << ",\"" << s.failure << "\"," << s.segment_ms << ',' << s.grabcut_ms << ',' << s.features.area_px << ','
          << s.features.hu[1] << '\n';
      bar.Update(i + 1);
    }
    bar.Finish();
    const double precision = true_positive + false_positive > 0 ? 1.0 * true_positive / (true_positive + false_positive) : 0;
    const double recall = truth_contacts > 0 ? 1.0 * true_positive / truth_contacts : 0;
    const double median_ms = Quantile(ms, 0.5), median_grabcut = Quantile(grabcut_ms, 0.5);
    std::printf("%-11s %5d | %5.3f  %5.3f  | %5.3f  %5.3f  | %5d %5d %5d %5d | %9.2f %5.2f | %5.3f | %7.1f %7.2f %6.2f\n",
                name.c_str(), pokes, Quantile(active, 0.5), Quantile(active, 0.1), Quantile(grabcut, 0.5),
                Quantile(grabcut, 0.1), failures["no contact"], failures["arm in mask"], failures["out of view"],
                failures["refused"], precision, recall, Quantile(manipulator, 0.5), median_ms, median_grabcut > 0 ? median_ms / median_grabcut : 0,
                Quantile(sim_s, 0.5));
    std::fflush(stdout);
  }
  PrintShapeClasses(shapes);
  std::printf("poke-eval: per-poke CSV and strips in %s\n", out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gazed::tools::RunTool("poke-eval", kUsage, argc, argv, {"scenes", "pokes", "skip", "poker", "split", "out", "views", "significance", "refine"}, {"no-convex", "every-strip"}, Run);
}
