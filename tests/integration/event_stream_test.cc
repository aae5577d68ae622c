// The one result stream (Subscribe) through gazed's real gRPC API on the simulated robot:
// numbered events of every kind, filtered by kind and by object, resumed after a
// reconnect, and refused with OUT_OF_RANGE when what a client asks to resume from is not
// held.
#include <algorithm>
#include <thread>

#include <gtest/gtest.h>

#include "clients/grpc_call.h"
#include "gaze/v1/gaze.grpc.pb.h"
#include "tests/integration/gazed_fixture.h"

namespace gazed::testing {
namespace {

using gaze::v1::Gaze;

const std::vector<std::string> kFastSim = {"--set", "camera.source=sim", "--set", "sim.mode=fast"};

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
  GazedProcess gazed(kFastSim);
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

  // Filtered by object: resumed before one, only the events about the thing it is about.
  // Flat-track's poses can fill the first 40: read on until an event is about something,
  // and 100 more.
  std::vector<gaze::v1::Event> seen = all;
  const auto about_something = [](const gaze::v1::Event& e) { return !e.object().empty(); };
  const auto read_more = [&] {
    gaze::v1::SubscribeRequest more;
    more.set_after_sequence(seen.back().sequence());
    more.set_incarnation(seen.back().incarnation());
    more.set_max_events(100);
    const std::vector<gaze::v1::Event> next = Read(*stub, more, &status);
    EXPECT_TRUE(status.ok()) << status.error_message();
    seen.insert(seen.end(), next.begin(), next.end());
  };
  while (status.ok() && std::none_of(seen.begin(), seen.end(), about_something) && seen.size() < 4000) read_more();
  read_more();
  const auto about = std::find_if(seen.begin(), seen.end(), about_something);
  ASSERT_NE(about, seen.end()) << "an event about something in the first " << seen.size();
  gaze::v1::SubscribeRequest one_object;
  one_object.set_object(about->object());
  one_object.set_after_sequence(about->sequence() - 1);  // unfiltered, the sequence has no gaps
  one_object.set_incarnation(about->incarnation());
  one_object.set_max_events(static_cast<uint32_t>(
      std::count_if(about, seen.end(), [&](const gaze::v1::Event& e) { return e.object() == about->object(); })));
  const std::vector<gaze::v1::Event> its = Read(*stub, one_object, &status);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ASSERT_EQ(its.size(), one_object.max_events());
  for (const auto& e : its) EXPECT_EQ(e.object(), about->object()) << e.kind();
  EXPECT_LT(its.size(), static_cast<size_t>(seen.end() - about)) << "events about other things were left out";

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

// The buffer keeps the last events.replay events: a client that was away longer is told,
// and what to do.
TEST(EventStreamTest, AClientAwayLongerThanTheBufferHoldsIsToldToResync) {
  std::vector<std::string> args = kFastSim;
  args.insert(args.end(), {"--set", "events.replay=100"});
  GazedProcess gazed(args);
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  auto stub = Gaze::NewStub(gazed.channel());
  gaze::v1::SubscribeRequest request;
  request.set_max_events(150);
  grpc::Status status;
  const std::vector<gaze::v1::Event> all = Read(*stub, request, &status);
  ASSERT_EQ(all.size(), 150u) << status.error_message();
  request.set_after_sequence(all[0].sequence());
  request.set_incarnation(all[0].incarnation());
  request.set_max_events(1);
  Read(*stub, request, &status);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::OUT_OF_RANGE) << status.error_message();
  EXPECT_EQ(gazectl::ReasonOf(status).reason, "EVICTED") << status.error_message();
  EXPECT_NE(status.error_message().find("the buffer keeps the last 100"), std::string::npos) << status.error_message();
  EXPECT_NE(status.error_message().find("resync"), std::string::npos) << status.error_message();
  request.set_after_sequence(all.back().sequence());  // one still held resumes
  EXPECT_EQ(Read(*stub, request, &status).size(), 1u) << status.error_message();
}

// A find ends for the clients that own it: a client that goes away mid-find cancels it,
// unless another client waits on the same find; one whose deadline passes hears why. The
// stream says how each ended.
TEST(EventStreamTest, AFindEndsWhenEveryClientWaitingOnItHasGoneOrItsDeadlinePasses) {
  GazedProcess gazed(kFastSim);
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
  const auto find = [&](grpc::ClientContext& context, std::chrono::milliseconds cancel_after) {
    gaze::v1::FindResult found;
    std::thread leaver([&] {
      if (cancel_after.count() == 0) return;
      std::this_thread::sleep_for(cancel_after);
      context.TryCancel();
    });
    const grpc::Status status = stub->Find(&context, request, &found);
    leaver.join();
    return status;
  };
  grpc::ClientContext alone;
  EXPECT_EQ(find(alone, std::chrono::milliseconds(200)).error_code(), grpc::StatusCode::CANCELLED);
  gaze::v1::Event ended;
  ASSERT_TRUE(events->Read(&ended));
  EXPECT_EQ(ended.kind(), "find.ended");
  EXPECT_EQ(ended.object(), "person") << "what the word names";
  EXPECT_NE(ended.detail().find("the client cancelled the find"), std::string::npos) << ended.detail();

  // With the clock paused no find can end but by its deadline or its clients.
  grpc::ClientContext pause_context;
  gaze::v1::SimClock clock;
  ASSERT_TRUE(stub->PauseSim(&pause_context, gaze::v1::PauseSimRequest(), &clock).ok());
  grpc::ClientContext short_deadline;
  short_deadline.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(2));
  const grpc::Status late = find(short_deadline, std::chrono::milliseconds(0));
  EXPECT_EQ(late.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << late.error_message();
  ASSERT_TRUE(events->Read(&ended));
  EXPECT_NE(ended.detail().find("not found before the deadline"), std::string::npos) << ended.detail();

  grpc::ClientContext stays, leaves;
  stays.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  grpc::Status stayed;
  std::thread staying([&] { stayed = find(stays, std::chrono::milliseconds(0)); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the first client's find is on its way
  EXPECT_EQ(find(leaves, std::chrono::milliseconds(300)).error_code(), grpc::StatusCode::CANCELLED);
  grpc::ClientContext resume_context;
  ASSERT_TRUE(stub->ResumeSim(&resume_context, gaze::v1::ResumeSimRequest(), &clock).ok());
  staying.join();
  EXPECT_TRUE(stayed.ok() || stayed.error_code() == grpc::StatusCode::NOT_FOUND)
      << "the find the other client left ran on: " << stayed.error_message();
  ASSERT_TRUE(events->Read(&ended));
  EXPECT_EQ(ended.detail().find("cancelled"), std::string::npos) << "the shared find ran to its end: " << ended.detail();
  events_context.TryCancel();
}

}  // namespace
}  // namespace gazed::testing
