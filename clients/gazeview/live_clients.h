#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

namespace gazeview {

/// The pages connected over WebSocket and what each still has to be sent, so that nothing
/// gazed publishes waits on a slow page. Each page has its own sender thread.
/// - Frames (binary) are conflated per channel: a page that cannot keep up skips frames.
///   A page that acknowledges its frames (SetFramesInFlight) is sent at most that many of
///   a channel before it acknowledges one, so frames cannot pile up in the socket and the
///   browser's queues behind a page that has fallen behind: it is shown the newest.
/// - Text messages are kept per key: the last `keep` of each key are replayed to a page
///   that joins (keep 1: the latest status; keep 100: the event log); a page's own queue
///   holds at most kMaxQueued, beyond which the oldest are dropped.
/// Thread-safe.
class LiveClients {
 public:
  /// Sends one message to one page; false when the page is gone.
  using Writer = std::function<bool(bool binary, const std::string& data)>;
  static constexpr size_t kMaxQueued = 256;

  LiveClients();
  LiveClients(const LiveClients&) = delete;
  LiveClients& operator=(const LiveClients&) = delete;
  /// Stops every sender.
  ~LiveClients();

  /// A new page: it is sent the latest frame of each channel and the kept messages.
  /// Returns its id for Remove.
  int Add(Writer writer);
  /// The page is gone: its sender stops before this returns, so `writer` is not used after.
  void Remove(int id);

  /// The frame channels page `id` wants; none set: all of them.
  void SetChannels(int id, std::set<std::string> channels);

  /// Page `id` draws camera frames at most `width` px wide (its canvas on the screen); 0,
  /// the default, takes them as they come.
  void SetFrameWidth(int id, int width);
  /// The width camera frames are encoded at: the widest any page draws them, 0 for as they
  /// come (a page that has not said, or none connected).
  int FrameWidth() const;

  /// Page `id` acknowledges its frames: at most `frames` (> 0) of a channel are sent to it
  /// and not yet acknowledged; 0 (the default) sends as fast as the socket takes them.
  void SetFramesInFlight(int id, int frames);
  /// Page `id` has taken a frame of `channel` off the wire.
  void Acknowledge(int id, const std::string& channel);

  /// A frame of `channel` ("left_eye", "attention", "mask", ...), replacing one not sent
  /// yet, for the pages that want that channel.
  void PublishFrame(const std::string& channel, std::string bytes);
  /// A text message under `key`; the last `keep` of that key are replayed to new pages.
  void PublishText(const std::string& key, std::string text, size_t keep);

  /// Pages connected now.
  size_t count() const;
  /// Whether any page wants frames of `channel` (so they are worth encoding).
  bool Wanted(const std::string& channel) const;
  /// Frames replaced before they were sent, and text messages dropped, over all pages.
  long frames_skipped() const;
  long texts_dropped() const;

 private:
  struct Page;
  void Send(Page* page);
  static bool MaySend(const Page& page, const std::string& channel);
  static bool HasWork(const Page& page);

  mutable std::mutex mutex_;
  int next_id_ = 1;
  std::map<int, std::unique_ptr<Page>> pages_;
  std::map<std::string, std::string> latest_frames_;
  std::map<std::string, std::deque<std::string>> kept_texts_;
  long frames_skipped_ = 0, texts_dropped_ = 0;
};

}  // namespace gazeview
