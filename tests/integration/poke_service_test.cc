// Poking through gazed's real gRPC API on the simulated robot: a poke as a long-running
// operation from request to mask, one at a time, cancelled, killed mid-way, and its
// record read back after a restart from the SQLite store.
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "clients/grpc_call.h"
#include "gaze/v1/gaze.grpc.pb.h"
#include "gaze_msgs/msg/RecognitionPubSubTypes.h"
#include "gaze_msgs/msg/SegmentationPubSubTypes.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/base/png.h"
#include "service/behaviour/poke_store.h"
#include "service/behaviour/word_store.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/topics.h"
#include "tests/integration/gazed_fixture.h"
#include "tracking/gaze_geometry.h"
#include "tracking/head_geometry.h"

namespace gazed::testing {
namespace {

namespace fs = std::filesystem;
using gaze::v1::Gaze;

// Where the scenes put things (the truth: for aiming the tests): four_objects.json's car,
// and six_objects.json's bottle, lying along x with the cube at its near end.
const Eigen::Vector3d kCar(0.5, -0.05, 0.775), kBottle(0.60, 0.10, 0.785);

uint64_t ParseNumber(const std::string& id) { return std::stoull(id.substr(id.find('/') + 1)); }

class PokeServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    store_ = fs::temp_directory_path() / ("poke_service_test_" + std::to_string(getpid()) + ".sqlite");
    fs::remove(store_);
  }
  void TearDown() override {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(store_.string() + suffix);
  }
  std::unique_ptr<GazedProcess> Start(const std::vector<std::string>& more = {}) {
    std::vector<std::string> args{"--set", "camera.source=sim", "--set", "sim.mode=fast", "--set", "egomap.path=:memory:",
                                  "--set", "pokes.path=" + store_.string()};
    args.insert(args.end(), more.begin(), more.end());
    auto gazed = std::make_unique<GazedProcess>(args);
    EXPECT_TRUE(gazed->serving()) << gazed->process().Stderr();
    return gazed;
  }
  static grpc::ClientContext* Deadline(grpc::ClientContext* context, int seconds = 30) {
    context->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(seconds));
    return context;
  }
  static gaze::v1::PokeRequest AimAtCar(Gaze::Stub& stub) { return AimAt(stub, kCar); }
  // Looks at `point` and asks for a side-tap at its pixel in the left eye, from the head's
  // joints then (the torso frame is the world's).
  static gaze::v1::PokeRequest AimAt(Gaze::Stub& stub, const Eigen::Vector3d& point) {
    gaze::v1::LookAtRequest look;
    const Eigen::Vector3d from(0.1, 0, 1.4);  // about where the eyes are
    const tracking::GazeDirection d = tracking::DirectionOf(point - from);
    look.mutable_direction()->set_azimuth_deg(d.azimuth_rad * 180 / M_PI);
    look.mutable_direction()->set_elevation_deg(d.elevation_rad * 180 / M_PI);
    gaze::v1::GazeState state;
    grpc::ClientContext context;
    EXPECT_TRUE(stub.LookAt(Deadline(&context), look, &state).ok());
    tracking::JointAngles q{};
    for (int j = 0; j < state.joint_position_rad_size() && j < tracking::kJointCount; ++j) {
      q[static_cast<size_t>(j)] = state.joint_position_rad(j);
    }
    const auto uv = tracking::PointToPixel(tracking::Pinhole{}, tracking::X_TorsoEye({}, q, tracking::Side::kLeft), point);
    gaze::v1::PokeRequest poke;
    poke.mutable_pixel()->set_u(uv ? uv->x() : 160);
    poke.mutable_pixel()->set_v(uv ? uv->y() : 120);
    poke.set_action(gaze::v1::SIDE_TAP);
    return poke;
  }
  // The targets the gaze is on over up to 30 s, until it has been on four: a robot left
  // alone looks around.
  static std::set<std::string> TargetsVisited(Gaze::Stub& stub, std::string* visited) {
    std::set<std::string> targets;
    for (int attempt = 0; attempt < 300 && targets.size() < 4; ++attempt) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      gaze::v1::GazeState state;
      grpc::ClientContext context;
      EXPECT_TRUE(stub.GetGazeState(Deadline(&context), {}, &state).ok());
      if (targets.insert(state.target()).second) *visited += " '" + state.target() + "'";
    }
    return targets;
  }
  // Follows `id` to its end; the stages seen on the way.
  static std::vector<gaze::v1::PokeStage> Watch(Gaze::Stub& stub, const std::string& id, gaze::v1::PokeOperation* last) {
    grpc::ClientContext context;
    gaze::v1::WatchPokeRequest request;
    request.set_id(id);
    auto reader = stub.WatchPoke(Deadline(&context, 240), request);
    std::vector<gaze::v1::PokeStage> stages;
    while (reader->Read(last)) {
      if (stages.empty() || stages.back() != last->stage()) stages.push_back(last->stage());
    }
    EXPECT_TRUE(reader->Finish().ok());
    return stages;
  }

  fs::path store_;
};

TEST_F(PokeServiceTest, APokeCutsTheCarOutAndItsRecordOutlivesARestart) {
  std::string id;
  int area = 0;
  {
    auto gazed = Start();
    auto stub = Gaze::NewStub(gazed->channel());
    DdsOptions dds_options;
    dds_options.domain = gazed->domain();
    dds_options.name = "poke_service_test";
    DdsParticipant dds(dds_options);
    TypedReader<gaze_msgs::msg::SegmentationPubSubType> records(dds, kSegmentationTopic, StatusReaderQos());
    TypedReader<sensor_msgs::msg::ImagePubSubType> masks(dds, kSegmentationMaskTopic, StatusReaderQos());
    const gaze::v1::PokeRequest request = AimAtCar(*stub);
    gaze::v1::PokeOperation op;
    grpc::ClientContext context;
    ASSERT_TRUE(stub->Poke(Deadline(&context), request, &op).ok());
    EXPECT_EQ(op.stage(), gaze::v1::FIXATING) << "Poke returns at once, as the operation starts";
    EXPECT_FALSE(op.done());
    id = op.id();
    EXPECT_EQ(id, "pokes/1");
    {  // a watcher that goes away mid-poke leaves it running: only CancelPoke stops a poke
      gaze::v1::WatchPokeRequest watch;
      watch.set_id(id);
      grpc::ClientContext leaving;
      auto reader = stub->WatchPoke(Deadline(&leaving), watch);
      gaze::v1::PokeOperation seen;
      ASSERT_TRUE(reader->Read(&seen));
      EXPECT_FALSE(seen.done());
      leaving.TryCancel();
      while (reader->Read(&seen)) {
      }
      EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::CANCELLED);
    }
    const std::vector<gaze::v1::PokeStage> stages = Watch(*stub, id, &op);
    ASSERT_EQ(op.stage(), gaze::v1::DONE) << op.message() << "\n" << gazed->process().Stderr();
    EXPECT_TRUE(std::is_sorted(stages.begin(), stages.end())) << "stages only go forward";
    EXPECT_NE(std::find(stages.begin(), stages.end(), gaze::v1::REACHING), stages.end());
    const gaze::v1::PokeResult& r = op.result();
    area = r.area_px();
    EXPECT_GT(area, 200);
    EXPECT_LT(area, 6000);
    EXPECT_EQ(r.hu_moments_size(), 7);
    EXPECT_EQ(r.colour_histogram_size(), 32);
    EXPECT_NEAR((Eigen::Vector3d(r.target_x(), r.target_y(), r.target_z()) - kCar).norm(), 0, 0.08)
        << "stereo put the target where the car is";
    const cv::Mat mask = DecodePng(r.mask_png().data(), r.mask_png().size());
    const cv::Mat contact = DecodePng(r.contact_png().data(), r.contact_png().size());
    ASSERT_EQ(mask.type(), CV_8UC1);
    ASSERT_EQ(contact.size(), mask.size());
    EXPECT_EQ(cv::countNonZero(mask), area);
    // The car is red: most of the mask is too.
    std::vector<cv::Mat> rgb;
    cv::split(contact, rgb);
    const cv::Mat red = (rgb[0] > rgb[1] + 60) & (rgb[0] > rgb[2] + 60);
    EXPECT_GT(cv::countNonZero(red & mask), area / 2) << "the mask is on the car";
    EXPECT_FALSE(r.strip_png().empty());
    // Read twice, the images are the same: encoding leaves the record as it was.
    gaze::v1::GetPokeRequest get;
    get.set_id(id);
    gaze::v1::PokeOperation again;
    grpc::ClientContext get_context;
    ASSERT_TRUE(stub->GetPoke(Deadline(&get_context), get, &again).ok());
    EXPECT_EQ(again.result().contact_png(), r.contact_png());

    // The same record and mask on DDS, for subscribers that do not ask.
    gaze_msgs::msg::Segmentation record;
    ASSERT_TRUE(records.Take(10, &record)) << "no record on " << kSegmentationTopic;
    EXPECT_EQ(record.id(), id);
    EXPECT_EQ(record.stage(), "done");
    EXPECT_EQ(record.area_px(), area);
    EXPECT_EQ(record.hu_moments().size(), 7u);
    sensor_msgs::msg::Image dds_mask;
    ASSERT_TRUE(masks.Take(10, &dds_mask)) << "no mask on " << kSegmentationMaskTopic;
    EXPECT_EQ(dds_mask.encoding(), "mono8");
    EXPECT_EQ(dds_mask.width(), 320u);
    EXPECT_EQ(dds_mask.header().stamp().sec(), record.header().stamp().sec());
    EXPECT_EQ(std::count(dds_mask.data().begin(), dds_mask.data().end(), 255), area);

    // The poked view is the first object of the object memory (thesis 5.8), searched for in
    // every frame from then on, on DDS.
    TypedReader<gaze_msgs::msg::RecognitionPubSubType> recognitions(dds, kRecognitionTopic, StatusReaderQos());
    gaze_msgs::msg::Recognition recognition;
    ASSERT_TRUE(recognitions.Take(10, &recognition)) << "nothing on " << kRecognitionTopic;
    EXPECT_EQ(recognition.known_objects(), 1u);
    EXPECT_EQ(recognition.header().frame_id(), "left_eye_optical_frame");
    // Looking back at the car, recognition finds it.
    AimAtCar(*stub);
    gaze::v1::Recognition seen;
    grpc::ClientContext recognise_context;
    ASSERT_TRUE(stub->RecogniseOnce(Deadline(&recognise_context), {}, &seen).ok());
    ASSERT_GE(seen.sightings_size(), 1) << "the car, looked back at";
    EXPECT_EQ(seen.sightings(0).object(), "objects/0");
    EXPECT_GE(seen.sightings(0).confidence(), 0.5);
    EXPECT_FALSE(seen.overlay_png().empty());
    // Fixated where recognition sees it (on its left edge: the tracker needs texture), the
    // car is filed in the egomap under its id.
    gaze::v1::LookAtRequest at_car;
    at_car.mutable_pixel()->set_u(seen.sightings(0).box_x() + 4);
    at_car.mutable_pixel()->set_v(seen.sightings(0).box_y() + seen.sightings(0).box_height() / 2.0);
    gaze::v1::GazeState looked;
    grpc::ClientContext look_context;
    ASSERT_TRUE(stub->LookAt(Deadline(&look_context), at_car, &looked).ok());
    bool filed = false;
    for (int attempt = 0; attempt < 150 && !filed; ++attempt) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      gaze::v1::Egomap egomap;
      grpc::ClientContext egomap_context;
      ASSERT_TRUE(stub->GetEgomap(Deadline(&egomap_context), {}, &egomap).ok());
      filed = std::any_of(egomap.entries().begin(), egomap.entries().end(),
                          [](const gaze::v1::EgomapEntry& e) { return e.target() == "objects/0"; });
    }
    EXPECT_TRUE(filed) << "the car, fixated, filed under objects/0 within 15 s";
  }
  auto gazed = Start();  // a new gazed on the same store
  auto stub = Gaze::NewStub(gazed->channel());
  gaze::v1::GetPokeRequest get;
  get.set_id(id);
  gaze::v1::PokeOperation op;
  grpc::ClientContext context;
  ASSERT_TRUE(stub->GetPoke(Deadline(&context), get, &op).ok());
  EXPECT_EQ(op.stage(), gaze::v1::DONE);
  EXPECT_EQ(op.result().area_px(), area);
  EXPECT_FALSE(op.result().mask_png().empty());
  gaze::v1::ListPokesResponse list;
  grpc::ClientContext list_context;
  ASSERT_TRUE(stub->ListPokes(Deadline(&list_context), {}, &list).ok());
  ASSERT_EQ(list.pokes_size(), 1);
  EXPECT_EQ(list.pokes(0).id(), id);
  EXPECT_TRUE(list.pokes(0).result().mask_png().empty()) << "lists carry no images";
  // The car's outline taught the orientation catalog (thesis 4.3), kept in the same store.
  gaze::v1::Status status;
  grpc::ClientContext status_context;
  ASSERT_TRUE(stub->GetStatus(Deadline(&status_context), {}, &status).ok());
  std::string recognition;
  for (const auto& module : status.modules()) {
    if (module.name() == "recognition") recognition = module.detail();
  }
  EXPECT_NE(recognition.find("1 objects from 1 poked views"), std::string::npos) << recognition;
  const size_t catalog = recognition.find("learned from the pokes: ");
  ASSERT_NE(catalog, std::string::npos) << recognition;
  EXPECT_GT(std::atoi(recognition.c_str() + catalog + 24), 100) << "boundary samples: " << recognition;

  // The object memory survived the restart with its id, its view and its prototype.
  gaze::v1::ListObjectsResponse objects;
  grpc::ClientContext objects_context;
  ASSERT_TRUE(stub->ListObjects(Deadline(&objects_context), {}, &objects).ok());
  ASSERT_EQ(objects.objects_size(), 1);
  EXPECT_EQ(objects.objects(0).id(), "objects/0");
  ASSERT_EQ(objects.objects(0).views_size(), 1);
  EXPECT_EQ(objects.objects(0).views(0), id);
  gaze::v1::GetObjectRequest get_object;
  get_object.set_id("objects/0");
  gaze::v1::Object object;
  grpc::ClientContext object_context;
  ASSERT_TRUE(stub->GetObject(Deadline(&object_context), get_object, &object).ok());
  EXPECT_EQ(object.prototype(), id);
  ASSERT_EQ(object.view_images_size(), 1);
  const cv::Mat view = DecodePng(object.view_images(0).mask_png().data(), object.view_images(0).mask_png().size());
  EXPECT_EQ(cv::countNonZero(view), area) << "the view is the poke's mask, cut to its box";
  EXPECT_FALSE(object.average_png().empty());
  // gazectl writes them out as PNG for a person to look at.
  const fs::path out = store_.string() + "_object";
  const Completed written = testing::Run({GAZECTL_BINARY, "--address", gazed->address(), "object", "0", "--out", out.string()});
  ASSERT_EQ(written.exit_code, 0) << written.err;
  EXPECT_NE(written.out.find("prototype: " + id), std::string::npos) << written.out;
  std::string stem = id;  // "pokes/1": pokes_1_prototype_mask.png
  std::replace(stem.begin(), stem.end(), '/', '_');
  const fs::path mask_png = out / (stem + "_prototype_mask.png");
  for (const fs::path& png : {out / "average.png", mask_png}) EXPECT_TRUE(fs::is_regular_file(png)) << png << "\n" << written.out;
  const cv::Mat written_mask = cv::imread(mask_png.string(), cv::IMREAD_GRAYSCALE);
  EXPECT_EQ(written_mask.empty() ? -1 : cv::countNonZero(written_mask), area) << "the prototype's mask, as GetObject gave it";
  fs::remove_all(out);
  for (const auto& [bad, code] : {std::pair{"objects/7", grpc::StatusCode::NOT_FOUND}, {"car", grpc::StatusCode::INVALID_ARGUMENT}}) {
    get_object.set_id(bad);
    grpc::ClientContext bad_context;
    const grpc::Status refused = stub->GetObject(Deadline(&bad_context), get_object, &object);
    EXPECT_EQ(refused.error_code(), code) << bad << ": " << refused.error_message();
  }
  gaze::v1::ForgetObjectRequest forget;
  forget.set_id("objects/0");
  for (const grpc::StatusCode code : {grpc::StatusCode::OK, grpc::StatusCode::NOT_FOUND}) {
    grpc::ClientContext forget_context;
    EXPECT_EQ(stub->ForgetObject(Deadline(&forget_context), forget, &object).error_code(), code);
  }
  gaze::v1::Recognition none;
  grpc::Status recognised;
  for (int attempt = 0; attempt < 100; ++attempt) {  // UNAVAILABLE until a new gazed's first frame
    grpc::ClientContext none_context;
    recognised = stub->RecogniseOnce(Deadline(&none_context), {}, &none);
    if (recognised.error_code() != grpc::StatusCode::UNAVAILABLE) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(recognised.ok()) << recognised.error_message();
  EXPECT_EQ(none.known_objects(), 0) << "forgotten";
  EXPECT_EQ(none.sightings_size(), 0);
}

TEST_F(PokeServiceTest, OneAtATimeCancelledKilledAndBadRequests) {
  std::string killed;
  int ended_before_kill = 0;  // tries at the killed poke that ended before the kill
  {
    auto gazed = Start();
    auto stub = Gaze::NewStub(gazed->channel());
    const gaze::v1::PokeRequest request = AimAtCar(*stub);
    gaze::v1::PokeOperation first, second;
    grpc::ClientContext c1, c2;
    ASSERT_TRUE(stub->Poke(Deadline(&c1), request, &first).ok());
    const grpc::Status busy = stub->Poke(Deadline(&c2), request, &second);
    EXPECT_EQ(busy.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
    EXPECT_NE(busy.error_message().find(first.id() + " is in flight"), std::string::npos) << busy.error_message();

    gaze::v1::CancelPokeRequest cancel;
    cancel.set_id(first.id());
    gaze::v1::PokeOperation cancelled;
    grpc::ClientContext c3;
    ASSERT_TRUE(stub->CancelPoke(Deadline(&c3), cancel, &cancelled).ok());
    EXPECT_EQ(cancelled.stage(), gaze::v1::CANCELLED) << cancelled.message();
    EXPECT_TRUE(cancelled.done());
    // A poke at what lies beyond the table fails before the arm moves, and its target is
    // not held once it is over: the gaze moves on (it was once held there for good).
    gaze::v1::PokeRequest far = request;
    far.mutable_pixel()->set_u(160);
    far.mutable_pixel()->set_v(12);
    gaze::v1::PokeOperation failed;
    grpc::ClientContext c_far;
    ASSERT_TRUE(stub->Poke(Deadline(&c_far), far, &failed).ok());
    Watch(*stub, failed.id(), &failed);
    EXPECT_EQ(failed.stage(), gaze::v1::FAILED) << failed.message();
    std::string visited;
    EXPECT_GE(TargetsVisited(*stub, &visited).size(), 4u) << "in 30 s after the poke the gaze was on" << visited;

    // Each error also says, for programs, why (google.rpc.ErrorInfo) and which field.
    const auto expect = [&](const gaze::v1::PokeRequest& bad, grpc::StatusCode code, const std::string& says,
                            const std::string& reason, const std::string& field) {
      gaze::v1::PokeOperation op;
      grpc::ClientContext context;
      const grpc::Status status = stub->Poke(Deadline(&context), bad, &op);
      EXPECT_EQ(status.error_code(), code) << status.error_message();
      EXPECT_NE(status.error_message().find(says), std::string::npos) << status.error_message();
      const gazectl::ErrorReason why = gazectl::ReasonOf(status);
      EXPECT_EQ(why.reason, reason) << status.error_message();
      EXPECT_EQ(why.field, field) << status.error_message();
    };
    gaze::v1::PokeRequest nan;
    nan.mutable_pixel()->set_u(std::nan(""));
    expect(nan, grpc::StatusCode::INVALID_ARGUMENT, "is not in the 320x240 image", "INVALID_TARGET", "pixel");
    gaze::v1::PokeRequest unknown;
    unknown.set_egomap_target("target-999");
    expect(unknown, grpc::StatusCode::NOT_FOUND, "no egomap entry 'target-999'", "UNKNOWN_TARGET", "egomap_target");
    expect({}, grpc::StatusCode::INVALID_ARGUMENT, "Poke needs a target", "NO_TARGET", "target");
    gaze::v1::PokeRequest action = request;
    action.set_action(static_cast<gaze::v1::PokeAction>(99));
    expect(action, grpc::StatusCode::INVALID_ARGUMENT, "unknown action 99", "INVALID_ACTION", "action");
    gaze::v1::PokeRequest far_away = request;
    far_away.clear_pixel();
    far_away.mutable_direction()->set_azimuth_deg(170);
    expect(far_away, grpc::StatusCode::OUT_OF_RANGE, "out of the head's reach", "OUT_OF_REACH", "direction");
    for (const auto& [bad_id, code] : std::vector<std::pair<std::string, grpc::StatusCode>>{
             {"pokes/999", grpc::StatusCode::NOT_FOUND}, {"poke-1", grpc::StatusCode::INVALID_ARGUMENT}}) {
      gaze::v1::GetPokeRequest get;
      get.set_id(bad_id);
      gaze::v1::PokeOperation op;
      grpc::ClientContext context;
      EXPECT_EQ(stub->GetPoke(Deadline(&context), get, &op).error_code(), code) << bad_id;
    }

    // A poke in flight when gazed is killed outright. One that ends before its arm moves
    // (the car lost from view under load) is stored, and the next try is killed instead.
    for (bool in_flight = false; !in_flight && ended_before_kill < 3;) {
      gaze::v1::PokeOperation third;
      grpc::ClientContext c4;
      const grpc::Status started = stub->Poke(Deadline(&c4), request, &third);
      ASSERT_TRUE(started.ok()) << started.error_message();
      killed = third.id();
      gaze::v1::WatchPokeRequest watch;
      watch.set_id(killed);
      grpc::ClientContext c5;
      auto reader = stub->WatchPoke(Deadline(&c5, 120), watch);
      gaze::v1::PokeOperation op;
      while (reader->Read(&op) && op.stage() < gaze::v1::REACHING) {
      }
      in_flight = op.stage() >= gaze::v1::REACHING && op.stage() <= gaze::v1::SEGMENTING;
      if (!in_flight) ++ended_before_kill;
    }
    gazed->process().Signal(SIGKILL);
    gazed->process().Wait(std::chrono::seconds(10));
  }
  auto gazed = Start();  // the store after a kill -9 opens and holds what was committed
  auto stub = Gaze::NewStub(gazed->channel());
  gaze::v1::ListPokesResponse list;
  grpc::ClientContext context;
  ASSERT_TRUE(stub->ListPokes(Deadline(&context), {}, &list).ok());
  ASSERT_EQ(list.pokes_size(), 2 + ended_before_kill) << "the cancelled and the failed poke; the killed one was lost in flight";
  EXPECT_EQ(list.pokes(list.pokes_size() - 1).stage(), gaze::v1::CANCELLED);
  const gaze::v1::PokeRequest request = AimAtCar(*stub);
  gaze::v1::PokeOperation next;
  grpc::ClientContext c6;
  ASSERT_TRUE(stub->Poke(Deadline(&c6), request, &next).ok());
  EXPECT_GT(ParseNumber(next.id()), ParseNumber(killed)) << "a killed poke's id is not handed out again";
}

// gazed killed after re-clustering retired an object into another, before the word on it
// followed: as the store is then, with the retirement committed and the word not moved. At
// the restart the word names what its views are now, and a word on a forgotten object goes.
TEST_F(PokeServiceTest, WordsOnObjectsGoneBeforeAKillFollowThemAtRestart) {
  {
    PokeStore store(store_.string());
    for (int i = 0; i < 3; ++i) {
      PokeRecord r;
      r.number = store.NextNumber();
      r.stage = PokeStage::kDone;
      store.Save(r);
    }
    store.SaveObjectViews({{1, 0}, {2, 1}, {3, 2}});
    ASSERT_EQ(store.SaveObjectViews({{2, 0}}), (std::vector<PokeStore::Retirement>{{1, 0}}));
    ASSERT_TRUE(store.ForgetObject(2));
    WordStore words(store_.string());
    words.Save({{"tile", "objects/1", 3, 3, 1, 1}, {"cube", "objects/0", 3, 3, 1, 1}, {"ghost", "objects/2", 1, 3, 1, 1}});
  }
  auto gazed = Start();
  auto stub = Gaze::NewStub(gazed->channel());
  gaze::v1::ListWordsResponse list;
  grpc::ClientContext context;
  ASSERT_TRUE(stub->ListWords(Deadline(&context), {}, &list).ok());
  std::vector<std::string> words;
  for (const gaze::v1::Word& w : list.words()) words.push_back(w.word() + "=" + w.target() + (w.firm() ? "" : "?"));
  EXPECT_EQ(words, (std::vector<std::string>{"cube=objects/0", "tile=objects/0"}))
      << "the tile's word moved to objects/0 with its namings; the word on the forgotten object is gone";
}

// Thesis 6.4: the robot fixates the car and holds still; the simulated person's hand
// strikes it; the same watcher finds the contact by vision alone and cuts the car out, and
// the record says someone else struck it.
TEST_F(PokeServiceTest, WatchingTheRobotCutsOutWhatThePersonPokes) {
  auto gazed = Start();
  auto stub = Gaze::NewStub(gazed->channel());
  const auto person_poke = [&](const std::string& object, double direction_deg) {
    gaze::v1::PersonPokeRequest request;
    request.set_object(object);
    request.set_direction_deg(direction_deg);
    gaze::v1::SimClock clock;
    grpc::ClientContext context;
    return stub->PersonPoke(Deadline(&context), request, &clock);
  };
  EXPECT_EQ(person_poke("unicorn", 180).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(person_poke("car", std::nan("")).error_code(), grpc::StatusCode::INVALID_ARGUMENT);

  gaze::v1::PokeRequest request = AimAtCar(*stub);
  request.set_action(gaze::v1::WATCH);
  request.set_watch_s(60);
  gaze::v1::PokeOperation op;
  grpc::ClientContext context;
  ASSERT_TRUE(stub->Poke(Deadline(&context), request, &op).ok());
  grpc::ClientContext watch_context;
  gaze::v1::WatchPokeRequest watch;
  watch.set_id(op.id());
  auto reader = stub->WatchPoke(Deadline(&watch_context, 240), watch);
  std::vector<gaze::v1::PokeStage> stages;
  while (reader->Read(&op)) {
    if (!stages.empty() && stages.back() == op.stage()) continue;
    stages.push_back(op.stage());
    if (op.stage() == gaze::v1::WATCHING) {
      ASSERT_TRUE(person_poke("car", 180).ok());  // towards the robot
      EXPECT_EQ(person_poke("car", 180).error_code(), grpc::StatusCode::FAILED_PRECONDITION) << "the hand is busy";
    }
  }
  EXPECT_TRUE(reader->Finish().ok());
  ASSERT_EQ(op.stage(), gaze::v1::DONE) << op.message() << "\n" << gazed->process().Stderr();
  EXPECT_EQ(std::find(stages.begin(), stages.end(), gaze::v1::REACHING), stages.end()) << "the arm stayed at rest";
  EXPECT_NE(std::find(stages.begin(), stages.end(), gaze::v1::CONTACT), stages.end());
  EXPECT_EQ(op.who(), "other");
  EXPECT_EQ(op.action(), gaze::v1::WATCH);
  const gaze::v1::PokeResult& r = op.result();
  EXPECT_EQ(r.arm(), "");
  const cv::Mat mask = DecodePng(r.mask_png().data(), r.mask_png().size());
  const cv::Mat contact = DecodePng(r.contact_png().data(), r.contact_png().size());
  ASSERT_EQ(contact.size(), mask.size());
  std::vector<cv::Mat> rgb;
  cv::split(contact, rgb);
  const cv::Mat red = (rgb[0] > rgb[1] + 60) & (rgb[0] > rgb[2] + 60);
  EXPECT_GT(cv::countNonZero(red & mask), cv::countNonZero(mask) / 2) << "the mask is on the car, not the hand";
  EXPECT_FALSE(r.manipulator_mask_png().empty()) << "the hand, from the frames before contact";

  // Nobody pokes: the watch ends with the reason; and bad watches are refused.
  request.set_watch_s(1);
  grpc::ClientContext again;
  ASSERT_TRUE(stub->Poke(Deadline(&again), request, &op).ok());
  Watch(*stub, op.id(), &op);
  EXPECT_EQ(op.stage(), gaze::v1::FAILED);
  EXPECT_NE(op.message().find("nobody poked the target in 1 s"), std::string::npos) << op.message();
  for (const double bad : {-1.0, 601.0, std::nan("")}) {
    request.set_watch_s(bad);
    grpc::ClientContext c;
    EXPECT_EQ(stub->Poke(Deadline(&c), request, &op).error_code(), grpc::StatusCode::INVALID_ARGUMENT) << bad;
  }
  request.set_action(gaze::v1::SIDE_TAP);
  request.set_watch_s(5);
  grpc::ClientContext c;
  EXPECT_EQ(stub->Poke(Deadline(&c), request, &op).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

// The cube stands at the bottle's near end, where the left arm comes down for a side-tap.
// A forearm lying along the table swept the cube along into the bottle: struck on its near
// half, the cut found nothing but the arm (6 of 6 pokes). With the flipper hanging, three
// pokes (the scene reset between) give at least two whole bottles, and no mask of anything
// else.
TEST_F(PokeServiceTest, SideTapsOfTheBottleBesideTheCubeCutOutTheBottleAlone) {
  auto gazed = Start({"--set", std::string("robot.scene=") + GAZED_SCENES + "/six_objects.json"});
  auto stub = Gaze::NewStub(gazed->channel());
  std::string outcomes;
  int whole = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (attempt > 0) {
      gaze::v1::SimClock clock;
      grpc::ClientContext reset_context;
      ASSERT_TRUE(stub->ResetSim(Deadline(&reset_context), {}, &clock).ok());
    }
    // Struck where a user might click on it: its near half, next to the cube.
    const gaze::v1::PokeRequest request = AimAt(*stub, kBottle - Eigen::Vector3d(0.04, 0, 0));
    gaze::v1::PokeOperation op;
    grpc::ClientContext context;
    ASSERT_TRUE(stub->Poke(Deadline(&context), request, &op).ok());
    Watch(*stub, op.id(), &op);
    outcomes += "\n  " + op.id() + ": " + op.message();
    if (op.stage() != gaze::v1::DONE) continue;
    const cv::Mat mask = DecodePng(op.result().mask_png().data(), op.result().mask_png().size());
    const cv::Mat contact = DecodePng(op.result().contact_png().data(), op.result().contact_png().size());
    ASSERT_EQ(contact.size(), mask.size());
    cv::Mat hsv;
    cv::cvtColor(contact, hsv, cv::COLOR_RGB2HSV);
    std::vector<cv::Mat> h;
    cv::split(hsv, h);
    // By hue and saturation (OpenCV's H is degrees / 2): the bottle is a vivid orange, 32 deg;
    // the table a duller one, the cube yellow, 56 deg. 91-97% of the bottle's masks are orange.
    const cv::Mat orange = (h[0] >= 8) & (h[0] <= 22) & (h[1] > 190);
    const cv::Mat yellow = (h[0] >= 24) & (h[0] <= 35) & (h[1] > 150);
    const int area = cv::countNonZero(mask);
    EXPECT_GT(cv::countNonZero(orange & mask), area * 8 / 10) << op.id() << ": the mask is on the bottle" << outcomes;
    EXPECT_LT(cv::countNonZero(yellow & mask), area / 10) << op.id() << ": the cube is not in it" << outcomes;
    if (area > 1400) ++whole;  // the whole bottle is 1550 to 2200 px here; its far half about 1300
  }
  std::printf("bottle pokes:%s\n", outcomes.c_str());
  EXPECT_GE(whole, 2) << "pokes that cut out the whole bottle, of 3:" << outcomes << "\n" << gazed->process().Stderr();
}

// Idle poking (thesis 3.3): left alone, the robot pokes what attention tracks, or what the
// egomap holds, if it seems within reach. Attempts out of reach after all are logged and
// not stored; what is stored moved the arm; a client's request takes the head from an
// idle poke at once.
TEST_F(PokeServiceTest, LeftAloneTheRobotPokesWhatAttentionTracks) {
  auto gazed = Start({"--set", "pokes.idle_every_s=2"});
  auto stub = Gaze::NewStub(gazed->channel());
  // Two minutes of the robot's time: a loaded machine runs the sim slower, not the robot.
  constexpr double kRobotBudgetS = 120;
  const auto wall_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(270);
  gaze::v1::ListPokesResponse list;
  gaze::v1::SimClock clock;
  while (std::chrono::steady_clock::now() < wall_deadline) {
    list.Clear();
    grpc::ClientContext context, clock_context;
    ASSERT_TRUE(stub->ListPokes(Deadline(&context), {}, &list).ok());
    ASSERT_TRUE(stub->GetSimClock(Deadline(&clock_context), {}, &clock).ok());
    if (list.pokes_size() > 0 || clock.sim_time_s() > kRobotBudgetS) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  const std::string log = gazed->process().Stderr();
  EXPECT_NE(log.find("idle poking"), std::string::npos) << log;
  ASSERT_GT(list.pokes_size(), 0) << "no idle poke was made in " << clock.sim_time_s() << " s of robot time\n" << log;
  for (const gaze::v1::PokeOperation& op : list.pokes()) {
    EXPECT_EQ(op.who(), "robot");
    EXPECT_EQ(op.message().find("cannot reach"), std::string::npos) << op.id() << " never moved the arm: " << op.message();
  }
  const gaze::v1::PokeRequest request = AimAtCar(*stub);  // LookAt: the head is the client's now
  gaze::v1::PokeOperation op;
  grpc::ClientContext context;
  ASSERT_TRUE(stub->Poke(Deadline(&context), request, &op).ok()) << "a request is not refused for an idle poke";
  grpc::ClientContext cancel_context;
  gaze::v1::CancelPokeRequest cancel;
  cancel.set_id(op.id());
  EXPECT_TRUE(stub->CancelPoke(Deadline(&cancel_context), cancel, &op).ok());
}

}  // namespace
}  // namespace gazed::testing
