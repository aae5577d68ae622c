#include "clients/gazeview/live_clients.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace gazeview {

struct LiveClients::Page {
  Writer writer;
  std::map<std::string, std::string> frames;  // channel -> the newest frame not yet sent
  std::set<std::string> channels;             // wanted; empty: all
  bool Wants(const std::string& channel) const { return channels.empty() || channels.count(channel) != 0; }
  std::deque<std::string> texts;
  int window = 0;                          // frames of a channel in flight at most; 0: no limit
  int frame_width = 0;                     // camera frames drawn at most this wide; 0: as they come
  std::map<std::string, int> in_flight;    // channel -> sent and not acknowledged
  bool stopping = false;
  std::condition_variable wake;
  std::thread sender;
};

LiveClients::LiveClients() = default;

LiveClients::~LiveClients() {
  std::vector<int> ids;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, page] : pages_) ids.push_back(id);
  }
  for (const int id : ids) Remove(id);
}

int LiveClients::Add(Writer writer) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto page = std::make_unique<Page>();
  page->writer = std::move(writer);
  for (const auto& [key, texts] : kept_texts_) page->texts.insert(page->texts.end(), texts.begin(), texts.end());
  page->frames = latest_frames_;
  Page* raw = page.get();
  raw->sender = std::thread([this, raw] { Send(raw); });
  const int id = next_id_++;
  pages_[id] = std::move(page);
  return id;
}

void LiveClients::Remove(int id) {
  std::unique_ptr<Page> page;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto found = pages_.find(id);
    if (found == pages_.end()) return;
    page = std::move(found->second);
    pages_.erase(found);
    page->stopping = true;
  }
  page->wake.notify_one();
  page->sender.join();
}

void LiveClients::SetChannels(int id, std::set<std::string> channels) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = pages_.find(id);
  if (found == pages_.end()) return;
  Page& page = *found->second;
  page.channels = std::move(channels);
  for (const auto& [channel, frame] : latest_frames_) {  // a channel switched on shows its latest frame at once
    if (page.channels.count(channel) != 0) page.frames.try_emplace(channel, frame);
  }
  page.wake.notify_one();
}

void LiveClients::SetFramesInFlight(int id, int frames) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = pages_.find(id);
  if (found == pages_.end()) return;
  found->second->window = std::max(frames, 0);
  found->second->wake.notify_one();
}

void LiveClients::SetFrameWidth(int id, int width) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = pages_.find(id);
  if (found != pages_.end()) found->second->frame_width = std::max(width, 0);
}

bool LiveClients::Wanted(const std::string& channel) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::any_of(pages_.begin(), pages_.end(), [&](const auto& p) { return p.second->Wants(channel); });
}

int LiveClients::FrameWidth() const {
  std::lock_guard<std::mutex> lock(mutex_);
  int widest = 0;
  for (const auto& [id, page] : pages_) {
    if (page->frame_width == 0) return 0;
    widest = std::max(widest, page->frame_width);
  }
  return widest;
}

void LiveClients::Acknowledge(int id, const std::string& channel) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = pages_.find(id);
  if (found == pages_.end()) return;
  const auto sent = found->second->in_flight.find(channel);
  if (sent == found->second->in_flight.end() || sent->second == 0) return;  // not ours to count
  --sent->second;
  found->second->wake.notify_one();
}

void LiveClients::PublishFrame(const std::string& channel, std::string bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [id, page] : pages_) {
    if (!page->Wants(channel)) continue;
    auto [slot, added] = page->frames.try_emplace(channel, bytes);
    if (!added) {
      slot->second = bytes;
      ++frames_skipped_;
    }
    page->wake.notify_one();
  }
  latest_frames_[channel] = std::move(bytes);
}

void LiveClients::PublishText(const std::string& key, std::string text, size_t keep) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [id, page] : pages_) {
    if (page->texts.size() >= kMaxQueued) {
      page->texts.pop_front();
      ++texts_dropped_;
    }
    page->texts.push_back(text);
    page->wake.notify_one();
  }
  if (keep == 0) return;
  std::deque<std::string>& kept = kept_texts_[key];
  kept.push_back(std::move(text));
  while (kept.size() > keep) kept.pop_front();
}

size_t LiveClients::count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pages_.size();
}

long LiveClients::frames_skipped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return frames_skipped_;
}

long LiveClients::texts_dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return texts_dropped_;
}

bool LiveClients::MaySend(const Page& page, const std::string& channel) {
  if (page.window == 0) return true;
  const auto sent = page.in_flight.find(channel);
  return sent == page.in_flight.end() || sent->second < page.window;
}

bool LiveClients::HasWork(const Page& page) {
  if (page.stopping || !page.texts.empty()) return true;
  for (const auto& [channel, frame] : page.frames)
    if (MaySend(page, channel)) return true;
  return false;
}

// Texts go before frames, so a page has a frame's context (e.g. the gaze) when it draws it.
void LiveClients::Send(Page* page) {
  std::unique_lock<std::mutex> lock(mutex_);
  bool writable = true;
  while (true) {
    page->wake.wait(lock, [page] { return HasWork(*page); });
    if (page->stopping) return;
    std::deque<std::string> texts = std::move(page->texts);
    page->texts.clear();
    std::map<std::string, std::string> frames;
    for (auto it = page->frames.begin(); it != page->frames.end();) {
      if (!MaySend(*page, it->first)) {
        ++it;  // held until the page acknowledges one; a newer frame replaces it meanwhile
        continue;
      }
      if (page->window > 0) ++page->in_flight[it->first];
      frames.insert(page->frames.extract(it++));
    }
    lock.unlock();
    for (const std::string& text : texts) writable = writable && page->writer(false, text);
    for (const auto& [channel, frame] : frames) writable = writable && page->writer(true, frame);
    lock.lock();
    if (!writable) page->wake.wait(lock, [page] { return page->stopping; });  // gone: wait for Remove
  }
}

}  // namespace gazeview
