// gazectl as a user runs it, against a stand-in for gazed: a gRPC server in the test that
// answers as gazed would, so each reply and failure is exactly the one wanted.
#include <atomic>
#include <chrono>
#include <thread>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "gaze/v1/gaze.grpc.pb.h"
#include "tests/support/subprocess.h"

namespace gazed::testing {
namespace {

class FakeGazed final : public gaze::v1::Gaze::Service {
 public:
  std::atomic<uint32_t> stepped{0};  ///< steps of the last StepSim
  gaze::v1::PersonPokeRequest person_poke;  ///< the last PersonPoke
  gaze::v1::NameRequest name;                ///< the last Name

  grpc::Status GetStatus(grpc::ServerContext*, const gaze::v1::GetStatusRequest*, gaze::v1::Status* out) override {
    out->add_cameras()->set_target_rate_hz(30);
    return grpc::Status::OK;
  }
  grpc::Status GetSimClock(grpc::ServerContext*, const gaze::v1::GetSimClockRequest*, gaze::v1::SimClock* out) override {
    Clock(out);
    return grpc::Status::OK;
  }
  grpc::Status StepSim(grpc::ServerContext*, const gaze::v1::StepSimRequest* request, gaze::v1::SimClock* out) override {
    stepped = request->steps();
    Clock(out);
    out->set_physics_steps(request->steps());
    return grpc::Status::OK;
  }
  grpc::Status Name(grpc::ServerContext*, const gaze::v1::NameRequest* request, gaze::v1::Word* out) override {
    name = *request;
    if (request->word() == "car") {
      return {grpc::StatusCode::FAILED_PRECONDITION, "'car' names objects/0 (firm, 3 namings), not objects/1"};
    }
    out->set_word(request->word());
    out->set_target(request->object());
    out->set_namings(1);
    out->set_namings_needed(3);
    out->set_change("associated");
    return grpc::Status::OK;
  }
  grpc::Status PersonPoke(grpc::ServerContext*, const gaze::v1::PersonPokeRequest* request, gaze::v1::SimClock* out) override {
    person_poke = *request;
    if (request->object() != "car") return {grpc::StatusCode::NOT_FOUND, "no object '" + request->object() + "' in the scene"};
    Clock(out);
    return grpc::Status::OK;
  }
  grpc::Status LookAt(grpc::ServerContext*, const gaze::v1::LookAtRequest*, gaze::v1::GazeState*) override {
    return {grpc::StatusCode::DEADLINE_EXCEEDED, "fixation not reached before the deadline (is the simulation paused?)"};
  }
  grpc::Status GetGazeState(grpc::ServerContext* context, const gaze::v1::GetGazeStateRequest*,
                            gaze::v1::GazeState*) override {
    while (!context->IsCancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(10));  // never answers
    return grpc::Status::CANCELLED;
  }
  grpc::Status GetHeadPose(grpc::ServerContext*, const gaze::v1::GetHeadPoseRequest*, gaze::v1::HeadPose*) override {
    return {grpc::StatusCode::UNAVAILABLE, "no frame yet"};
  }
  grpc::Status GetEgomap(grpc::ServerContext*, const gaze::v1::GetEgomapRequest*, gaze::v1::Egomap* out) override {
    for (const char* id : {"objects/10", "objects/2", "objects/100", "objects/1"}) out->add_entries()->set_target(id);
    for (const char* id : {"target-7", "target-30"}) out->add_recent_fixations()->set_target(id);  // newest first
    return grpc::Status::OK;
  }
  grpc::Status StreamGazeEvents(grpc::ServerContext* context, const gaze::v1::StreamGazeEventsRequest*,
                                grpc::ServerWriter<gaze::v1::GazeEvent>* writer) override {
    gaze::v1::GazeEvent event;
    event.set_kind("saccade_onset");
    writer->Write(event);  // one event, then nothing until the client gives up
    while (!context->IsCancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return grpc::Status::CANCELLED;
  }

 private:
  static void Clock(gaze::v1::SimClock* out) {
    out->set_step_size_s(0.001);
    out->set_paused(true);
    out->set_mode("realtime");
  }
};

class GazectlCallsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port_);
    builder.RegisterService(&gazed_);
    grpc::reflection::InitProtoReflectionServerBuilderPlugin();  // as gazed serves it, for call
    server_ = builder.BuildAndStart();
    ASSERT_NE(port_, 0);
  }
  void TearDown() override { server_->Shutdown(std::chrono::system_clock::now()); }

  Completed Gazectl(std::vector<std::string> args) {
    args.insert(args.begin(), {GAZECTL_BINARY, "--address", address()});
    return testing::Run(args);
  }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

  FakeGazed gazed_;
  int port_ = 0;
  std::unique_ptr<grpc::Server> server_;
};

TEST_F(GazectlCallsTest, SimTimeSaysPausedAndTheConfiguredPace) {
  const Completed time = Gazectl({"sim", "time"});
  EXPECT_EQ(time.exit_code, 0) << time.err;
  EXPECT_EQ(time.out, "sim time 0.000 s, 0 steps of 0.001 s, paused; resumes in real time (sim.mode realtime)\n");
}

TEST_F(GazectlCallsTest, SimStepFramesStepsWhatTheCamerasRateMakesAFrame) {
  const Completed frames = Gazectl({"sim", "step", "--frames", "3"});
  EXPECT_EQ(frames.exit_code, 0) << frames.err;
  EXPECT_EQ(gazed_.stepped.load(), 99u) << "33 steps of 1 ms a frame at 30 Hz";
  EXPECT_EQ(frames.out.rfind("a frame every 33 steps of 0.001 s (cameras at 30 Hz of sim time)\n", 0), 0u) << frames.out;
  const Completed steps = Gazectl({"sim", "step", "5"});
  EXPECT_EQ(steps.exit_code, 0) << steps.err;
  EXPECT_EQ(gazed_.stepped.load(), 5u);
}

TEST_F(GazectlCallsTest, SimPersonPokeSendsTheObjectAndTheDirectionIfGiven) {
  const Completed poke = Gazectl({"sim", "person-poke", "car", "--direction", "90"});
  EXPECT_EQ(poke.exit_code, 0) << poke.err;
  EXPECT_EQ(poke.out.rfind("the person pokes car\n", 0), 0u) << poke.out;
  EXPECT_EQ(gazed_.person_poke.direction_deg(), 90);
  EXPECT_EQ(Gazectl({"sim", "person-poke", "car"}).exit_code, 0);
  EXPECT_FALSE(gazed_.person_poke.has_direction_deg()) << "gazed's default: towards the robot";
  const Completed unknown = Gazectl({"sim", "person-poke", "unicorn"});
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.err.find("no object 'unicorn' in the scene"), std::string::npos) << unknown.err;
}

TEST_F(GazectlCallsTest, NameSendsTheWordTheObjectAndTheModeAndSaysWhatHoldsAWord) {
  const Completed named = Gazectl({"name", "teddy bear", "--object", "2", "--move"});
  EXPECT_EQ(named.exit_code, 0) << named.err;
  EXPECT_EQ(named.out, "associated: 'teddy bear' -> objects/2  tentative (1 of 3 namings)\n");
  EXPECT_EQ(gazed_.name.object(), "objects/2") << "a bare number is an object id";
  EXPECT_EQ(gazed_.name.mode(), gaze::v1::MOVE);
  const Completed held = Gazectl({"name", "car", "--object", "objects/1"});
  EXPECT_EQ(held.exit_code, 1);
  EXPECT_NE(held.err.find("FAILED_PRECONDITION: 'car' names objects/0"), std::string::npos) << held.err;
  EXPECT_EQ(Gazectl({"name", "car", "--move", "--correct"}).exit_code, 2) << "one mode at a time";
}

TEST_F(GazectlCallsTest, CallTakesAnyUnaryMethodWithJson) {
  const Completed called = Gazectl({"call", "StepSim", "{\"steps\": 7}"});
  EXPECT_EQ(called.exit_code, 0) << called.err;
  EXPECT_EQ(gazed_.stepped.load(), 7u);
  EXPECT_NE(called.out.find("\"physics_steps\": \"7\""), std::string::npos) << called.out;
  const Completed bad_json = Gazectl({"call", "StepSim", "{\"stepz\": 7}"});
  EXPECT_EQ(bad_json.exit_code, 2);
  EXPECT_NE(bad_json.err.find("not a gaze.v1.StepSimRequest in JSON"), std::string::npos) << bad_json.err;
  const Completed unknown = Gazectl({"call", "Teleport", "{}"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("no method 'Teleport'"), std::string::npos) << unknown.err;
  EXPECT_EQ(Gazectl({"call", "Subscribe", "{}"}).exit_code, 2) << "streams have their own verbs";
  // Any service the server describes, by its full name.
  const Completed listed = Gazectl({"call", "grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo"});
  EXPECT_EQ(listed.exit_code, 2);
  EXPECT_NE(listed.err.find("ServerReflectionInfo streams"), std::string::npos) << listed.err;
  const Completed no_service = Gazectl({"call", "gaze.v2.Gaze/GetStatus", "{}"});
  EXPECT_EQ(no_service.exit_code, 2);
  EXPECT_NE(no_service.err.find("no service 'gaze.v2.Gaze' (it serves "), std::string::npos) << no_service.err;
  EXPECT_NE(no_service.err.find("gaze.v1.Gaze"), std::string::npos) << no_service.err;
}

TEST_F(GazectlCallsTest, ATimeoutFromALiveGazedIsNotUnreachable) {
  const Completed look = Gazectl({"--timeout", "2", "look", "--azimuth", "10", "--elevation", "0"});
  EXPECT_EQ(look.exit_code, 1);
  EXPECT_EQ(look.err, "gazectl: the call to gazed at " + address() +
                          " timed out after 2 s: fixation not reached before the deadline (is the simulation "
                          "paused?) (--timeout S waits longer)\n");
  const Completed slow = Gazectl({"--timeout", "0.5", "gaze"});
  EXPECT_EQ(slow.exit_code, 1);
  EXPECT_NE(slow.err.find("the call to gazed at " + address() + " timed out after 0.5 s"), std::string::npos)
      << slow.err;
  const Completed unavailable = Gazectl({"headpose"});
  EXPECT_EQ(unavailable.exit_code, 1);
  EXPECT_EQ(unavailable.err, "gazectl: gazed at " + address() + " answered UNAVAILABLE: no frame yet\n");
}

TEST_F(GazectlCallsTest, EgomapIdsInNaturalOrderThenRecentFixationsNewestFirst) {
  const Completed egomap = Gazectl({"egomap"});
  EXPECT_EQ(egomap.exit_code, 0) << egomap.err;
  const size_t one = egomap.out.find("objects/1 "), two = egomap.out.find("objects/2 "),
               ten = egomap.out.find("objects/10 "), hundred = egomap.out.find("objects/100 "),
               recent = egomap.out.find("recent fixations"), seven = egomap.out.find("target-7 "),
               thirty = egomap.out.find("target-30 ");
  ASSERT_NE(thirty, std::string::npos) << egomap.out;
  EXPECT_NE(egomap.out.find("4 entries"), std::string::npos) << egomap.out;
  EXPECT_LT(one, two) << egomap.out;
  EXPECT_LT(two, ten) << egomap.out;
  EXPECT_LT(ten, hundred) << egomap.out;
  EXPECT_LT(hundred, recent) << egomap.out;
  EXPECT_LT(recent, seven) << egomap.out;
  EXPECT_LT(seven, thirty) << egomap.out;
}

TEST_F(GazectlCallsTest, TimeoutBoundsAWholeWatch) {
  const auto start = std::chrono::steady_clock::now();
  const Completed watch = Gazectl({"--timeout", "1", "watch", "gaze", "--count", "3"});
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  EXPECT_EQ(watch.exit_code, 1);
  EXPECT_NE(watch.out.find("saccade_onset"), std::string::npos) << watch.out;
  EXPECT_EQ(watch.err, "gazectl: only 1 of 3 gaze events from gazed at " + address() +
                           " within 1 s (--timeout S bounds the whole stream)\n");
}

}  // namespace
}  // namespace gazed::testing
