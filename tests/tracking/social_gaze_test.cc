// Social gaze (thesis 8.3): the person across the table is out of view while the robot
// looks at the table; a look for the person, asked for or a glance of attention's own,
// finds the face with the face detector and tracks it. Truth (id images) scores only.
#include <cstdio>

#include <gtest/gtest.h>

#include "common/units.h"
#include "tests/tracking/closed_loop.h"

namespace gazed::tracking {
namespace {

constexpr double kDeg = Rad(1);

// Down at the table and to the side, the person out of view.
JointAngles LookingAtTheTable() {
  JointAngles start{};
  At(start, Joint::kNeckPan) = 35 * kDeg;
  At(start, Joint::kNeckTilt) = 25 * kDeg;
  return start;
}

bool PersonInView(const cv::Mat& ids) { return cv::countNonZero(ids == sim::kPersonHeadTruthId) > 0; }

TEST(SocialGazeTest, ALookForThePersonFindsTheFaceAcrossTheTable) {
  ClosedLoop sim(GazeLoop::Options{}, LookingAtTheTable());
  sim.loop().set_follow_attention(false);
  sim.Run(1.0);
  cv::Mat ids;
  sim.Frame(&ids);
  ASSERT_FALSE(PersonInView(ids)) << "the scene should start with the person out of view";
  EXPECT_FALSE(sim.loop().person().has_value());

  sim.loop().LookAtPerson();
  int found = 0, absent = 0;
  sim.Run(3.0, [&](const LoopResult& result) {
    found += result.person == Refixation::kFound;
    absent += result.person == Refixation::kAbsent;
  });
  EXPECT_EQ(found, 1);
  EXPECT_EQ(absent, 0);
  EXPECT_EQ(sim.loop().target(), "person");
  ASSERT_TRUE(sim.loop().person().has_value());
  const Tracker& tracker = sim.loop().tracker();
  ASSERT_EQ(tracker.state(), TrackerState::kTracking);
  EXPECT_EQ(sim.delivered_ids().at<uint16_t>(cv::Point(tracker.pixel())), sim::kPersonHeadTruthId)
      << "the tracker holds the face";
  // The face's distance comes from its size: the person's head is 1.35 m across the table.
  const double distance = (sim.loop().person()->p_Torso - Eigen::Vector3d(0.1, 0, 1.4)).norm();
  EXPECT_NEAR(distance, 1.3, 0.35);
}

TEST(SocialGazeTest, LeftAloneTheGazeGlancesAtThePersonFromTimeToTime) {
  GazeLoop::Options options;
  options.social_glance_s = 10;
  const double seconds = 60;
  ClosedLoop sim(options, LookingAtTheTable());
  int frames = 0, person_in_view = 0, tracking_person = 0, glances = 0, found = 0;
  sim.Run(seconds, [&](const LoopResult& result) {
    ++frames;
    person_in_view += PersonInView(sim.delivered_ids());
    tracking_person += result.target == "person" && result.track.state == TrackerState::kTracking;
    glances += result.social_glance;
    found += result.person == Refixation::kFound;
  });
  std::printf("%.0f s alone, glances every %.0f s without a face: %d glances, %d found the face; the face in "
              "view %.0f%% of %d frames, tracked %.0f%%\n",
              seconds, options.social_glance_s, glances, found, 100.0 * person_in_view / frames, frames,
              100.0 * tracking_person / frames);
  EXPECT_GE(glances, 2) << "no face in view for 10 s brings a glance";
  EXPECT_GE(found, 1);
  EXPECT_GT(tracking_person, 0);
  EXPECT_LT(tracking_person, frames / 2) << "attention moves on from the person too";
}

}  // namespace
}  // namespace gazed::tracking
