// A naming session as a user runs it (thesis 10.2), through gazed's real gRPC API on the
// simulated robot: poke each object, name each three times, tidy the table, look at each
// and name it a fourth time as what the robot fixates, move some
// objects and take one away, then find each by name from random head poses, with a
// kill -9 and restart halfway; then name by egomap entry, correct a word and forget one. The sim's truth (the scene file and the driver's own
// moves) scores each find; perception never sees it. GAZED_SESSION=full runs the whole
// session of the issue (six objects, 50 finds) as a benchmark; GAZED_SESSION_SEED=N draws
// other head poses and find order than the default seed 7.
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include "clients/grpc_call.h"
#include "gaze/v1/gaze.grpc.pb.h"
#include "robot_sim/scene.h"
#include "tests/integration/gazed_fixture.h"
#include "tracking/gaze_geometry.h"
#include "tracking/head_geometry.h"

namespace gazed::testing {
namespace {

namespace fs = std::filesystem;
using gaze::v1::Gaze;

struct SessionSize {
  std::string scene;
  std::vector<std::string> objects;  // scene ids to poke and name
  int finds = 0;
};

SessionSize Size() {
  const char* size = std::getenv("GAZED_SESSION");
  if (size != nullptr && std::string(size) == "full") {
    return {std::string(GAZED_SCENES) + "/six_objects.json", {"cube", "car", "bottle", "ball", "green_block", "purple_ball"}, 50};
  }
  return {std::string(GAZED_SCENES) + "/four_objects.json", {"car", "cube", "ball"}, 12};
}

grpc::ClientContext* Deadline(grpc::ClientContext* context, int seconds = 30) {
  context->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(seconds));
  return context;
}

double Median(std::vector<double> v, double quantile = 0.5) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(quantile * static_cast<double>(v.size() - 1) + 0.5)];
}

// The driver: what it did to the world is its truth of where things are.
class NamingSession : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("naming_session_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    size_ = Size();
    scene_ = sim::LoadScene(size_.scene);
    for (const sim::ObjectSpec& o : scene_.objects) place_[o.id] = o.position_xy;
    Start();
  }
  void TearDown() override {
    gazed_.reset();
    fs::remove_all(dir_);
  }
  void Start() {
    gazed_ = std::make_unique<GazedProcess>(std::vector<std::string>{
        "--set", "camera.source=sim", "--set", "sim.mode=fast", "--set", "robot.scene=" + size_.scene, "--set",
        "egomap.path=" + (dir_ / "egomap.sqlite").string(), "--set", "pokes.path=" + (dir_ / "pokes.sqlite").string()});
    ASSERT_TRUE(gazed_->serving()) << gazed_->process().Stderr();
    stub_ = Gaze::NewStub(gazed_->channel());
  }
  // Where object `id` is now, by the driver's truth: its place, at its centre's height.
  Eigen::Vector3d TruePoint(const std::string& id) const {
    const auto spec = std::find_if(scene_.objects.begin(), scene_.objects.end(), [&](const auto& o) { return o.id == id; });
    const Eigen::Vector3d& s = spec->size;
    const double half_height = spec->kind == sim::ObjectKind::kBall ? s[0] / 2 : spec->kind == sim::ObjectKind::kBottle ? s[1] / 2 : s[2] / 2;
    const Eigen::Vector2d& xy = place_.at(id);
    return {xy.x(), xy.y(), scene_.table.height_m + half_height};
  }
  static tracking::JointAngles Joints(const gaze::v1::GazeState& state) {
    tracking::JointAngles q{};
    for (int j = 0; j < state.joint_position_rad_size() && j < tracking::kJointCount; ++j) {
      q[static_cast<size_t>(j)] = state.joint_position_rad(j);
    }
    return q;
  }
  std::optional<Eigen::Vector2d> PixelOf(const std::string& id, const gaze::v1::GazeState& state) const {
    return tracking::PointToPixel(tracking::Pinhole{}, tracking::X_TorsoEye({}, Joints(state), tracking::Side::kLeft),
                                  TruePoint(id));
  }
  grpc::Status Look(double azimuth_deg, double elevation_deg, gaze::v1::GazeState* state) {
    gaze::v1::LookAtRequest look;
    look.mutable_direction()->set_azimuth_deg(azimuth_deg);
    look.mutable_direction()->set_elevation_deg(elevation_deg);
    grpc::ClientContext context;
    return stub_->LookAt(Deadline(&context), look, state);
  }
  // Pokes scene object `id` where the driver put it; the object memory's id it was filed
  // under, or "" if the poke failed.
  std::string PokeAndFile(const std::string& id) {
    const tracking::GazeDirection d = tracking::DirectionOf(TruePoint(id) - Eigen::Vector3d(0.1, 0, 1.4));
    gaze::v1::GazeState state;
    if (!Look(d.azimuth_rad * 180 / M_PI, d.elevation_rad * 180 / M_PI, &state).ok()) return "";
    const std::optional<Eigen::Vector2d> uv = PixelOf(id, state);
    if (!uv) return "";
    gaze::v1::PokeRequest poke;
    poke.mutable_pixel()->set_u(uv->x());
    poke.mutable_pixel()->set_v(uv->y());
    gaze::v1::PokeOperation op;
    grpc::ClientContext context;
    if (!stub_->Poke(Deadline(&context), poke, &op).ok()) return "";
    gaze::v1::WatchPokeRequest watch;
    watch.set_id(op.id());
    grpc::ClientContext watch_context;
    auto reader = stub_->WatchPoke(Deadline(&watch_context, 240), watch);
    while (reader->Read(&op)) {
    }
    reader->Finish();
    std::printf("  poke %s: %s %s\n", id.c_str(), op.id().c_str(), op.message().c_str());
    if (op.stage() != gaze::v1::DONE) return "";
    const double done_s = SimTime();  // the poke's view is enrolled as it ends
    const gaze::v1::GazeState done_gaze = Gaze();
    gaze::v1::ListObjectsResponse objects;
    grpc::ClientContext list_context;
    EXPECT_TRUE(stub_->ListObjects(Deadline(&list_context), {}, &objects).ok());
    for (const gaze::v1::Object& o : objects.objects()) {
      if (std::find(o.views().begin(), o.views().end(), op.id()) == o.views().end()) continue;
      const std::optional<double> after_s = RecognisedWithin(o.id(), done_s, 5);
      if (after_s) std::printf("    %s recognised %.2f s of robot time after its poke\n", o.id().c_str(), *after_s);
      if (!after_s) {
        const gaze::v1::GazeState now = Gaze();  // a gaze turned away is attention's doing, not recognition's
        std::printf("    %s not recognised within 5 s of its poke; gaze (%.0f, %.0f) deg then, (%.0f, %.0f) now\n", o.id().c_str(),
                    done_gaze.gaze_azimuth_deg(), done_gaze.gaze_elevation_deg(), now.gaze_azimuth_deg(), now.gaze_elevation_deg());
      }
      recognised_after_s_.push_back(after_s.value_or(HUGE_VAL));
      return o.id();
    }
    return "";
  }
  gaze::v1::GazeState Gaze() {
    gaze::v1::GazeState state;
    grpc::ClientContext context;
    EXPECT_TRUE(stub_->GetGazeState(Deadline(&context), {}, &state).ok());
    return state;
  }
  double SimTime() {
    gaze::v1::SimClock clock;
    grpc::ClientContext context;
    EXPECT_TRUE(stub_->GetSimClock(Deadline(&context), {}, &clock).ok());
    return clock.sim_time_s();
  }
  // Robot seconds from `since_s` to the first frame searched that shows `object`, if that
  // is within `limit_s`.
  std::optional<double> RecognisedWithin(const std::string& object, double since_s, double limit_s) {
    for (double now_s = SimTime(); now_s - since_s <= limit_s; now_s = SimTime()) {
      gaze::v1::Recognition seen;
      grpc::ClientContext context;
      if (stub_->RecogniseOnce(Deadline(&context), {}, &seen).ok()) {
        for (const gaze::v1::Sighting& s : seen.sightings()) {
          if (s.object() == object) return SimTime() - since_s;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return std::nullopt;
  }
  // What recognition sees in the latest frame: each sighting's object, centre and box.
  std::string Seen() {
    gaze::v1::Recognition seen;
    grpc::ClientContext context;
    if (!stub_->RecogniseOnce(Deadline(&context), {}, &seen).ok()) return "(no answer)";
    std::string text;
    for (const gaze::v1::Sighting& s : seen.sightings()) {
      char one[160];
      std::snprintf(one, sizeof(one), "%s at (%.0f, %.0f) box (%d, %d) %dx%d; ", s.object().c_str(), s.centre_u(), s.centre_v(),
                    s.box_x(), s.box_y(), s.box_width(), s.box_height());
      text += one;
    }
    return text.empty() ? "nothing" : text;
  }
  void Place(const std::string& id, std::optional<Eigen::Vector2d> xy) {
    gaze::v1::PlaceSimObjectRequest request;
    request.set_object(id);
    if (xy) request.mutable_table()->set_x(xy->x());
    if (xy) request.mutable_table()->set_y(xy->y());
    if (!xy) request.set_away(true);
    gaze::v1::SimClock clock;
    grpc::ClientContext context;
    const grpc::Status placed = stub_->PlaceSimObject(Deadline(&context), request, &clock);
    EXPECT_TRUE(placed.ok()) << id << ": " << placed.error_message();
    if (xy) place_[id] = *xy;
  }
  std::vector<std::string> Words() {
    gaze::v1::ListWordsResponse words;
    grpc::ClientContext context;
    EXPECT_TRUE(stub_->ListWords(Deadline(&context), {}, &words).ok());
    std::vector<std::string> kept;
    for (const gaze::v1::Word& w : words.words()) kept.push_back(w.word() + "=" + w.target() + (w.firm() ? "" : "?"));
    return kept;
  }

  // Names `object` (an egomap entry's target if `as_egomap_target`; "": what the robot fixates).
  grpc::Status Name(const std::string& word, gaze::v1::Word* kept, const std::string& object = "",
                    gaze::v1::NamingMode mode = gaze::v1::HEAR, bool as_egomap_target = false) {
    gaze::v1::NameRequest name;
    name.set_word(word);
    if (as_egomap_target) name.set_egomap_target(object);
    if (!as_egomap_target && !object.empty()) name.set_object(object);
    name.set_mode(mode);
    grpc::ClientContext context;
    return stub_->Name(Deadline(&context), name, kept);
  }
  // The session's end, as users of such robots go on: a word for what an egomap entry
  // holds; "no, this is the X" for a word given to the wrong thing; a word forgotten.
  void NameByEgomapCorrectAndForget(const std::map<std::string, std::string>& word_of,
                                    const std::map<std::string, std::string>& named_object) {
    gaze::v1::Egomap map;
    grpc::ClientContext map_context;
    ASSERT_TRUE(stub_->GetEgomap(Deadline(&map_context), {}, &map).ok());
    std::string id;  // a named object the egomap holds
    for (const auto& [scene_id, object] : named_object) {
      const bool held = std::any_of(map.entries().begin(), map.entries().end(), [&](const auto& e) { return e.target() == object; });
      if (held && word_of.count(scene_id)) id = scene_id;
    }
    ASSERT_FALSE(id.empty()) << "the egomap holds a named object after the finds";
    gaze::v1::Word kept;
    const grpc::Status by_entry = Name(word_of.at(id), &kept, named_object.at(id), gaze::v1::HEAR, true);
    ASSERT_TRUE(by_entry.ok()) << by_entry.error_message();
    EXPECT_EQ(kept.target(), named_object.at(id));
    EXPECT_EQ(kept.change(), "confirmed");

    const std::string& word = word_of.at(id);  // heard for the person: refused, then corrected
    const grpc::Status taken = Name(word, &kept, "person");
    EXPECT_EQ(taken.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << taken.error_message();
    EXPECT_EQ(gazectl::ReasonOf(taken).reason, "WORD_TAKEN");
    EXPECT_NE(taken.error_message().find("'" + word + "' names " + named_object.at(id)), std::string::npos) << taken.error_message();
    const grpc::Status corrected = Name(word, &kept, "person", gaze::v1::CORRECT);
    ASSERT_TRUE(corrected.ok()) << corrected.error_message();
    EXPECT_EQ(kept.change(), "corrected");
    EXPECT_EQ(kept.previous_target(), named_object.at(id));
    EXPECT_TRUE(kept.firm()) << "a correction is the user's word: firm at once";
    const std::vector<std::string> words = Words();
    EXPECT_NE(std::find(words.begin(), words.end(), word + "=person"), words.end()) << "ListWords has it on the person";

    gaze::v1::ForgetWordRequest forget;
    forget.set_word(word);
    grpc::ClientContext forget_context;
    ASSERT_TRUE(stub_->ForgetWord(Deadline(&forget_context), forget, &kept).ok());
    EXPECT_EQ(kept.target(), "person") << "as it was";
    gaze::v1::FindRequest find;
    find.set_word(word);
    gaze::v1::FindResult found;
    grpc::ClientContext find_context;
    const grpc::Status never = stub_->Find(Deadline(&find_context), find, &found);
    EXPECT_EQ(gazectl::ReasonOf(never).reason, "NEVER_NAMED") << never.error_message();
    grpc::ClientContext again_context;
    const grpc::Status again = stub_->ForgetWord(Deadline(&again_context), forget, &kept);
    EXPECT_EQ(again.error_code(), grpc::StatusCode::NOT_FOUND) << again.error_message();
  }

  fs::path dir_;
  SessionSize size_;
  sim::SceneSpec scene_;
  std::map<std::string, Eigen::Vector2d> place_;  // the driver's truth: where each object is
  std::vector<double> recognised_after_s_;  // of each poke filed: robot s to its first sighting
  std::unique_ptr<GazedProcess> gazed_;
  std::unique_ptr<Gaze::Stub> stub_;
};

TEST_F(NamingSession, ObjectsNamedThreeTimesAreFoundByNameAfterMovesARemovalAndAKill) {
  // The one result stream, as a client watching the session sees it.
  grpc::ClientContext events_context;
  gaze::v1::SubscribeRequest subscribe;
  subscribe.add_kinds("segmentation");
  subscribe.add_kinds("naming");
  auto events = stub_->Subscribe(&events_context, subscribe);
  std::mutex seen_mutex;
  std::vector<gaze::v1::Event> seen;
  std::thread reader([&] {
    for (gaze::v1::Event e; events->Read(&e);) {
      const std::lock_guard lock(seen_mutex);
      seen.push_back(e);
    }
  });
  // Poke each; name what each poke filed, three times (thesis 10.2).
  std::map<std::string, std::string> word_of;  // scene id -> word
  std::map<std::string, std::string> named;    // word -> scene id
  std::map<std::string, std::string> named_object;  // scene id -> the object memory's id its word names
  for (const std::string& id : size_.objects) {
    std::string object = PokeAndFile(id);
    if (object.empty()) object = PokeAndFile(id);  // a second try: the first may strike nothing
    if (object.empty()) continue;
    std::string word = id;
    std::replace(word.begin(), word.end(), '_', ' ');
    gaze::v1::Word kept;
    for (int i = 0; i < 3; ++i) {
      const grpc::Status status = Name(word, &kept, object);
      ASSERT_TRUE(status.ok() || status.error_code() == grpc::StatusCode::FAILED_PRECONDITION) << status.error_message();
      if (!status.ok()) break;  // recognition filed it with an object already named: not this word's
    }
    if (!kept.firm()) continue;
    word_of[id] = word;
    named[word] = id;
    named_object[id] = object;
  }
  gaze::v1::Status memory;
  grpc::ClientContext status_context;
  ASSERT_TRUE(stub_->GetStatus(Deadline(&status_context), {}, &memory).ok());
  for (const auto& module : memory.modules()) {
    if (module.name() == "recognition") std::printf("object memory: %s\n", module.detail().c_str());
  }
  std::fflush(stdout);
  std::printf("named %zu of %zu objects: ", named.size(), size_.objects.size());
  for (const std::string& w : Words()) std::printf("%s  ", w.c_str());
  std::printf("\n");
  const auto firm_on_stream = [&] {  // the last naming's event may still be on its way
    const std::lock_guard lock(seen_mutex);
    return static_cast<size_t>(std::count_if(seen.begin(), seen.end(), [](const auto& e) { return e.kind() == "naming.made firm"; }));
  };
  for (int wait = 0; wait < 100 && firm_on_stream() < named.size(); ++wait) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  events_context.TryCancel();
  reader.join();
  for (const auto& [word, id] : named) {
    EXPECT_TRUE(std::any_of(seen.begin(), seen.end(), [&](const gaze::v1::Event& e) {
      return e.kind() == "naming.made firm" && e.detail() == "'" + word + "'";
    })) << "'" << word << "' made firm, on the stream";
  }
  EXPECT_GE(std::count_if(seen.begin(), seen.end(), [](const auto& e) { return e.kind() == "segmentation.done"; }),
            static_cast<long>(named.size()));
  // Each poke that ended done showed its stages on the stream first, in order, under its id.
  for (const gaze::v1::Event& done : seen) {
    if (done.kind() != "segmentation.done") continue;
    std::vector<std::string> stages;
    for (const gaze::v1::Event& e : seen) {
      if (e.object() == done.object() && e.sequence() < done.sequence()) stages.push_back(e.kind());
    }
    EXPECT_EQ(stages, (std::vector<std::string>{"segmentation.fixating", "segmentation.reaching", "segmentation.contact",
                                                "segmentation.segmenting"}))
        << done.object();
  }
  ASSERT_GE(named.size(), size_.objects.size() - 1) << "pokes that cut each object out, and names that stick";
  // A newly poked object is known by sight at once (the aim: within 2 s; a plain object's
  // one view can take longer).
  std::printf("recognised after its poke: median %.2f s, slowest %.2f s of robot time, of %zu pokes filed\n",
              Median(recognised_after_s_), Median(recognised_after_s_, 1.0), recognised_after_s_.size());
  EXPECT_LE(Median(recognised_after_s_), 2.0) << "objects poked are recognised within 2 s";
  EXPECT_TRUE(std::isfinite(Median(recognised_after_s_, 1.0))) << "every object poked is recognised within 5 s";

  // The driver tidies the table (pokes moved things), moves some objects and takes one away.
  for (const sim::ObjectSpec& o : scene_.objects) Place(o.id, std::nullopt);  // a poke may have sent one where another stood
  for (const sim::ObjectSpec& o : scene_.objects) Place(o.id, o.position_xy);
  // A user looks at each named object and names what the robot fixates: the fourth naming.
  // A glance at its direction leaves it off the middle of the view; the user then centres it
  // (a look along the ray through it: the fovea names it) or clicks it (a look at its pixel:
  // the tracker follows it), in turn.
  int fixated_right = 0, fixated_wrong = 0, turn = 0;
  for (const auto& [id, word] : word_of) {
    const tracking::GazeDirection d = tracking::DirectionOf(TruePoint(id) - Eigen::Vector3d(0.1, 0, 1.4));
    gaze::v1::GazeState state;
    ASSERT_TRUE(Look(d.azimuth_rad * 180 / M_PI, d.elevation_rad * 180 / M_PI, &state).ok());
    const std::optional<Eigen::Vector2d> uv = PixelOf(id, state);
    ASSERT_TRUE(uv.has_value()) << id << " in view";
    gaze::v1::LookAtRequest look;
    if (turn++ % 2 == 0) {
      const Eigen::Vector3d ray = tracking::X_TorsoEye({}, Joints(state), tracking::Side::kLeft).linear() * tracking::Pinhole{}.Ray(*uv);
      const tracking::GazeDirection centred = tracking::DirectionOf(ray);
      look.mutable_direction()->set_azimuth_deg(centred.azimuth_rad * 180 / M_PI);
      look.mutable_direction()->set_elevation_deg(centred.elevation_rad * 180 / M_PI);
    } else {
      look.mutable_pixel()->set_u(uv->x());
      look.mutable_pixel()->set_v(uv->y());
    }
    grpc::ClientContext look_context;
    ASSERT_TRUE(stub_->LookAt(Deadline(&look_context), look, &state).ok());
    gaze::v1::Word kept;
    const grpc::Status status = Name(word, &kept);
    std::printf("  '%s' named while fixating %s: %s%s\n", word.c_str(), id.c_str(), status.ok() ? kept.change().c_str() : "",
                status.error_message().c_str());
    if (!status.ok()) std::printf("    %s at (%.0f, %.0f) px; recognition sees %s\n", id.c_str(), uv->x(), uv->y(), Seen().c_str());
    ASSERT_TRUE(status.ok() || status.error_code() == grpc::StatusCode::FAILED_PRECONDITION) << status.error_message();
    const bool right = status.ok() && kept.target() == named_object[id] && kept.namings() == 4;
    fixated_right += right ? 1 : 0;
    fixated_wrong += (status.ok() && !right) || gazectl::ReasonOf(status).reason == "WORD_TAKEN" ? 1 : 0;
  }
  std::printf("named while fixating: %d of %zu right, %d another object\n", fixated_right, word_of.size(), fixated_wrong);
  EXPECT_EQ(fixated_wrong, 0) << "a word heard while fixating one object is not given to another";
  EXPECT_GE(fixated_right + 1, static_cast<int>(word_of.size())) << "looking at an object and naming it names it";
  std::vector<std::string> ids;
  for (const auto& [id, word] : word_of) ids.push_back(id);
  const std::string removed = ids.back();
  const auto rearrange = [&] {
    for (size_t i = 0; i < 2 && i + 1 < ids.size(); ++i) {
      const Eigen::Vector2d& xy = place_[ids[i]];
      Place(ids[i], Eigen::Vector2d(xy.x() + 0.12, xy.y()));
    }
    Place(removed, std::nullopt);
  };
  rearrange();

  const char* seed = std::getenv("GAZED_SESSION_SEED");  // another seed: other head poses and order
  std::mt19937 random(seed != nullptr ? static_cast<unsigned>(std::stoul(seed)) : 7u);
  std::uniform_real_distribution<double> azimuth(-40, 40), elevation(-40, 5);
  int present = 0, found_right = 0, wrong = 0, gone_asked = 0, gone_right = 0;
  std::vector<double> robot_s, wall_ms;
  const std::vector<std::string> words_before = Words();
  for (int i = 0; i < size_.finds; ++i) {
    if (i == size_.finds / 2) {  // kill -9 halfway; the robot's world is as the driver left it
      gazed_->process().Signal(SIGKILL);
      gazed_->process().Wait(std::chrono::seconds(10));
      Start();
      place_.clear();
      for (const sim::ObjectSpec& o : scene_.objects) place_[o.id] = o.position_xy;
      rearrange();
      EXPECT_EQ(Words(), words_before) << "every name survives a kill -9";
    }
    const std::string id = ids[std::uniform_int_distribution<size_t>(0, ids.size() - 1)(random)];
    gaze::v1::GazeState away;
    Look(azimuth(random), elevation(random), &away);
    gaze::v1::FindRequest request;
    request.set_word(word_of[id]);
    gaze::v1::FindResult found;
    grpc::ClientContext context;
    const grpc::Status status = stub_->Find(Deadline(&context, 60), request, &found);
    if (id == removed) {
      ++gone_asked;
      const bool right = status.error_code() == grpc::StatusCode::NOT_FOUND &&
                         status.error_message().find("not there now") != std::string::npos;
      gone_right += right;
      std::printf("  find '%s' (taken away): %s\n", word_of[id].c_str(), status.error_message().c_str());
      continue;
    }
    ++present;
    if (!status.ok()) {
      std::printf("  find '%s': %s\n", word_of[id].c_str(), status.error_message().c_str());
      continue;
    }
    robot_s.push_back(found.robot_s());
    wall_ms.push_back(found.wall_ms());
    // Right if, of every object where the driver put it, the one asked for is nearest the
    // fixated pixel, and within 60 px (13 cm at 0.65 m, the objects' least spacing).
    std::string nearest;
    double best = 60;  // px
    // The fixated pixel: the tracker's target while it tracks, else the fovea (a plain
    // object is held by its place).
    const bool tracking = found.gaze().tracker_state() == "tracking" || found.gaze().tracker_state() == "slipping";
    const Eigen::Vector2d fixated = tracking ? Eigen::Vector2d(found.gaze().target_u(), found.gaze().target_v())
                                             : Eigen::Vector2d(tracking::Pinhole{}.cx, tracking::Pinhole{}.cy);
    for (const auto& [other, xy] : place_) {
      if (other == removed) continue;
      const std::optional<Eigen::Vector2d> uv = PixelOf(other, found.gaze());
      const double d = uv ? (*uv - fixated).norm() : 1e9;
      if (d < best) best = d, nearest = other;
    }
    found_right += nearest == id;
    wrong += !nearest.empty() && nearest != id;
    if (nearest == id) {  // its egomap entry is refreshed: the next find looks where it is now
      gaze::v1::Egomap map;
      grpc::ClientContext map_context;
      ASSERT_TRUE(stub_->GetEgomap(Deadline(&map_context), {}, &map).ok());
      const auto entry = std::find_if(map.entries().begin(), map.entries().end(),
                                      [&](const gaze::v1::EgomapEntry& e) { return e.target() == found.target(); });
      ASSERT_NE(entry, map.entries().end()) << found.target() << " has no egomap entry after it was found";
      EXPECT_TRUE(entry->present());
      EXPECT_LT(std::hypot(entry->azimuth_deg() - found.azimuth_deg(), entry->elevation_deg() - found.elevation_deg()), 5)
          << found.target() << "'s entry is at " << entry->azimuth_deg() << ", " << entry->elevation_deg()
          << " deg; it was found at " << found.azimuth_deg() << ", " << found.elevation_deg();
    }
    const std::optional<Eigen::Vector2d> truth = PixelOf(id, found.gaze());
    std::printf("  find '%s': %s by %s, %d looks, %.1f s robot, %.0f ms wall; nearest truth %s (%.0f px); sighting %.0f px "
                "from its truth; fixated (%.0f, %.0f) on %s, sighting (%.0f, %.0f), truth (%.0f, %.0f)\n", word_of[id].c_str(), found.target().c_str(), gaze::v1::FoundBy_Name(found.found_by()).c_str(),
                found.looks(), found.robot_s(), found.wall_ms(), nearest.empty() ? "none" : nearest.c_str(), best,
                truth ? (*truth - Eigen::Vector2d(found.u(), found.v())).norm() : -1.0, fixated.x(), fixated.y(), found.gaze().target().c_str(), found.u(), found.v(), truth ? truth->x() : -1, truth ? truth->y() : -1);
  }
  std::printf("session: %d finds of objects on the table, %d found (%.0f%%), %d wrong objects; %d of %d 'gone' answers "
              "right for the one taken away; time per find median %.1f s robot / %.0f ms wall, p95 %.1f s / %.0f ms\n",
              present, found_right, 100.0 * found_right / std::max(1, present), wrong, gone_right, gone_asked,
              Median(robot_s), Median(wall_ms), Median(robot_s, 0.95), Median(wall_ms, 0.95));
  EXPECT_GE(found_right, present * 8 / 10) << "found objects still on the table";
  EXPECT_EQ(wrong, 0) << "fixated another object";
  EXPECT_EQ(gone_right, gone_asked) << "the removed one is answered as gone";
  NameByEgomapCorrectAndForget(word_of, named_object);
}

}  // namespace
}  // namespace gazed::testing
