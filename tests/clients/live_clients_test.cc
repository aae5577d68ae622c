#include "clients/gazeview/live_clients.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace gazeview {
namespace {

// A page that records what it was sent and can be held up, as a slow browser is.
class RecordingPage {
 public:
  LiveClients::Writer writer() {
    return [this](bool binary, const std::string& data) {
      std::unique_lock<std::mutex> lock(mutex_);
      released_.wait(lock, [this] { return !held_; });
      (binary ? frames_ : texts_).push_back(data);
      changed_.notify_all();
      return !broken_;
    };
  }
  void Hold() { std::lock_guard<std::mutex> lock(mutex_); held_ = true; }
  void Release() {
    { std::lock_guard<std::mutex> lock(mutex_); held_ = false; }
    released_.notify_all();
  }
  void Break() { std::lock_guard<std::mutex> lock(mutex_); broken_ = true; }
  // Waits (up to `timeout`) until `count` messages of the kind arrived; what arrived.
  std::vector<std::string> Await(bool binary, size_t count, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, timeout, [&] { return (binary ? frames_ : texts_).size() >= count; });
    return binary ? frames_ : texts_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable released_, changed_;
  bool held_ = false, broken_ = false;
  std::vector<std::string> frames_, texts_;
};

TEST(LiveClientsTest, AJoiningPageGetsTheLatestFrameAndTheKeptTexts) {
  LiveClients live;
  live.PublishText("status", "status 1", 1);
  live.PublishText("status", "status 2", 1);
  for (const char* event : {"e1", "e2", "e3"}) live.PublishText("event", event, 2);
  live.PublishText("ping", "not kept", 0);
  live.PublishFrame("left_eye", "frame 1");
  live.PublishFrame("left_eye", "frame 2");
  RecordingPage page;
  const int id = live.Add(page.writer());
  EXPECT_EQ(page.Await(false, 3), (std::vector<std::string>{"e2", "e3", "status 2"}));
  EXPECT_EQ(page.Await(true, 1), (std::vector<std::string>{"frame 2"}));
  live.Remove(id);
  EXPECT_EQ(live.count(), 0u);
}

TEST(LiveClientsTest, ASlowPageSkipsFramesAndDelaysNoOtherPage) {
  LiveClients live;
  RecordingPage slow, quick;
  const int slow_id = live.Add(slow.writer());
  live.Add(quick.writer());
  slow.Hold();
  live.PublishFrame("left_eye", "first");
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the slow page's sender is now held in "first"
  for (int i = 0; i < 100; ++i) live.PublishFrame("left_eye", "frame " + std::to_string(i));
  EXPECT_EQ(quick.Await(true, 1).empty(), false);  // published while the slow page was held
  EXPECT_GT(live.frames_skipped(), 0);
  slow.Release();
  const std::vector<std::string> got = slow.Await(true, 2);
  ASSERT_EQ(got.size(), 2u) << "the held page gets the first frame and then only the newest";
  EXPECT_EQ(got[1], "frame 99");
  live.Remove(slow_id);
}

TEST(LiveClientsTest, APageThatAcknowledgesIsSentNoMoreFramesInFlightThanItAsked) {
  LiveClients live;
  RecordingPage page;
  const int id = live.Add(page.writer());
  live.SetFramesInFlight(id, 2);
  for (int i = 0; i < 5; ++i) {
    live.PublishFrame("left_eye", "left " + std::to_string(i));
    page.Await(true, static_cast<size_t>(std::min(i + 1, 2)));
  }
  live.PublishFrame("right_eye", "right 0");  // another channel has its own window
  EXPECT_EQ(page.Await(true, 3), (std::vector<std::string>{"left 0", "left 1", "right 0"}));
  EXPECT_EQ(page.Await(true, 4, std::chrono::milliseconds(200)).size(), 3u) << "sent beyond the window";
  live.Acknowledge(id, "left_eye");
  EXPECT_EQ(page.Await(true, 4).back(), "left 4") << "the newest frame, not the next in line";
  live.Acknowledge(id, "left_eye");
  live.Acknowledge(id, "left_eye");  // more than were sent: ignored
  live.Acknowledge(id, "mask");      // nothing in flight there
  live.PublishFrame("left_eye", "left 5");
  ASSERT_EQ(page.Await(true, 5).size(), 5u);
  live.PublishFrame("left_eye", "left 6");
  ASSERT_EQ(page.Await(true, 6).size(), 6u);
  live.PublishFrame("left_eye", "left 7");
  EXPECT_EQ(page.Await(true, 7, std::chrono::milliseconds(200)).size(), 6u) << "two in flight again";
  EXPECT_GT(live.frames_skipped(), 0);
  live.SetFramesInFlight(id, 0);  // no limit: the held frame goes at once
  EXPECT_EQ(page.Await(true, 7).back(), "left 7");
  live.Remove(id);
}

// Camera frames are encoded for the channels some page wants, as wide as the widest page
// draws them, and as they come while any page has not said how wide it draws.
TEST(LiveClientsTest, FramesAreEncodedOnlyIfWantedAndAsWideAsTheWidestPageDrawsThem) {
  LiveClients live;
  EXPECT_EQ(live.FrameWidth(), 0) << "no page";
  EXPECT_FALSE(live.Wanted("left_eye")) << "no page: nothing is worth encoding";
  RecordingPage narrow, wide;
  const int a = live.Add(narrow.writer()), b = live.Add(wide.writer());
  EXPECT_TRUE(live.Wanted("attention")) << "a page that has not said takes every channel";
  live.SetChannels(a, {"left_eye"});
  live.SetChannels(b, {"left_eye", "right_eye"});
  EXPECT_FALSE(live.Wanted("attention")) << "no page shows the attention map";
  EXPECT_TRUE(live.Wanted("right_eye"));
  EXPECT_EQ(live.FrameWidth(), 0) << "pages that have not said";
  live.SetFrameWidth(a, 200);
  EXPECT_EQ(live.FrameWidth(), 0) << "one page has not said";
  live.SetFrameWidth(b, 300);
  EXPECT_EQ(live.FrameWidth(), 300);
  live.Remove(b);
  EXPECT_EQ(live.FrameWidth(), 200) << "the wide page has gone";
  live.SetFrameWidth(a, -5);
  EXPECT_EQ(live.FrameWidth(), 0) << "a page that asks for nothing gets frames as they come";
  live.Remove(a);
}

TEST(LiveClientsTest, AHeldPagesTextQueueIsBoundedAndDropsTheOldest) {
  LiveClients live;
  RecordingPage page;
  live.Add(page.writer());
  page.Hold();
  live.PublishText("event", "first", 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const int sent = static_cast<int>(LiveClients::kMaxQueued) + 10;
  for (int i = 0; i < sent; ++i) live.PublishText("event", std::to_string(i), 0);
  EXPECT_EQ(live.texts_dropped(), 10);
  page.Release();
  const std::vector<std::string> got = page.Await(false, 1 + LiveClients::kMaxQueued);
  ASSERT_EQ(got.size(), 1 + LiveClients::kMaxQueued);
  EXPECT_EQ(got[1], "10");
  EXPECT_EQ(got.back(), std::to_string(sent - 1));
}

TEST(LiveClientsTest, APageThatIsGoneIsWrittenToNoMoreAndRemovesCleanly) {
  LiveClients live;
  RecordingPage page;
  const int id = live.Add(page.writer());
  page.Break();
  live.PublishText("event", "one", 0);
  ASSERT_EQ(page.Await(false, 1).size(), 1u);
  live.PublishText("event", "two", 0);
  live.PublishFrame("left_eye", "frame");
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(page.Await(false, 2, std::chrono::milliseconds(200)).size(), 1u) << "written to after its writer failed";
  live.Remove(id);
  live.Remove(id);  // twice (a close after a failed write) is harmless
}

}  // namespace
}  // namespace gazeview
