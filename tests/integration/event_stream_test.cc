// The one result stream (Subscribe) through gazed's real gRPC API on the simulated robot:
// numbered events of every kind, filtered, resumed after a reconnect, and refused with
// OUT_OF_RANGE when what a client asks to resume from is not held.
#include <thread>

#include <gtest/gtest.h>

#include "gaze/v1/gaze.grpc.pb.h"
#include "tests/integration/gazed_fixture.h"

namespace gazed::testing {
namespace {

using gaze::v1::Gaze;

std::vector<gaze::v1::Event> Read(Gaze::Stub& stub, const gaze::v1::SubscribeRequest& request, grpc::Status* status) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  auto reader = stub.Subscribe(&context, request);
  std::vector<gaze::v1::Event> events;
  for (gaze::v1::Event e; reader->Read(&e);) events.push_back(e);
  *status = reader->Finish();
  return events;
}

TEST(EventStreamTest, EventsAreNumberedFilteredAndResumedAfterAReconnect) {
  GazedProcess gazed({"--set", "camera.source=sim", "--set", "sim.mode=fast", "--set", "egomap.path=:memory:", "--set",
                      "pokes.path=:memory:"});
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  auto stub = Gaze::NewStub(gazed.channel());
  gaze::v1::SubscribeRequest request;
  request.set_max_events(40);
  grpc::Status status;
  const std::vector<gaze::v1::Event> all = Read(*stub, request, &status);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ASSERT_EQ(all.size(), 40u);
  std::set<std::string> areas;
  for (size_t i = 1; i < all.size(); ++i) {
    EXPECT_EQ(all[i].sequence(), all[i - 1].sequence() + 1) << "no filter: no gaps";
    EXPECT_EQ(all[i].incarnation(), all[0].incarnation());
  }
  for (const auto& e : all) areas.insert(e.kind().substr(0, e.kind().find('.')));
  EXPECT_TRUE(areas.count("headpose")) << "flat-track's poses are on the stream";

  // A client that went away after all[9] resumes from there: the same events again.
  request.set_after_sequence(all[9].sequence());
  request.set_incarnation(all[9].incarnation());
  request.set_max_events(5);
  const std::vector<gaze::v1::Event> resumed = Read(*stub, request, &status);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ASSERT_EQ(resumed.size(), 5u);
  for (size_t i = 0; i < resumed.size(); ++i) {
    EXPECT_EQ(resumed[i].sequence(), all[10 + i].sequence());
    EXPECT_EQ(resumed[i].kind(), all[10 + i].kind());
  }

  // Filtered by kind: only gaze events, numbered in the one sequence (gaps are the others).
  gaze::v1::SubscribeRequest gaze_only;
  gaze_only.add_kinds("gaze");
  gaze_only.set_max_events(3);
  for (const auto& e : Read(*stub, gaze_only, &status)) EXPECT_EQ(e.kind().rfind("gaze.", 0), 0u) << e.kind();
  EXPECT_TRUE(status.ok()) << status.error_message();

  // What cannot be resumed is said so, with what to do.
  for (const auto& [after, incarnation] : {std::pair<uint64_t, std::string>{all.back().sequence() + 1000000, all[0].incarnation()},
                                           {all[5].sequence(), "12345"}}) {
    gaze::v1::SubscribeRequest bad;
    bad.set_after_sequence(after);
    bad.set_incarnation(incarnation);
    Read(*stub, bad, &status);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::OUT_OF_RANGE) << status.error_message();
    EXPECT_NE(status.error_message().find("resync"), std::string::npos) << status.error_message();
  }
}

// A client that goes away mid-find cancels its find, and only that: the stream says how it
// ended, and the next find by another client runs at once.
TEST(EventStreamTest, AFindWhoseClientGoesAwayEndsAsCancelled) {
  GazedProcess gazed({"--set", "camera.source=sim", "--set", "sim.mode=fast", "--set", "egomap.path=:memory:", "--set",
                      "pokes.path=:memory:"});
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  auto stub = Gaze::NewStub(gazed.channel());
  gaze::v1::NameRequest name;  // the person's name: its find looks for a face, and takes a while
  name.set_word("anna");
  name.set_object("person");
  gaze::v1::Word word;
  grpc::ClientContext name_context;
  ASSERT_TRUE(stub->Name(&name_context, name, &word).ok());
  // Before the first pair a find for a person's word is refused: no image to look for a face in.
  ASSERT_TRUE(AwaitStereoPair(*stub, std::chrono::seconds(20))) << "the gaze saw no stereo pair within 20 s";

  grpc::ClientContext events_context;
  gaze::v1::SubscribeRequest finds;
  finds.add_kinds("find");
  auto events = stub->Subscribe(&events_context, finds);
  gaze::v1::FindRequest request;
  request.set_word("anna");
  grpc::ClientContext find_context;
  gaze::v1::FindResult found;
  std::thread leaver([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    find_context.TryCancel();
  });
  const grpc::Status cancelled = stub->Find(&find_context, request, &found);
  leaver.join();
  EXPECT_EQ(cancelled.error_code(), grpc::StatusCode::CANCELLED);
  gaze::v1::Event ended;
  ASSERT_TRUE(events->Read(&ended));
  EXPECT_EQ(ended.kind(), "find.ended");
  EXPECT_NE(ended.detail().find("the client cancelled the find"), std::string::npos) << ended.detail();

  grpc::ClientContext again_context;
  again_context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  const grpc::Status again = stub->Find(&again_context, request, &found);
  EXPECT_TRUE(again.ok() || again.error_code() == grpc::StatusCode::NOT_FOUND) << again.error_message();
  ASSERT_TRUE(events->Read(&ended));
  EXPECT_EQ(ended.detail().find("cancelled"), std::string::npos) << "the second find ran to its end: " << ended.detail();
  events_context.TryCancel();
}

}  // namespace
}  // namespace gazed::testing
