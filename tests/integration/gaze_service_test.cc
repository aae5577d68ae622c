// The gaze in the service, as a client drives it: LookAt over gRPC on the simulated head,
// the event stream, the egomap in its SQLite file, run-time settings, the DDS topics, and
// a clear error for every bad request.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <thread>
#include <utility>

#include <gtest/gtest.h>

#include "common/units.h"
#include "gaze/v1/gaze.grpc.pb.h"
#include "gaze_msgs/msg/GazeStatePubSubTypes.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/topics.h"
#include "tests/integration/gazed_fixture.h"

namespace gazed::testing {
namespace {

namespace fs = std::filesystem;

class GazeServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    egomap_ = fs::temp_directory_path() / ("gaze_service_test_" + std::to_string(getpid()) + ".sqlite");
    gazed_ = std::make_unique<GazedProcess>(std::vector<std::string>{
        "--set", "camera.source=sim", "--set", "sim.mode=fast", "--set", "egomap.path=" + egomap_.string()});
    ASSERT_TRUE(gazed_->serving()) << gazed_->process().Stderr();
    stub_ = gaze::v1::Gaze::NewStub(gazed_->channel());
  }
  void TearDown() override {
    gazed_.reset();
    fs::remove(egomap_);
  }

  grpc::Status Look(const gaze::v1::LookAtRequest& request, gaze::v1::GazeState* state, int seconds = 20) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(seconds));
    return stub_->LookAt(&context, request, state);
  }
  static gaze::v1::LookAtRequest Direction(double azimuth_deg, double elevation_deg) {
    gaze::v1::LookAtRequest request;
    request.mutable_direction()->set_azimuth_deg(azimuth_deg);
    request.mutable_direction()->set_elevation_deg(elevation_deg);
    return request;
  }

  fs::path egomap_;
  std::unique_ptr<GazedProcess> gazed_;
  std::unique_ptr<gaze::v1::Gaze::Stub> stub_;
};

TEST_F(GazeServiceTest, ASimResetStartsTheGazeAfresh) {
  gaze::v1::GazeState looked;
  ASSERT_TRUE(Look(Direction(30, -20), &looked).ok());
  gaze::v1::SimClock clock;
  grpc::ClientContext pause, reset, get;
  ASSERT_TRUE(stub_->PauseSim(&pause, gaze::v1::PauseSimRequest(), &clock).ok());  // no frame moves it after
  ASSERT_TRUE(stub_->ResetSim(&reset, gaze::v1::ResetSimRequest(), &clock).ok());
  gaze::v1::GazeState after;
  ASSERT_TRUE(stub_->GetGazeState(&get, gaze::v1::GetGazeStateRequest(), &after).ok());
  EXPECT_EQ(after.mode(), "hold");
  EXPECT_EQ(after.target(), "");
  EXPECT_EQ(after.tracker_state(), "idle");
  EXPECT_LT(after.time_s(), 0.01) << "the gaze's clock is the reset world's";
  EXPECT_LT(std::abs(after.gaze_azimuth_deg()), 5) << "back at the rest pose, not the look's 30 deg";
  // Paused, the reset world has no frame yet: a pixel refers to nothing (fuzzing found that
  // this once killed gazed).
  gaze::v1::LookAtRequest pixel;
  pixel.mutable_pixel()->set_u(160);
  pixel.mutable_pixel()->set_v(120);
  const grpc::Status too_soon = Look(pixel, &looked, 5);
  EXPECT_EQ(too_soon.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << too_soon.error_message();
  EXPECT_NE(too_soon.error_message().find("since the start or the last sim reset"), std::string::npos)
      << too_soon.error_message();
  gaze::v1::Status status;
  grpc::ClientContext alive;
  EXPECT_TRUE(stub_->GetStatus(&alive, gaze::v1::GetStatusRequest(), &status).ok()) << "gazed is still up";
}

TEST_F(GazeServiceTest, LookAtADirectionReturnsOnFixationWithTheEventsOnTheStream) {
  grpc::ClientContext events_context;
  events_context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  gaze::v1::StreamGazeEventsRequest events_request;
  auto events = stub_->StreamGazeEvents(&events_context, events_request);
  // The call is served from when gazed takes it: give it a moment before the look.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));

  gaze::v1::GazeState state;
  const grpc::Status status = Look(Direction(20, -10), &state);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_TRUE(state.eyes_done());
  EXPECT_TRUE(state.neck_done());
  // The left eye's optical axis, within a degree of the request.
  EXPECT_NEAR(state.gaze_azimuth_deg(), 20, 1);
  EXPECT_NEAR(state.gaze_elevation_deg(), -10, 1);
  EXPECT_EQ(state.joint_name_size(), 7);

  bool onset = false, done = false;
  gaze::v1::GazeEvent event;
  while (!(onset && done) && events->Read(&event)) {
    onset |= event.kind() == "motion_onset";
    done |= onset && event.kind() == "motion_done";
  }
  EXPECT_TRUE(onset && done) << "motion onset and done reach the stream";
  events_context.TryCancel();
}

// A neck time shorter than the neck can turn (a 160 deg swing in 0.25 s asks for several
// times its top speed): each saccade is late, and each look still ends on its direction,
// with the neck settled, instead of waiting out the call's deadline or swinging.
TEST_F(GazeServiceTest, LooksTooFastForTheNeckEndOnTheirDirectionAfterAll) {
  gaze::v1::GazeParams quick, now;
  quick.set_neck_trajectory_s(0.25);
  grpc::ClientContext set_context;
  ASSERT_TRUE(stub_->SetGazeParams(&set_context, quick, &now).ok());
  grpc::ClientContext events_context;
  events_context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  auto events = stub_->StreamGazeEvents(&events_context, gaze::v1::StreamGazeEventsRequest());
  std::atomic<int> missed{0};
  std::thread reader([&] {
    gaze::v1::GazeEvent event;
    while (events->Read(&event)) missed += event.kind() == "saccade_missed";
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  for (const auto& [azimuth, elevation] : {std::pair{100, 0}, {-60, -20}, {80, 10}, {-100, -10}}) {
    gaze::v1::GazeState state;
    const grpc::Status status = Look(Direction(azimuth, elevation), &state, 10);
    ASSERT_TRUE(status.ok()) << "look at (" << azimuth << ", " << elevation << "): " << status.error_message();
    EXPECT_TRUE(state.eyes_done() && state.neck_done()) << azimuth;
    EXPECT_NEAR(state.gaze_azimuth_deg(), azimuth, 1);
    EXPECT_NEAR(state.gaze_elevation_deg(), elevation, 1);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the last events on their way
  events_context.TryCancel();
  reader.join();
  EXPECT_GT(missed, 0) << "every saccade landed in time: the test no longer tests late ones";
}

TEST_F(GazeServiceTest, BadRequestsGetTheRightCodeAndSayWhy) {
  gaze::v1::GazeState state;
  grpc::Status status = Look(Direction(std::nan(""), 0), &state);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
  status = Look(Direction(170, 0), &state);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::OUT_OF_RANGE);
  EXPECT_NE(status.error_message().find("out of the head's reach"), std::string::npos) << status.error_message();
  gaze::v1::LookAtRequest pixel;
  pixel.mutable_pixel()->set_u(-5);
  pixel.mutable_pixel()->set_v(10);
  status = Look(pixel, &state);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("is not in the 320x240 image"), std::string::npos) << status.error_message();
  gaze::v1::LookAtRequest unknown;
  unknown.set_egomap_target("nothing-here");
  status = Look(unknown, &state);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_NE(status.error_message().find("no egomap entry 'nothing-here'"), std::string::npos) << status.error_message();
  status = Look(gaze::v1::LookAtRequest(), &state);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);

  gaze::v1::GazeParams params, now;
  params.set_eye_trajectory_s(0.3);
  params.set_neck_trajectory_s(1.0);
  params.set_vor_gain(0.9);
  grpc::ClientContext set_context;
  ASSERT_TRUE(stub_->SetGazeParams(&set_context, params, &now).ok());
  EXPECT_DOUBLE_EQ(now.eye_trajectory_s(), 0.3);
  EXPECT_DOUBLE_EQ(now.neck_trajectory_s(), 1.0);
  EXPECT_DOUBLE_EQ(now.vor_gain(), 0.9);
  gaze::v1::GazeParams bad;
  bad.set_neck_trajectory_s(0.1);  // shorter than the eyes'
  grpc::ClientContext bad_context;
  EXPECT_EQ(stub_->SetGazeParams(&bad_context, bad, &now).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  gaze::v1::GazeParams nan;
  nan.set_vor_gain(std::nan(""));
  grpc::ClientContext nan_context;
  EXPECT_EQ(stub_->SetGazeParams(&nan_context, nan, &now).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

TEST_F(GazeServiceTest, WhatAttentionFixatesIsListedAsRecentAndCanBeRefixated) {
  gaze::v1::Egomap map;
  for (int attempt = 0; attempt < 200 && map.recent_fixations_size() == 0; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    grpc::ClientContext context;
    ASSERT_TRUE(stub_->GetEgomap(&context, {}, &map).ok());
  }
  ASSERT_GT(map.recent_fixations_size(), 0) << "attention fixates something on the table within 20 s";
  EXPECT_EQ(map.path(), egomap_.string());
  EXPECT_TRUE(fs::exists(egomap_)) << "the egomap is a real SQLite file";
  EXPECT_EQ(map.recent_keep_s(), 30);
  // Nothing is known yet: the map itself holds at most the person (thesis 8.6: familiar things only).
  for (const gaze::v1::EgomapEntry& entry : map.entries()) EXPECT_EQ(entry.target(), "person");
  for (const gaze::v1::EgomapEntry& entry : map.recent_fixations()) EXPECT_EQ(entry.target().rfind("target-", 0), 0u);

  gaze::v1::GazeState away;
  const grpc::Status away_status = Look(Direction(-40, 10), &away);
  ASSERT_TRUE(away_status.ok()) << away_status.error_message();
  gaze::v1::LookAtRequest back;
  back.set_egomap_target(map.recent_fixations(0).target());
  gaze::v1::GazeState state;
  const grpc::Status status = Look(back, &state);
  ASSERT_TRUE(status.ok()) << status.error_message();
  // The entry's direction is taken from the egomap's origin; the left eye sees the same point from a few cm
  // aside, which at table distance is several degrees of parallax, so the fixation point is what is compared.
  const double fixation_azimuth_deg =
      Deg(std::atan2(state.fixation_y() - map.origin_y(), state.fixation_x() - map.origin_x()));
  EXPECT_NEAR(fixation_azimuth_deg, map.recent_fixations(0).azimuth_deg(), 5) << "back where it was seen";
  EXPECT_NEAR(state.gaze_azimuth_deg(), map.recent_fixations(0).azimuth_deg(), 15) << "the eyes went there too";

  const Completed egomap = testing::Run({GAZECTL_BINARY, "--address", gazed_->address(), "egomap"});
  EXPECT_EQ(egomap.exit_code, 0) << egomap.err;
  EXPECT_NE(egomap.out.find(map.recent_fixations(0).target()), std::string::npos) << egomap.out;
  EXPECT_NE(egomap.out.find(" s ago"), std::string::npos) << "wall-clock age beside robot time: " << egomap.out;
  EXPECT_GT(map.recent_fixations(0).seen_unix_s(), 1.7e9);
}

TEST_F(GazeServiceTest, ALookForThePersonTurnsToTheFaceAcrossTheTableAndTracksIt) {
  gaze::v1::GazeState down;
  ASSERT_TRUE(Look(Direction(35, -30), &down).ok());  // at the table, the person out of view
  gaze::v1::LookAtRequest person;
  person.set_person(true);
  gaze::v1::GazeState state;
  const grpc::Status status = Look(person, &state);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(state.target(), "person") << "a face across the table, straight ahead";
  EXPECT_EQ(state.tracker_state(), "tracking");
  EXPECT_NEAR(state.gaze_azimuth_deg(), 0, 10);
  EXPECT_GT(state.fixation_x(), 0.8) << "the face is across the table, not on it";

  const Completed look = testing::Run({GAZECTL_BINARY, "--address", gazed_->address(), "look", "--person"});
  EXPECT_EQ(look.exit_code, 0) << look.err;
  EXPECT_NE(look.out.find("target person"), std::string::npos) << look.out;

  gaze::v1::LookAtRequest not_person;
  not_person.set_person(false);
  EXPECT_EQ(Look(not_person, &state).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

// The person's name, found with gazectl from a glance at the table (thesis 10.2, "find
// <name>" looks for the face it was given to); the find is on the result stream, which
// gazectl resumes from where a client left it.
TEST_F(GazeServiceTest, APersonNamedIsFoundByNameWithGazectlAndTheFindIsOnTheStream) {
  const auto gazectl = [&](std::vector<std::string> args) {
    args.insert(args.begin(), {GAZECTL_BINARY, "--address", gazed_->address()});
    return testing::Run(args);
  };
  gaze::v1::SubscribeRequest first;  // where the stream is now
  first.set_max_events(1);
  grpc::ClientContext first_context;
  first_context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
  gaze::v1::Event now;
  ASSERT_TRUE(stub_->Subscribe(&first_context, first)->Read(&now));
  const Completed named = gazectl({"name", "anna", "--object", "person"});
  ASSERT_EQ(named.exit_code, 0) << named.err;
  EXPECT_NE(named.out.find("associated"), std::string::npos) << named.out;
  gaze::v1::GazeState down;
  ASSERT_TRUE(Look(Direction(35, -30), &down).ok());  // at the table, the person out of view

  const Completed found = gazectl({"--timeout", "60", "find", "anna"});
  ASSERT_EQ(found.exit_code, 0) << found.err;
  EXPECT_NE(found.out.find("'anna' is person"), std::string::npos) << found.out;
  gaze::v1::GazeState state;
  grpc::ClientContext state_context;
  ASSERT_TRUE(stub_->GetGazeState(&state_context, {}, &state).ok());
  EXPECT_EQ(state.target(), "person") << "the find fixates the face";
  EXPECT_NEAR(state.gaze_azimuth_deg(), 0, 10);
  const Completed never = gazectl({"find", "unicorn"});
  EXPECT_EQ(never.exit_code, 1);
  EXPECT_NE(never.err.find("NOT_FOUND (NEVER_NAMED"), std::string::npos) << never.err;
  EXPECT_NE(never.err.find("has never been named"), std::string::npos) << never.err;

  const Completed events = gazectl({"events", "--kind", "find", "--after", std::to_string(now.sequence()), "--incarnation",
                                    now.incarnation(), "--count", "1"});
  ASSERT_EQ(events.exit_code, 0) << events.err;
  EXPECT_NE(events.out.find("find.found"), std::string::npos) << events.out;
  EXPECT_NE(events.out.find("person"), std::string::npos) << events.out;
  EXPECT_NE(events.out.find("'anna'"), std::string::npos) << events.out;
}

TEST_F(GazeServiceTest, GazeStateAndAttentionMapStreamOverDds) {
  DdsOptions options;
  options.domain = gazed_->domain();
  options.name = "gaze_service_test";
  DdsParticipant dds(options);
  TypedReader<gaze_msgs::msg::GazeStatePubSubType> states(dds, kGazeStateTopic, FrameReaderQos());
  TypedReader<sensor_msgs::msg::ImagePubSubType> attention(dds, ImageTopic(kAttentionCamera), FrameReaderQos());
  gaze_msgs::msg::GazeState state;
  ASSERT_TRUE(states.Take(10.0, &state)) << "no gaze state on " << kGazeStateTopic;
  EXPECT_EQ(state.joint_position().size(), 7u);
  EXPECT_EQ(state.header().frame_id(), "torso");
  sensor_msgs::msg::Image image;
  ASSERT_TRUE(attention.Take(10.0, &image)) << "no attention map";
  EXPECT_EQ(image.width(), 320u);
  EXPECT_EQ(image.encoding(), "rgb8");

  const Completed look = testing::Run(
      {GAZECTL_BINARY, "--address", gazed_->address(), "--timeout", "20", "look", "--azimuth", "10", "--elevation", "-5"});
  EXPECT_EQ(look.exit_code, 0) << look.err;
  EXPECT_NE(look.out.find("eyes done, neck settled"), std::string::npos) << look.out;
  const Completed far = testing::Run({GAZECTL_BINARY, "--address", gazed_->address(), "look", "--azimuth", "179",
                                      "--elevation", "0"});
  EXPECT_EQ(far.exit_code, 1);
  EXPECT_NE(far.err.find("OUT_OF_RANGE"), std::string::npos) << far.err;
}

TEST(GazePausedTest, ALookThatCannotFinishInTheCallsDeadlineSaysWhy) {
  GazedProcess gazed({"--set", "camera.source=sim", "--set", "sim.mode=paused"});
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  gaze::v1::LookAtRequest request;
  request.mutable_direction()->set_azimuth_deg(10);
  gaze::v1::GazeState state;
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(2));
  const grpc::Status status = gaze::v1::Gaze::NewStub(gazed.channel())->LookAt(&context, request, &state);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  EXPECT_NE(status.error_message().find("is the simulation paused?"), std::string::npos) << status.error_message();
}

TEST(GazeWithoutRobotTest, LookAtNeedsARobotAndABadEgomapStopsStartup) {
  GazedProcess gazed;  // the test scene: no robot
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  gaze::v1::GazeState state;
  grpc::ClientContext context;
  gaze::v1::LookAtRequest request;
  request.mutable_direction()->set_azimuth_deg(10);
  const grpc::Status status = gaze::v1::Gaze::NewStub(gazed.channel())->LookAt(&context, request, &state);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(status.error_message().find("there is no robot"), std::string::npos) << status.error_message();

  const fs::path dir = fs::temp_directory_path() / ("gaze_service_test_dir_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const Completed run = testing::Run({GAZED_BINARY, "--set", "camera.source=sim", "--set", "egomap.path=" + dir.string(),
                                      "--grpc-address", "127.0.0.1:" + std::to_string(FreePort()), "--dds-domain",
                                      std::to_string(PrivateDomain())});
  fs::remove_all(dir);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("egomap.path: "), std::string::npos) << run.err;
}

}  // namespace
}  // namespace gazed::testing
