// gazed on its default scene left alone, the way people leave it running: ten minutes of
// sim time in fast mode, then a look at every egomap entry in reach; and two minutes in
// realtime mode with a CPU hog beside it, still and with objects struck every 15 s. The gaze state is sampled every sim second over
// gRPC and saccades are timed from the event stream. The scene file's object and person
// positions score where the gaze rested; gazed never reads them.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "common/units.h"
#include "gaze/v1/gaze.grpc.pb.h"
#include "tests/integration/gazed_fixture.h"

namespace gazed::testing {
namespace {

namespace fs = std::filesystem;

constexpr double kAtLimitDeg = 0.5;   // a joint this near a limit of the gaze is at it
constexpr double kMaxAtLimitS = 2.0, kMaxSaccadeS = 2.0;
constexpr double kReachAzimuthDeg = 125;  // neck pan 85 + eyes 40, as LookAt states it
constexpr int kWidth = 320, kHeight = 240;
// The gaze's own joint ranges, in GazeState joint order (neck pan, neck tilt, head tilt,
// head roll, eye tilt, left eye pan, right eye pan); 0: not the gaze's to move.
constexpr double kLimitDeg[7] = {85, 35, 0, 0, 40, 40, 40};

/// Where the gaze rested, from the scene file: on an object, on the person, or elsewhere.
class Scorer {
 public:
  Scorer() {
    std::ifstream file(std::string(GAZED_SCENE_DIR) + "/four_objects.json");
    const nlohmann::json scene = nlohmann::json::parse(file);
    for (const auto& object : scene["objects"]) objects_.emplace_back(object["position"][0], object["position"][1]);
    person_x_ = scene["person"]["head_position"][0];
  }
  std::string Where(const gaze::v1::GazeState& s) const { return Where({s.fixation_x(), s.fixation_y(), s.fixation_z()}); }
  std::string Where(const Eigen::Vector3d& p) const {
    for (const auto& [x, y] : objects_) {
      if (std::hypot(p.x() - x, p.y() - y) < 0.12 && p.z() < 1.0) return "objects";
    }
    return std::abs(p.x() - person_x_) < 0.35 && p.z() > 0.8 ? "person" : "elsewhere";
  }

 private:
  std::vector<std::pair<double, double>> objects_;
  double person_x_ = 0;
};

struct SoakFigures {
  double sim_s = 0, longest_at_limit_s = 0, longest_saccade_s = 0, worst_azimuth_deg = 0;
  int samples = 0, tracking_out_of_view = 0, target_lost_events = 0;
  std::map<std::string, int> rested;  // fixating samples by where
  std::string worst;                  // the sample that set a record, for the failure message
};

class GazeSoakTest : public ::testing::Test {
 protected:
  void Start(const std::string& mode, double push_every_s = 0) {
    egomap_ = fs::temp_directory_path() / ("gaze_soak_test_" + std::to_string(getpid()) + ".sqlite");
    fs::remove(egomap_);
    std::vector<std::string> args = {"--set", "camera.source=sim", "--set", "sim.mode=" + mode,
                                     "--set", "egomap.path=" + egomap_.string()};
    if (push_every_s > 0) args.insert(args.end(), {"--set", "sim.push_every_s=" + std::to_string(push_every_s)});
    gazed_ = std::make_unique<GazedProcess>(args);
    ASSERT_TRUE(gazed_->serving()) << gazed_->process().Stderr();
    stub_ = gaze::v1::Gaze::NewStub(gazed_->channel());
  }
  void TearDown() override {
    gazed_.reset();
    fs::remove(egomap_);
  }

  gaze::v1::GazeState State() {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
    gaze::v1::GazeState state;
    const grpc::Status status = stub_->GetGazeState(&context, gaze::v1::GetGazeStateRequest(), &state);
    EXPECT_TRUE(status.ok()) << status.error_message();
    return state;
  }

  // Leaves gazed alone for `sim_seconds` of its clock, sampling every sim second.
  SoakFigures LeaveAlone(double sim_seconds) {
    SoakFigures figures;
    std::mutex mutex;
    grpc::ClientContext events_context;
    auto events = stub_->StreamGazeEvents(&events_context, gaze::v1::StreamGazeEventsRequest());
    std::thread timer([&] {
      gaze::v1::GazeEvent event;
      double onset = -1;
      while (events->Read(&event)) {
        const std::lock_guard lock(mutex);
        if (event.kind() == "saccade_onset") onset = event.time_s();
        const bool ended = event.kind() == "saccade_done" || event.kind() == "saccade_missed" || event.kind() == "saccade_stopped";
        if (ended && onset >= 0) {
          figures.longest_saccade_s = std::max(figures.longest_saccade_s, event.time_s() - onset);
          onset = -1;
        }
        figures.target_lost_events += event.kind() == "target_lost";
      }
    });
    const Scorer scorer;
    double at_limit_since[7] = {-1, -1, -1, -1, -1, -1, -1};
    const double start = State().time_s();
    double next = std::ceil(start);
    int last_progress = -1;
    while (next < start + sim_seconds && !HasFatalFailure()) {
      const gaze::v1::GazeState s = State();
      if (s.time_s() < next) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
      next = std::floor(s.time_s()) + 1;
      const std::lock_guard lock(mutex);
      ++figures.samples;
      figures.sim_s = s.time_s() - start;
      for (int j = 0; j < 7 && j < s.joint_position_rad_size(); ++j) {
        const bool at = kLimitDeg[j] > 0 && Deg(std::abs(s.joint_position_rad(j))) >= kLimitDeg[j] - kAtLimitDeg;
        if (!at) at_limit_since[j] = -1;
        if (at && at_limit_since[j] < 0) at_limit_since[j] = s.time_s();
        if (at && s.time_s() - at_limit_since[j] > figures.longest_at_limit_s) {
          figures.longest_at_limit_s = s.time_s() - at_limit_since[j];
          figures.worst = s.ShortDebugString();
        }
      }
      figures.worst_azimuth_deg = std::max(figures.worst_azimuth_deg, std::abs(s.gaze_azimuth_deg()));
      const bool in_view = s.target_u() >= 0 && s.target_v() >= 0 && s.target_u() <= kWidth - 1 && s.target_v() <= kHeight - 1;
      if (s.tracker_state() == "tracking" && !in_view) ++figures.tracking_out_of_view;
      if (s.mode() == "fixate" && s.eyes_done() && s.tracker_state() == "tracking") ++figures.rested[scorer.Where(s)];
      const int minute = static_cast<int>(figures.sim_s / 60);
      if (minute != last_progress) {
        std::fprintf(stderr, "soak: %d of %.0f sim minutes\n", minute, sim_seconds / 60);
        last_progress = minute;
      }
    }
    events_context.TryCancel();
    timer.join();
    return figures;
  }

  // Two minutes of LeaveAlone with a thread spinning beside gazed.
  SoakFigures UnderLoad(double sim_seconds) {
    std::atomic<bool> stop{false};
    std::thread hog([&] {
      volatile unsigned long spin = 0;
      while (!stop) spin = spin + 1;
    });
    SoakFigures figures = LeaveAlone(sim_seconds);
    stop = true;
    hog.join();
    return figures;
  }

  // `objects_scored`: false once objects have moved from where the scene file put them.
  static void Report(const char* run, SoakFigures& f, bool objects_scored = true) {
    int rested = 0;
    for (const char* where : {"objects", "person", "elsewhere"}) rested += f.rested[where];
    auto share = [&](const char* where) { return rested > 0 ? 100.0 * f.rested[where] / rested : 0.0; };
    std::printf("%s: %.0f s of sim time, %d samples; longest at a joint limit %.1f s, longest saccade %.2f s, "
                "widest azimuth %.1f deg, tracking out of view %d samples, %d target_lost events; fixating in %d "
                "samples: ",
                run, f.sim_s, f.samples, f.longest_at_limit_s, f.longest_saccade_s, f.worst_azimuth_deg,
                f.tracking_out_of_view, f.target_lost_events, rested);
    if (objects_scored) {
      std::printf("%.0f%% objects, %.0f%% person, %.0f%% elsewhere\n", share("objects"), share("person"),
                  share("elsewhere"));
    } else {
      std::printf("%.0f%% person, %.0f%% objects or elsewhere (objects not scored: they moved)\n", share("person"),
                  share("objects") + share("elsewhere"));
    }
  }

  static void Check(const SoakFigures& f) {
    EXPECT_LE(f.longest_at_limit_s, kMaxAtLimitS) << f.worst;
    EXPECT_LE(f.longest_saccade_s, kMaxSaccadeS);
    EXPECT_LE(f.worst_azimuth_deg, kReachAzimuthDeg);
    EXPECT_EQ(f.tracking_out_of_view, 0);
  }

  fs::path egomap_;
  std::unique_ptr<GazedProcess> gazed_;
  std::unique_ptr<gaze::v1::Gaze::Stub> stub_;
};

TEST_F(GazeSoakTest, TenMinutesAloneInFastModeThenALookAtEveryEntry) {
  Start("fast");
  SoakFigures figures = LeaveAlone(600);
  Report("fast mode", figures);
  Check(figures);
  EXPECT_GE(figures.sim_s, 599);

  grpc::ClientContext context;
  gaze::v1::Egomap map;
  ASSERT_TRUE(stub_->GetEgomap(&context, gaze::v1::GetEgomapRequest(), &map).ok());
  // Every entry in reach that was last seen present: the egomap files an object's
  // re-sightings under one id and keeps anonymous ones only while recent, so ten minutes
  // leave a few entries, not hundreds.
  const Scorer scorer;
  // The events of the looks, so that one that fails can show what the gaze did meanwhile.
  std::mutex events_mutex;
  std::vector<gaze::v1::GazeEvent> look_events;
  grpc::ClientContext events_context;
  auto events = stub_->StreamGazeEvents(&events_context, gaze::v1::StreamGazeEventsRequest());
  std::thread recorder([&] {
    gaze::v1::GazeEvent event;
    while (events->Read(&event)) {
      const std::lock_guard lock(events_mutex);
      look_events.push_back(event);
    }
  });
  int in_reach = 0, reached = 0, found = 0;
  std::map<std::string, std::pair<int, int>> found_by_where;  // found again, of how many
  std::string failures;
  std::vector<gaze::v1::EgomapEntry> all(map.entries().begin(), map.entries().end());
  all.insert(all.end(), map.recent_fixations().begin(), map.recent_fixations().end());
  for (const gaze::v1::EgomapEntry& entry : all) {
    if (std::abs(entry.azimuth_deg()) > kReachAzimuthDeg || !entry.present()) continue;
    ++in_reach;
    const double az = Rad(entry.azimuth_deg()), el = Rad(entry.elevation_deg());
    const Eigen::Vector3d point = Eigen::Vector3d(map.origin_x(), map.origin_y(), map.origin_z()) +
                                  entry.distance_m() * Eigen::Vector3d(std::cos(el) * std::cos(az),
                                                                       std::cos(el) * std::sin(az), std::sin(el));
    auto& [found_here, entries_here] = found_by_where[scorer.Where(point)];
    ++entries_here;
    const double look_start_s = State().time_s();
    gaze::v1::LookAtRequest request;
    request.set_egomap_target(entry.target());
    grpc::ClientContext look;
    look.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
    gaze::v1::GazeState state;
    const grpc::Status status = stub_->LookAt(&look, request, &state);
    if (status.error_code() == grpc::StatusCode::NOT_FOUND && entry.target().rfind("target-", 0) == 0) {
      --in_reach, --entries_here;  // anonymous, not seen again for Egomap::Options::anonymous_keep_s: dropped meanwhile
      continue;
    }
    if (status.ok()) {
      ++reached;
      found += state.target() == entry.target();
      found_here += state.target() == entry.target();
    } else {
      const gaze::v1::GazeState s = State();
      char gaze[300];
      std::snprintf(gaze, sizeof gaze, "%.1f s of robot time after it began: mode %s, eyes %s, neck %s, target '%s' %s, "
                    "azimuth %.1f, elevation %.1f deg", s.time_s() - look_start_s, s.mode().c_str(),
                    s.eyes_done() ? "done" : "moving", s.neck_done() ? "done" : "moving", s.target().c_str(),
                    s.tracker_state().c_str(), s.gaze_azimuth_deg(), s.gaze_elevation_deg());
      failures += entry.target() + ": " + status.error_message() + "\n  " + gaze + "; its events:\n";
      const std::lock_guard lock(events_mutex);
      for (const gaze::v1::GazeEvent& event : look_events) {
        if (event.time_s() >= look_start_s) failures += "    " + event.ShortDebugString() + "\n";
      }
    }
  }
  events_context.TryCancel();
  recorder.join();
  std::printf("look --object over the egomap: %d of %d entries in reach reached, %d of them found there again "
              "(%zu entries and recent fixations in all); found again by where the entry is:", reached, in_reach, found,
              all.size());
  for (const auto& [where, counts] : found_by_where) std::printf(" %s %d of %d", where.c_str(), counts.first, counts.second);
  std::printf("\n");
  EXPECT_GT(in_reach, 0);
  const std::string log = gazed_->process().Stderr();
  EXPECT_EQ(reached, in_reach) << failures << "gazed's log, its end:\n" << log.substr(log.size() - std::min<size_t>(log.size(), 3000));
}

TEST_F(GazeSoakTest, TwoMinutesInRealtimeWithACpuHogBesideIt) {
  Start("realtime");
  SoakFigures figures = UnderLoad(120);
  Report("realtime with a CPU hog", figures);
  Check(figures);
  EXPECT_GE(figures.samples, 100) << "gazed should answer every sim second under load";
}

TEST_F(GazeSoakTest, TwoMinutesInRealtimeWithACpuHogAndObjectsStruckEveryFifteenSeconds) {
  Start("realtime", 15);
  SoakFigures figures = UnderLoad(120);
  // The scene file's object positions no longer say where the objects are.
  Report("realtime with a CPU hog, an object struck every 15 s", figures, false);
  Check(figures);
  EXPECT_GE(figures.samples, 100) << "gazed should answer every sim second under load";
}

}  // namespace
}  // namespace gazed::testing
