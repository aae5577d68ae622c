// The gaze system closed through the simulated head: saccade, smooth pursuit, VOR and
// refixation through the egomap. Each prints the figures it measures; truth (object
// positions, the eye poses) is used to set scenes up and to score, never by the loop.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <unistd.h>

#include <gtest/gtest.h>

#include "common/units.h"
#include "tests/tracking/closed_loop.h"

namespace gazed::tracking {
namespace {

constexpr double kDeg = Rad(1);

GazeLoop::Options RequestsOnly() {
  GazeLoop::Options options;
  options.follow_attention = false;  // only the test's requests steer gaze
  return options;
}

// Joint angles that look at `p` with the neck as far as it goes and the eyes the rest.
JointAngles LookingAt(const Eigen::Vector3d& p) {
  const HeadGeometry geometry;
  JointAngles q{};
  const std::array<double, 2> neck = OrientNeck(geometry, q, p);
  At(q, Joint::kNeckPan) = neck[0];
  At(q, Joint::kNeckTilt) = std::min(neck[1], 30 * kDeg);
  const EyeAngles eyes = FixateEyes(geometry, q, p);
  At(q, Joint::kEyeTilt) = eyes.tilt;
  At(q, Joint::kLeftEyePan) = eyes.left_pan;
  At(q, Joint::kRightEyePan) = eyes.right_pan;
  return q;
}

double Percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  return values[static_cast<size_t>(fraction * (values.size() - 1))];
}

// Angle between the left eye's optical axis and the direction to `p`.
double GazeError(const sim::SimWorld& world, const Eigen::Vector3d& p) {
  const Eigen::Isometry3d X = world.X_WorldEye(sim::Eye::kLeft);
  return std::acos(std::clamp((p - X.translation()).normalized().dot(X.linear().col(2)), -1.0, 1.0));
}

TEST(GazeSimTest, AttentionAndHabituationLeadTheGazeFromObjectToObject) {
  Egomap egomap(":memory:");
  ClosedLoop sim(GazeLoop::Options{}, LookingAt({0.55, 0, 0.78}), &egomap);
  std::map<uint16_t, int> settled_frames;  // truth id at the fovea -> frames, while fixating
  int fixating = 0, saccades = 0;
  sim.Run(15.0, [&](const LoopResult& result) {
    saccades += result.saccade_started;
    const GazeController& c = sim.control().controller();
    if (c.mode() != GazeMode::kFixate || !c.eyes_done() || result.track.state != TrackerState::kTracking) return;
    ++fixating;
    ++settled_frames[sim.TruthIdAtCentre()];
  });
  int on_objects = 0, on_person = 0;
  std::string seen;
  for (const auto& [id, frames] : settled_frames) {
    if (id >= 1 && id <= 4) {
      on_objects += frames;
      seen += sim.world().scene().objects[id - 1].id + " ";
    }
    if (id == sim::kPersonHeadTruthId || id == sim::kPersonTorsoTruthId) on_person += frames;
  }
  std::printf("attention over 15 s: %d saccades; fixating %d frames, %d of them on an object (%s), %d on the "
              "person; %zu egomap entries\n", saccades, fixating, on_objects, seen.c_str(), on_person,
              egomap.entries().size());
  EXPECT_GE(std::count(seen.begin(), seen.end(), ' '), 3)
      << "habituation should move attention to at least three of the four objects";
  // The rest fall on the table's corners (its brown is saturated too).
  EXPECT_GT(on_objects + on_person, 0.75 * fixating) << "gaze rests on things, not on the table or the wall";
  // Each object looked at is in the egomap where it is (stereo depth, torso frame): an
  // entry within its half-length of its centre, and a little.
  const Eigen::Vector3d origin = egomap.options().origin_Torso;
  const std::vector<sim::ObjectTruth> objects = sim.world().objects();
  for (const auto& [id, frames] : settled_frames) {
    if (id < 1 || id > 4) continue;
    const double reach = 0.5 * sim.world().scene().objects[id - 1].size.maxCoeff() + 0.02;
    double nearest = 1e9;
    for (const EgomapEntry& entry : egomap.entries()) {
      nearest = std::min(nearest, (entry.Point(origin) - objects[id - 1].X_WorldObject.translation()).norm());
    }
    EXPECT_LT(nearest, reach) << objects[id - 1].id;
  }
  EXPECT_GE(egomap.entries().size(), 3u);
}

// A requested target is held while it is tracked; released (a poke is over), attention
// leads the gaze on from it as from any other (the service's default run once stared at a
// poked bottle for minutes).
TEST(GazeSimTest, ARequestedTargetIsHeldUntilReleasedThenAttentionLeadsOn) {
  ClosedLoop sim(GazeLoop::Options{}, LookingAt({0.55, 0, 0.78}));
  const int cube = sim.ObjectIndex("cube");
  sim.loop().set_follow_attention(false);  // as the service does while a look or a poke runs
  sim.Run(0.1);
  sim.loop().LookAtPixel(sim.TruthPixel(cube));
  sim.Run(2.0);
  ASSERT_EQ(sim.TruthIdAtCentre(), cube + 1) << "on the cube as asked";
  sim.loop().set_follow_attention(true);
  const auto off_the_cube = [&](double seconds) {
    int away = 0, frames = 0;
    sim.Run(seconds, [&](const LoopResult&) {
      ++frames;
      away += sim.TruthIdAtCentre() != cube + 1;
    });
    return static_cast<double>(away) / frames;
  };
  const double held = off_the_cube(6.0);
  sim.loop().ReleaseRequest();
  const double released = off_the_cube(12.0);
  std::printf("share of frames with the fovea off the cube: held %.2f, released %.2f\n", held, released);
  EXPECT_LT(held, 0.05) << "a requested target is held";
  EXPECT_GT(released, 0.25) << "attention moved the gaze on";
}

TEST(GazeSimTest, SaccadeToATargetTwentyDegreesAway) {
  const Eigen::Vector3d ball(0.45, -0.25, 0.785);  // the scene's ball at rest (setup only)
  // Start looking at a point on the table 20 degrees to the ball's left.
  const HeadGeometry geometry;
  double lo = 0, hi = 0.8;
  for (int i = 0; i < 40; ++i) {
    const double y = 0.5 * (lo + hi);
    const Eigen::Vector3d p(ball.x(), ball.y() + y, ball.z());
    const Eigen::Vector3d eye = X_TorsoEye(geometry, LookingAt(p), Side::kLeft).translation();
    const double angle = std::acos((p - eye).normalized().dot((ball - eye).normalized()));
    (angle < 20 * kDeg ? lo : hi) = y;
  }
  ClosedLoop sim(RequestsOnly(), LookingAt({ball.x(), ball.y() + lo, ball.z()}));
  const int index = sim.ObjectIndex("ball");
  sim.Run(0.1);
  const double start_error = GazeError(sim.world(), sim.ObjectCentre(index));
  EXPECT_NEAR(start_error, 20 * kDeg, 1.5 * kDeg);

  // The request: look at the ball's pixel (as `gazectl look --pixel U V` would).
  sim.loop().LookAtPixel(sim.TruthPixel(index));
  const double t0 = sim.world().time_s();
  double eyes_on_target = -1, eyes_done = -1, neck_done = -1;
  sim.Run(1.5, {}, [&] {
    const double t = sim.world().time_s() - t0;
    const GazeController& c = sim.control().controller();
    if (eyes_on_target < 0 && GazeError(sim.world(), sim.ObjectCentre(index)) < 1 * kDeg) eyes_on_target = t;
    if (eyes_done < 0 && c.eyes_done()) eyes_done = t;
    if (neck_done < 0 && c.neck_done()) neck_done = t;
  });
  const double final_px = (sim.TruthPixel(index) - sim.camera().centre()).norm();
  // Vergence: the right eye converges on the same ball (depth from left/right disparity).
  const double right_px = (sim.TruthPixel(index, sim::Eye::kRight) - sim.camera().centre()).norm();
  std::printf("saccade %.1f deg: eyes within 1 deg of the ball %.3f s, eyes done (0.1 deg) %.3f s, "
              "neck done (0.5 deg) %.3f s, final error %.2f px (right eye, verged: %.2f px)\n",
              start_error / kDeg, eyes_on_target, eyes_done, neck_done, final_px, right_px);
  EXPECT_GT(eyes_on_target, 0);
  EXPECT_LT(eyes_on_target, 0.4);
  EXPECT_GT(eyes_done, 0.2);
  EXPECT_GT(neck_done, eyes_done) << "the neck catches up after the eyes";
  EXPECT_LT(neck_done, 1.3);
  EXPECT_LT(final_px, 3.0);
  EXPECT_LT(right_px, 3.0);
}

TEST(GazeSimTest, SmoothPursuitOfABallRollingAcrossTheTable) {
  ClosedLoop* sim_ptr = nullptr;
  const Eigen::Vector3d start(0.80, 0.30, 0.785);  // beyond the other objects: nothing in its way
  ClosedLoop sim(RequestsOnly(), LookingAt(start));
  sim_ptr = &sim;
  const int index = sim.ObjectIndex("ball");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = start;
  sim.Override(index, X);
  sim.Run(0.1);
  sim.loop().LookAtPixel(sim.TruthPixel(index));
  sim.Run(1.0);
  ASSERT_EQ(sim.loop().tracker().state(), TrackerState::kTracking);

  const double speed = 0.3, duration = 2.0, t0 = sim.world().time_s();
  std::vector<double> errors;
  int lost_frames = 0;
  sim.Run(duration, [&](const LoopResult& result) {
    errors.push_back((sim_ptr->TruthPixel(index) - sim_ptr->camera().centre()).norm());
    lost_frames += result.track.state == TrackerState::kLost;
  }, [&] {
    X.translation() = start - Eigen::Vector3d(0, speed * std::min(duration, sim_ptr->world().time_s() - t0), 0);
    sim_ptr->Override(index, X);
  });
  // Score from the first frame after motion onset onwards: all of it.
  const double median = Percentile(errors, 0.5), p95 = Percentile(errors, 0.95);
  std::printf("pursuit at %.2f m/s over %.1f s (%zu frames): error median %.2f px, p95 %.2f px, max %.2f px\n",
              speed, duration, errors.size(), median, p95, Percentile(errors, 1.0));
  EXPECT_EQ(lost_frames, 0);
  EXPECT_LT(median, 3.0);
  EXPECT_LT(p95, 6.0);
}

struct VorFigures {
  double gain;            // -(eye pan velocity) / (neck pan velocity), least squares
  double slip_rms_px_s;   // image velocity of the fixated world point
  double drift_rms_px;    // its distance from the image centre
};

VorFigures MeasureVor(double vor_gain, double okr_gain) {
  GazeLoop::Options options = RequestsOnly();
  options.controller.drive_neck = false;
  options.controller.vor_gain = vor_gain;
  options.controller.okr_gain = okr_gain;
  ClosedLoop sim(options, JointAngles{});
  sim.Run(0.1);
  // The world point at the image centre 1.3 m away (the person across the table).
  const Eigen::Vector3d p = sim.world().X_WorldEye(sim::Eye::kLeft) * Eigen::Vector3d(0, 0, 1.3);
  const double amplitude = 10 * kDeg, hz = 1.0, t0 = sim.world().time_s();
  sim.ScriptNeckPan([&](double t) { return amplitude * std::sin(2 * M_PI * hz * (t - t0)); });
  double sum_en = 0, sum_nn = 0, slip_sq = 0, drift_sq = 0;
  int ticks = 0, frames = 0;
  std::optional<Eigen::Vector2d> last;
  auto pixel = [&] {
    return sim.camera().Project(sim.world().X_WorldEye(sim::Eye::kLeft).inverse() * p).value();
  };
  sim.Run(4.0, [&](const LoopResult&) {
    if (sim.world().time_s() - t0 < 1.0) return;  // past the start transient
    const Eigen::Vector2d uv = pixel();
    if (last) slip_sq += ((uv - *last) / (ClosedLoop::kStepsPerFrame * 1e-3)).squaredNorm();
    drift_sq += (uv - sim.camera().centre()).squaredNorm();
    last = uv;
    ++frames;
  }, [&] {
    if (sim.world().time_s() - t0 < 1.0) return;
    const double neck = sim.world().head_joint(sim::HeadJoint::kNeckPan).qdot_rad_s;
    sum_en += sim.world().head_joint(sim::HeadJoint::kLeftEyePan).qdot_rad_s * neck;
    sum_nn += neck * neck;
    ++ticks;
  });
  return {-sum_en / sum_nn, std::sqrt(slip_sq / (frames - 1)), std::sqrt(drift_sq / frames)};
}

TEST(GazeSimTest, VestibuloOcularReflexWhileTheNeckIsDrivenSinusoidally) {
  const VorFigures vor = MeasureVor(1.0, 0.0), both = MeasureVor(1.0, 0.5), half = MeasureVor(0.5, 0.0);
  // Without the reflex the point would slip at up to 2 pi 10 deg/s = 60 deg/s (~300 px/s).
  std::printf("VOR (neck pan 10 deg at 1 Hz, no visual target): gain %.3f, slip %.1f px/s rms, "
              "drift %.2f px rms; VOR + OKR: gain %.3f, slip %.1f px/s, drift %.2f px; VOR gain set to 0.5: "
              "gain %.3f, slip %.1f px/s\n",
              vor.gain, vor.slip_rms_px_s, vor.drift_rms_px, both.gain, both.slip_rms_px_s, both.drift_rms_px,
              half.gain, half.slip_rms_px_s);
  EXPECT_GE(vor.gain, 0.95);
  EXPECT_LE(vor.gain, 1.05);
  EXPECT_NEAR(half.gain, 0.5, 0.05) << "the gain setting is obeyed";
  EXPECT_LT(vor.slip_rms_px_s, 0.2 * half.slip_rms_px_s);
  // Perfect rotation leaves the slip of the eye's translation (the eye is ~0.1 m off the
  // neck axis, so a point 1.3 m away needs a gain of ~1.07); the opto-kinetic response
  // takes part of it out.
  EXPECT_LT(both.slip_rms_px_s, vor.slip_rms_px_s);
}

TEST(GazeSimTest, RefixationThroughTheEgomapAndARemovedObjectNoticed) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("gaze_sim_egomap_" + std::to_string(getpid()) + ".db")).string();
  std::filesystem::remove(path);
  Egomap egomap(path);
  const Eigen::Vector3d ball(0.45, -0.25, 0.785);
  ClosedLoop sim(RequestsOnly(), LookingAt(ball + Eigen::Vector3d(0, 0.05, 0)), &egomap);
  const int index = sim.ObjectIndex("ball");
  sim.Run(0.1);
  sim.loop().LookAtPixel(sim.TruthPixel(index));
  sim.Run(1.5);
  const std::string target = sim.loop().target();
  const std::optional<EgomapEntry> entry = egomap.Find(target);
  ASSERT_TRUE(entry.has_value()) << "the fixated ball was not recorded";
  EXPECT_TRUE(entry->present);

  sim.loop().LookAtDirection({35 * kDeg, -30 * kDeg});
  sim.Run(1.5);
  const double away = GazeError(sim.world(), sim.ObjectCentre(index));
  EXPECT_GT(away, 25 * kDeg);
  EXPECT_TRUE(sim.control().controller().eyes_done());
  EXPECT_TRUE(sim.control().controller().neck_done()) << "the neck finishes its move with no target to fixate";

  sim.loop().Refixate(*entry);
  const double t0 = sim.world().time_s();
  double found_at = -1, on_target_at = -1;
  sim.Run(2.0, [&](const LoopResult& result) {
    if (result.refixation == Refixation::kFound) found_at = sim.world().time_s() - t0;
  }, [&] {
    if (on_target_at < 0 && GazeError(sim.world(), sim.ObjectCentre(index)) < 1 * kDeg) {
      on_target_at = sim.world().time_s() - t0;
    }
  });
  const double error = GazeError(sim.world(), sim.ObjectCentre(index));
  std::printf("refixation from %.1f deg away: found by local search %.3f s, within 1 deg %.3f s, "
              "final error %.3f deg (%.2f px)\n",
              away / kDeg, found_at, on_target_at, error / kDeg,
              (sim.TruthPixel(index) - sim.camera().centre()).norm());
  EXPECT_GT(found_at, 0);
  EXPECT_GT(on_target_at, 0);
  EXPECT_LT(error, 1 * kDeg);
  EXPECT_EQ(sim.loop().target(), target);

  // Take the ball away while the robot looks elsewhere: the refixation finds it gone.
  sim.loop().LookAtDirection({35 * kDeg, -30 * kDeg});
  sim.Run(1.5);
  Eigen::Isometry3d gone = Eigen::Isometry3d::Identity();
  gone.translation() = Eigen::Vector3d(0.45, -0.25, -3);
  sim.Override(index, gone);
  sim.loop().Refixate(*egomap.Find(target));
  bool absent = false;
  sim.Run(2.0, [&](const LoopResult& result) { absent = absent || result.refixation == Refixation::kAbsent; });
  EXPECT_TRUE(absent);
  EXPECT_FALSE(egomap.Find(target)->present);
  std::filesystem::remove(path);
}

// Eyes that never land within eyes_done_rad (as when a loaded machine's ticks come late):
// every saccade is given up late, and a refixation still looks where the eyes got to and
// ends, found, instead of waiting for a landing that never comes.
TEST(GazeSimTest, ARefixationWhoseSaccadeIsLateStillSearchesAndEnds) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("gaze_sim_late_" + std::to_string(getpid()) + ".db")).string();
  std::filesystem::remove(path);
  Egomap egomap(path);
  const Eigen::Vector3d ball(0.45, -0.25, 0.785);
  std::string target;
  {
    ClosedLoop sim(RequestsOnly(), LookingAt(ball + Eigen::Vector3d(0, 0.05, 0)), &egomap);
    sim.Run(0.1);
    sim.loop().LookAtPixel(sim.TruthPixel(sim.ObjectIndex("ball")));
    sim.Run(1.5);
    target = sim.loop().target();
    ASSERT_TRUE(egomap.Find(target).has_value()) << "the fixated ball was not recorded";
  }
  GazeLoop::Options never_lands = RequestsOnly();
  never_lands.controller.eyes_done_rad = 1e-9;
  ClosedLoop sim(never_lands, LookingAt(Eigen::Vector3d(0.6, 0.3, 0.9)), &egomap);
  const int index = sim.ObjectIndex("ball");
  sim.Run(0.1);
  sim.loop().Refixate(*egomap.Find(target));
  Refixation ended = Refixation::kNone;
  bool missed = false;
  sim.Run(3.0, [&](const LoopResult& result) {
    if (ended == Refixation::kNone) ended = result.refixation;
  }, [&] { missed = missed || sim.control().controller().failure() == GazeFailure::kSaccadeMissed; });
  EXPECT_TRUE(missed) << "the saccade landed: the test no longer tests a late one";
  EXPECT_EQ(ended, Refixation::kFound);
  EXPECT_EQ(sim.loop().target(), target);
  EXPECT_LT(GazeError(sim.world(), sim.ObjectCentre(index)), 2 * kDeg);
  std::filesystem::remove(path);
}

// An anonymous entry can be dropped from the egomap while a refixation is on its way to it
// (Egomap::Options::anonymous_keep_s). Nothing is there any more either, so the search
// marks it absent, which fails; the search ends all the same, and says why.
TEST(GazeSimTest, ARefixationWhoseEntryIsDroppedOnTheWayEndsAbsent) {
  Egomap egomap(":memory:");
  const Eigen::Vector3d ball(0.45, -0.25, 0.785);
  ClosedLoop sim(RequestsOnly(), LookingAt(ball + Eigen::Vector3d(0, 0.05, 0)), &egomap);
  sim.Run(0.1);
  sim.loop().LookAtPixel(sim.TruthPixel(sim.ObjectIndex("ball")));
  sim.Run(1.5);
  const std::optional<EgomapEntry> entry = egomap.Find(sim.loop().target());
  ASSERT_TRUE(entry.has_value()) << "the fixated ball was not recorded";
  sim.loop().LookAtDirection({Rad(30), Rad(-10)});
  sim.Run(1.0);
  sim.loop().Refixate(*entry);
  ASSERT_TRUE(egomap.Remove(entry->target));
  sim.world().Place("ball", std::nullopt);
  Refixation ended = Refixation::kNone;
  std::optional<std::string> why;
  sim.Run(2.0, [&](const LoopResult& result) {
    if (ended != Refixation::kNone) return;
    ended = result.refixation;
    why = result.egomap_error;
  });
  EXPECT_EQ(ended, Refixation::kAbsent);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("no target '" + entry->target + "'"), std::string::npos) << *why;
}

// A saccade given up a moment after the eyes' trajectory ends, before the servos can land
// them: pursuit then holds a tracked ball, whose goal moves with every frame's measurement,
// and the eyes still count as done once they are on it, so what waits on them ends.
TEST(GazeSimTest, ALateSaccadeOnATrackedTargetIsDoneOnceTheEyesAreOnIt) {
  Egomap egomap(":memory:");
  const Eigen::Vector3d ball(0.45, -0.25, 0.785);
  GazeLoop::Options options = RequestsOnly();
  options.controller.eye_trajectory_s = options.controller.neck_trajectory_s = 0.03;  // quicker than the servos
  options.controller.saccade_late_s = 1e-3;
  ClosedLoop sim(options, LookingAt(ball + Eigen::Vector3d(0, 0.12, 0)), &egomap);
  const int index = sim.ObjectIndex("ball");
  sim.Run(0.1);
  sim.loop().LookAtPixel(sim.TruthPixel(index));
  bool missed = false;
  double done_s = -1;
  const double start = sim.world().time_s();
  sim.Run(3.0, {}, [&] {
    const GazeController& c = sim.control().controller();
    missed = missed || c.failure() == GazeFailure::kSaccadeMissed;
    if (done_s < 0 && c.eyes_done()) done_s = sim.world().time_s() - start;
  });
  std::printf("late saccade onto the tracked ball: done after %.2f s\n", done_s);
  ASSERT_TRUE(missed) << "the saccade landed: the test no longer tests a late one";
  EXPECT_GT(done_s, 0) << "the eyes never counted as done on the tracked ball";
  EXPECT_EQ(sim.loop().tracker().state(), TrackerState::kTracking);
  EXPECT_LT(GazeError(sim.world(), sim.ObjectCentre(index)), 1 * kDeg);
}

// Recognition names a fixation for the egomap and finds a named entry again wherever it
// is in view (thesis 8.6). Here the truth stands in for recognition (tested on its own):
// the ball is "objects/7" within 12 px of where it is.
// Recognition misses the ball on the frame the fixation is filed, and on the next ask;
// asked again while the ball is tracked, it names it, and the named entry takes the place
// of the anonymous one.
TEST(GazeSimTest, AFixationRecognitionMissesIsAskedAboutAgain) {
  Egomap egomap(":memory:");
  const Eigen::Vector3d ball(0.45, -0.25, 0.785);
  GazeLoop::Options options = RequestsOnly();
  int asked = 0;
  options.identify = [&](const cv::Mat&, cv::Point) { return ++asked <= 2 ? "" : "objects/7"; };
  ClosedLoop sim(options, LookingAt(ball + Eigen::Vector3d(0, 0.05, 0)), &egomap);
  sim.Run(0.1);
  sim.loop().LookAtPixel(sim.TruthPixel(sim.ObjectIndex("ball")));
  sim.Run(2.0);
  EXPECT_EQ(asked, 3) << "filed, asked again, named";
  EXPECT_EQ(sim.loop().target(), "objects/7");
  ASSERT_EQ(egomap.entries().size(), 1u);
  EXPECT_EQ(egomap.entries()[0].target, "objects/7");
  GazeLoop::Options bad = RequestsOnly();
  bad.identify_every = 0;
  EXPECT_FALSE(bad.IsValid(nullptr));
}

TEST(GazeSimTest, ANamedObjectIsFiledUnderItsNameAndFoundWhereRecognitionSeesIt) {
  Egomap egomap(":memory:");
  const Eigen::Vector3d ball(0.45, -0.25, 0.785);
  GazeLoop::Options options = RequestsOnly();
  ClosedLoop* loop = nullptr;
  int index = 0;
  int located = 0;
  options.identify = [&](const cv::Mat&, cv::Point px) {
    return (loop->TruthPixel(index) - Eigen::Vector2d(px.x, px.y)).norm() < 12 ? "objects/7" : "";
  };
  options.locate = [&](const cv::Mat&, const std::string& id) -> std::optional<cv::Point> {
    const Eigen::Vector2d uv = loop->TruthPixel(index);
    if (id != "objects/7" || uv.x() < 0 || uv.y() < 0 || uv.x() >= 320 || uv.y() >= 240) return std::nullopt;
    ++located;
    return cv::Point(static_cast<int>(uv.x()), static_cast<int>(uv.y()));
  };
  ClosedLoop sim(options, LookingAt(ball + Eigen::Vector3d(0, 0.05, 0)), &egomap);
  loop = &sim;
  index = sim.ObjectIndex("ball");
  sim.Run(0.1);
  sim.loop().LookAtPixel(sim.TruthPixel(index));
  sim.Run(1.5);
  EXPECT_EQ(sim.loop().target(), "objects/7") << "the tracked target takes the object's name";
  ASSERT_TRUE(egomap.Find("objects/7").has_value());
  EXPECT_EQ(egomap.entries().size(), 1u) << "no anonymous entry beside it";

  // While the robot looks away the ball is moved 12 cm: farther than the colour search
  // near where it was reaches, but in view once the gaze is back.
  sim.loop().LookAtDirection({35 * kDeg, -30 * kDeg});
  sim.Run(1.5);
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.translation() = ball + Eigen::Vector3d(0.04, 0.11, 0);
  sim.Override(index, moved);
  sim.loop().Refixate(*egomap.Find("objects/7"));
  bool found = false;
  sim.Run(2.5, [&](const LoopResult& result) { found = found || result.refixation == Refixation::kFound; });
  EXPECT_TRUE(found);
  EXPECT_GT(located, 0) << "recognition was asked";
  EXPECT_LT(GazeError(sim.world(), sim.ObjectCentre(index)), 1 * kDeg) << "on the ball where it is now";
  EXPECT_EQ(sim.loop().target(), "objects/7");
}

}  // namespace
}  // namespace gazed::tracking
