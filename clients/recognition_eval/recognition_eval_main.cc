// recognition-eval: objects learned from poked views, found again in views held out
// (thesis ch. 5), against colour-histogram, ORB and SIFT baselines in the same run.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "clients/poke_views/view_set.h"
#include "clients/recognition_eval/baselines.h"
#include "clients/tools/flags.h"
#include "clients/tools/progress_bar.h"
#include "recognition/boundary_samples.h"
#include "recognition/object_enrolment.h"
#include "recognition/steered_samples.h"
#include "recognition/view_clusters.h"
#include "recognition/object_recogniser.h"
#include "recognition/view_regions.h"
#include "recognition/view_signature.h"

namespace {

constexpr const char* kUsage = R"(usage: recognition-eval --views DIR [--out DIR]

Learns the objects of poked views (poke-eval --views) and finds them again in the views
held out, as thesis 5.6 does: every other view of each object teaches (the orientation
catalog, then pair hashing), the rest are searched, whole frames, with nothing said of
where the object is. The object's name in a view's file labels its training views and
scores the answers. Swain and Ballard's colour histograms, and ORB and SIFT features
with RANSAC, learn from the same views and search the same frames.

For each method: recognition error (the best answer names another object or none),
median localisation error against the held-out mask's centroid (thesis: ~2%, 4.2 px at
128x128), and for pair hashing the share of the object its implicated regions recover and
of their fill that is background (83.5% / 14.5%), and frames a second; with the checks,
the confirmed score a view of the right object and of the best other one, which the
service's sightings are thresholded on. Then the same with each held-out object's half
nearest the image centre hidden behind a grey card, with only five views an object to
learn from, and with one. First, thesis 5.10's clustering: how often a view's nearest
other view, by colour histogram, orientation histogram or Hu moments, is of the same
object. Then every view enrolled online with no labels (5.8), and all of them re-clustered
offline (5.11): the objects formed against the truth's.

  --views DIR   poke-eval --views output: SCENE_SEED_OBJECT_rgb.png and _mask.png
  --out DIR     detection PNGs for the first held-out views (default ./recognition-eval)
  --cluster-neighbours K, --cluster-similarity S
                the offline clustering's ViewClusterOptions (defaults 2, 0.6)
)";

using namespace gazed::recognition;
using gazed::poke_views::View;
using gazed::recognition_eval::Guess;

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

cv::Point2f Centroid(const cv::Mat& mask) {
  const cv::Moments m = cv::moments(mask, true);
  return cv::Point2f(static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00));
}

// The held-out view with its object's half towards the image centre behind a grey card.
cv::Mat Occluded(const View& view) {
  cv::Mat rgb = view.rgb.clone();
  const cv::Rect box = cv::boundingRect(view.mask);
  const bool left = box.x + box.width / 2 > rgb.cols / 2;
  cv::rectangle(rgb, cv::Rect(left ? box.x : box.x + box.width / 2, box.y, box.width / 2 + 1, box.height), cv::Scalar::all(128), cv::FILLED);
  return rgb;
}

struct Row {
  std::vector<double> located_px;
  int wrong = 0, none = 0, tested = 0;
  double seconds = 0;
  std::vector<double> recovered, background;
  std::map<std::pair<std::string, std::string>, int> confused;  // (truth, answer) -> views

  void Score(const Guess& guess, int truth, const View& view, const std::map<std::string, int>& ids) {
    ++tested;
    if (guess.object != truth) {
      ++wrong;
      none += guess.object < 0;
      std::string answer = "nothing";
      for (const auto& [name, id] : ids) answer = id == guess.object ? name : answer;
      ++confused[{view.object, answer}];
      return;
    }
    located_px.push_back(cv::norm(guess.centre - Centroid(view.mask)));
  }
  void Print(const char* method) const {
    std::printf("  %-14s %6.1f%% %5d %9.1f px %9.1f", method, 100.0 * wrong / std::max(1, tested), none,
                Quantile(located_px, 0.5), tested / std::max(1e-9, seconds));
    if (!recovered.empty()) std::printf(" %9.1f%% %9.1f%%", 100 * Quantile(recovered, 0.5), 100 * Quantile(background, 0.5));
    std::printf("\n");
  }
  /// The mistakes made most often, "truth as answer xN".
  void PrintConfusions(const char* method) const {
    std::vector<std::pair<int, std::string>> worst;
    for (const auto& [pair, n] : confused) worst.emplace_back(n, pair.first + " as " + pair.second);
    std::sort(worst.rbegin(), worst.rend());
    std::printf("    %s, most often mistaken:", method);
    for (size_t i = 0; i < std::min<size_t>(4, worst.size()); ++i) std::printf(" %s x%d;", worst[i].second.c_str(), worst[i].first);
    std::printf("%s\n", worst.empty() ? " none" : "");
  }
};

template <typename F>
Guess Timed(double& seconds, F find) {
  const auto start = std::chrono::steady_clock::now();
  Guess g = find();
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return g;
}

struct Learned {
  explicit Learned(const OrientationFilter& filter) : recogniser(filter) {}
  ObjectRecogniser recogniser;
  gazed::recognition_eval::ColourHistogramBaseline colour;
  gazed::recognition_eval::FeatureBaseline orb = gazed::recognition_eval::FeatureBaseline::Orb();
  gazed::recognition_eval::FeatureBaseline sift = gazed::recognition_eval::FeatureBaseline::Sift();
};

void Evaluate(const char* title, const std::vector<const View*>& taught, const std::vector<const View*>& held_out,
              bool occlude, const OrientationFilter& filter, const std::map<std::string, int>& ids, const std::string& out) {
  Learned learned(filter);
  std::map<int, int> views_of;  // id -> views taught
  for (const View* v : taught) {
    const int id = ids.at(v->object);
    ++views_of[id];
    learned.recogniser.AddView(id, v->rgb, v->mask);
    learned.colour.AddView(id, v->rgb, v->mask);
    learned.orb.AddView(id, v->rgb, v->mask);
    learned.sift.AddView(id, v->rgb, v->mask);
  }
  Row pairs, confirmed, colour, orb, sift;
  // The confirmed score a view taught, as the service's sightings threshold it: the right
  // object's on each held-out view it is the answer for, and the best other object's on
  // each it is not.
  std::vector<double> right_score, other_score;
  const auto per_view = [&](const Detection& d) { return d.votes / std::max(1, views_of[d.object]); };
  gazed::tools::ProgressBar bar(title, static_cast<int>(held_out.size()), "views");
  for (size_t i = 0; i < held_out.size(); ++i) {
    const View& v = *held_out[i];
    const cv::Mat rgb = occlude ? Occluded(v) : v.rgb;
    const int truth = ids.at(v.object);
    Detection best;
    const auto answer = [&](Row& row, const std::vector<Detection>& found) {
      best = found.empty() ? Detection{} : found.front();
      if (found.empty()) best.object = -1;
      row.Score(Guess{best.object, best.centre, best.votes}, truth, v, ids);
      if (best.object != truth || best.mask.empty()) return;
      row.recovered.push_back(cv::countNonZero(best.mask & v.mask) / static_cast<double>(cv::countNonZero(v.mask)));
      row.background.push_back(cv::countNonZero(best.mask & ~v.mask) / std::max(1.0, static_cast<double>(cv::countNonZero(best.mask))));
    };
    std::vector<Detection> found;
    Timed(pairs.seconds, [&] { return found = learned.recogniser.hash().Match(RegionsOf(rgb, filter), rgb), Guess{}; });
    answer(pairs, found);
    Timed(confirmed.seconds, [&] { return found = learned.recogniser.Recognise(rgb), Guess{}; });
    answer(confirmed, found);
    const auto right = std::find_if(found.begin(), found.end(), [&](const Detection& d) { return d.object == truth; });
    const auto other = std::find_if(found.begin(), found.end(), [&](const Detection& d) { return d.object != truth; });
    if (right == found.begin()) right_score.push_back(per_view(*right));
    if (other != found.end() && other != found.begin()) other_score.push_back(per_view(*other));
    colour.Score(Timed(colour.seconds, [&] { return learned.colour.Find(rgb); }), truth, v, ids);
    orb.Score(Timed(orb.seconds, [&] { return learned.orb.Find(rgb); }), truth, v, ids);
    sift.Score(Timed(sift.seconds, [&] { return learned.sift.Find(rgb); }), truth, v, ids);
    if (i < 6 && !out.empty()) {
      cv::Mat bgr;
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      std::vector<std::vector<cv::Point>> outline;
      if (!best.mask.empty()) cv::findContours(best.mask, outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
      cv::drawContours(bgr, outline, -1, best.object == truth ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 0, 255), 2);
      cv::circle(bgr, cv::Point(best.centre), 4, cv::Scalar(255, 255, 0), cv::FILLED);
      cv::imwrite(out + "/" + (occlude ? "occluded_" : "") + v.scene + "_" + std::to_string(v.seed) + ".png", bgr);
    }
    bar.Update(static_cast<int>(i + 1));
  }
  bar.Finish();
  std::printf("%s: %zu views taught, %zu held out (%zu pair entries)\n", title, taught.size(), held_out.size(),
              learned.recogniser.hash().entries());
  std::printf("  %-14s %7s %5s %12s %9s %10s %10s\n", "method", "error", "none", "located", "frames/s", "recovered", "background");
  pairs.Print("pair hashing");
  confirmed.Print("+ checks");
  colour.Print("colour hist.");
  orb.Print("ORB + RANSAC");
  sift.Print("SIFT + RANSAC");
  confirmed.PrintConfusions("+ checks");
  std::printf("    + checks, confirmed score a view taught: the right object's where it is the answer min %.1f, p10 "
              "%.1f, median %.1f (%zu views); the best other object's where it is not median %.1f, p90 %.1f, max %.1f "
              "(%zu views)\n", Quantile(right_score, 0), Quantile(right_score, 0.1), Quantile(right_score, 0.5),
              right_score.size(), Quantile(other_score, 0.5), Quantile(other_score, 0.9), Quantile(other_score, 1.0),
              other_score.size());
  colour.PrintConfusions("colour hist.");
  std::fflush(stdout);
}

// Thesis 5.10: each view's nearest other view, by colours, by orientations and by shape,
// and how often it is of the same object (leave-one-out, all views).
void Cluster(const std::vector<View>& views, const OrientationFilter& filter) {
  std::vector<ViewSignature> signatures;
  for (const View& v : views) signatures.push_back(SignatureOf(v.rgb, v.mask, filter));
  int colour = 0, orientation = 0, shape = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    size_t by_colour = i, by_orientation = i, by_shape = i;
    double best_colour = -1, best_orientation = -1, best_shape = 1e300;
    for (size_t j = 0; j < views.size(); ++j) {
      if (j == i) continue;
      if (const double c = ColourSimilarity(signatures[i], signatures[j]); c > best_colour) best_colour = c, by_colour = j;
      if (const double o = OrientationSimilarity(signatures[i], signatures[j]); o > best_orientation) best_orientation = o, by_orientation = j;
      if (const double d = ShapeDistance(signatures[i], signatures[j]); d < best_shape) best_shape = d, by_shape = j;
    }
    colour += views[by_colour].object == views[i].object;
    orientation += views[by_orientation].object == views[i].object;
    shape += views[by_shape].object == views[i].object;
  }
  const double n = static_cast<double>(views.size());
  std::printf("clustering (5.10), leave-one-out nearest view of %zu: colour histogram %.1f%%, orientation histogram "
              "%.1f%%, Hu moments %.1f%% (thesis: 98.6, 88.6, 87.6)\n",
              views.size(), 100 * colour / n, 100 * orientation / n, 100 * shape / n);
}

// The objects formed (an id per view) against the truth's: how many, and how many views
// are of their formed object's majority.
void ReportFormed(const char* what, const std::vector<View>& views, const std::vector<int>& formed) {
  std::map<int, std::map<std::string, int>> members;  // formed object -> true name -> views
  std::set<std::string> names;
  for (size_t i = 0; i < views.size(); ++i) {
    ++members[formed[i]][views[i].object];
    names.insert(views[i].object);
  }
  int pure = 0;
  std::map<std::string, int> formed_for;  // true name -> objects it is the most of
  for (const auto& [object, of] : members) {
    const auto most = std::max_element(of.begin(), of.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    pure += most->second;
    ++formed_for[most->first];
  }
  std::printf("%s, no labels, %zu views of %zu objects: %zu objects formed, %.1f%% of views with their object's "
              "majority; objects formed for each:", what, views.size(), names.size(), members.size(),
              100.0 * pure / static_cast<double>(views.size()));
  for (const auto& [name, count] : formed_for) std::printf(" %s %d", name.c_str(), count);
  std::printf("\n");
}

// Thesis 5.8: every view enrolled in seed order, joining a known object it is recognised
// as or founding a new one. Then 5.11: all of them re-clustered offline, each group keeping
// the id most of its views were enrolled under.
void Enrol(const std::vector<View>& views, const OrientationFilter& filter, const ViewClusterOptions& options) {
  ObjectEnrolment enrolment(filter);
  std::vector<int> enrolled;
  std::vector<cv::Mat> colours;
  for (const View& v : views) {
    enrolled.push_back(enrolment.Enrol(v.rgb, v.mask));
    colours.push_back(ColourHistogram(v.rgb, v.mask));
  }
  ReportFormed("online enrolment (5.8)", views, enrolled);
  const std::vector<int> ids = StableIds(ClusterViews(colours, options), enrolled, enrolment.objects());
  ReportFormed("re-clustered offline (5.11)", views, ids);
  int kept = 0;
  for (size_t i = 0; i < ids.size(); ++i) kept += ids[i] == enrolled[i];
  std::printf("  %d of %zu views keep the id they were enrolled under\n", kept, ids.size());
}

int Run(const gazed::tools::Flags& flags) {
  if (!flags.Has("views")) throw gazed::tools::UsageError("--views DIR is needed (poke-eval --views writes it)");
  const std::vector<View> views = gazed::poke_views::ReadViews(flags.String("views", ""));
  const std::string out = flags.String("out", "recognition-eval");
  std::filesystem::create_directories(out);
  const auto [taught, held_out] = gazed::poke_views::SplitViews(views);
  std::map<std::string, int> ids;
  for (const View& v : views) ids.emplace(v.object, 0);
  int next = 0;
  for (auto& [name, id] : ids) id = next++;
  std::printf("%zu views of %zu objects\n", views.size(), ids.size());

  OrientationCatalog catalog;  // taught by the training views' boundaries, as the robot's pokes teach it
  for (const View* v : taught) LearnBoundary(v->rgb, v->mask, catalog);
  const OrientationFilter filter(catalog);
  Cluster(views, filter);
  ViewClusterOptions clusters;
  clusters.neighbours = static_cast<int>(flags.Double("cluster-neighbours", clusters.neighbours, 1, 10));
  clusters.min_similarity = flags.Double("cluster-similarity", clusters.min_similarity, 0, 1);
  Enrol(views, filter, clusters);
  Evaluate("all views", taught, held_out, false, filter, ids, out);
  Evaluate("occluded", taught, held_out, true, filter, ids, out);
  for (const int views_each : {5, 1}) {  // one: the robot that has poked each object once
    std::map<std::string, int> kept;
    std::vector<const View*> few;
    for (const View* v : taught) {
      if (kept[v->object]++ < views_each) few.push_back(v);
    }
    Evaluate(views_each == 5 ? "five views each" : "one view each", few, held_out, false, filter, ids, "");
    OrientationCatalog own, steered;
    for (const View* v : few) LearnBoundary(v->rgb, v->mask, own), LearnSteered(v->rgb, steered);
    const std::string name = views_each == 5 ? "five views each" : "one view each";
    Evaluate((name + ", own catalog").c_str(), few, held_out, false, OrientationFilter(own), ids, "");
    Evaluate((name + ", own catalog + steered").c_str(), few, held_out, false, OrientationFilter(own, steered), ids, "");
  }
  std::printf("recognition-eval: detection PNGs in %s\n", out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gazed::tools::RunTool("recognition-eval", kUsage, argc, argv, {"views", "out", "cluster-neighbours", "cluster-similarity"}, {}, Run);
}
