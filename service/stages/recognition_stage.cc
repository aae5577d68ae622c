#include "service/stages/recognition_stage.h"

#include <algorithm>
#include <charconv>
#include <chrono>

#include <opencv2/imgproc.hpp>

#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"

namespace gazed {

std::string ObjectId(int object) { return "objects/" + std::to_string(object); }

std::optional<int> ParseObjectId(const std::string& id) {
  constexpr std::string_view kPrefix = "objects/";
  if (id.size() <= kPrefix.size() || id.compare(0, kPrefix.size(), kPrefix) != 0) return std::nullopt;
  int n = -1;
  const char* end = id.data() + id.size();
  const auto [at, error] = std::from_chars(id.data() + kPrefix.size(), end, n);
  if (error != std::errc() || at != end || n < 0) return std::nullopt;
  return n;
}

namespace {

// A detection's confirmed score (votes times its checks) per view of its object, for it to
// be a sighting: votes grow with the views known. On the eleven-object scene's dev views,
// with one view an object, every other object's best detection that recognition did not
// rank first scores at most 26, the right object's at least 46 where it is ranked first
// (recognition-eval's "one view each"; proposals explained away by a stronger one are gone).
constexpr double kMinScorePerView = 30;

double ScorePerView(const recognition::KnownObjects& known, const recognition::Detection& d) {
  return d.votes / std::max(1, known.enrolment().recogniser().views(d.object));
}

std::vector<recognition::Detection> Confirmed(const recognition::KnownObjects& known, const cv::Mat& rgb) {
  std::vector<recognition::Detection> found = known.Recognise(rgb);
  std::erase_if(found, [&](const recognition::Detection& d) { return ScorePerView(known, d) < kMinScorePerView; });
  return found;
}

ObjectSighting SightingOf(const recognition::KnownObjects& known, const recognition::Detection& d) {
  const double score = ScorePerView(known, d);
  return {d.object, cv::boundingRect(d.mask), d.centre, d.scale, score / (score + kMinScorePerView)};
}

}  // namespace

RecognitionStage::RecognitionStage(DdsParticipant& dds, std::string frame_id)
    : frame_id_(std::move(frame_id)), writer_(dds, kRecognitionTopic, StatusWriterQos()) {
  worker_ = std::make_unique<LatestWorker<Frame>>([this](Frame& frame) { Work(frame); });
}

void RecognitionStage::OnFrame(const Frame& frame) {
  const std::shared_ptr<const recognition::KnownObjects> known = this->known();
  if (known == nullptr || known->size() == 0) return;  // nothing to look for: no work
  worker_->Post(frame);
}

void RecognitionStage::SetKnown(std::shared_ptr<const recognition::KnownObjects> known) {
  const std::lock_guard lock(mutex_);
  known_ = std::move(known);
}

std::shared_ptr<const recognition::KnownObjects> RecognitionStage::known() const {
  const std::lock_guard lock(mutex_);
  return known_;
}

RecognitionResult RecognitionStage::Recognise(const Frame& frame) const {
  RecognitionResult result;
  result.stamp_ns = frame.stamp_ns;
  result.sequence = frame.sequence;
  const std::shared_ptr<const recognition::KnownObjects> known = this->known();
  if (known == nullptr) return result;
  result.known_objects = static_cast<int>(known->size());
  const auto start = std::chrono::steady_clock::now();
  const std::vector<recognition::Detection> found = Confirmed(*known, frame.rgb);
  result.recognise_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  for (const recognition::Detection& d : found) result.sightings.push_back(SightingOf(*known, d));
  return result;
}

std::string RecognitionStage::ObjectAt(const cv::Mat& rgb, cv::Point px, int within_px) const {
  const std::shared_ptr<const recognition::KnownObjects> known = this->known();
  if (known == nullptr || known->size() == 0) return "";
  const std::optional<recognition::Detection> seen = recognition::KnownObjects::At(Confirmed(*known, rgb), px, within_px);
  return seen ? ObjectId(seen->object) : "";
}

std::optional<ObjectSighting> RecognitionStage::Locate(const cv::Mat& rgb, const std::string& id) const {
  const std::optional<int> object = ParseObjectId(id);
  const std::shared_ptr<const recognition::KnownObjects> known = this->known();
  if (!object || known == nullptr || known->size() == 0) return std::nullopt;
  for (const recognition::Detection& d : Confirmed(*known, rgb)) {
    if (d.object == *object) return SightingOf(*known, d);
  }
  return std::nullopt;
}

void RecognitionStage::Work(const Frame& frame) {
  const RecognitionResult result = Recognise(frame);
  if (result.known_objects == 0) return;
  gaze_msgs::msg::Recognition message;
  message.header().stamp(ToStamp(frame.stamp_ns));
  message.header().frame_id(frame_id_);
  message.frame_sequence(frame.sequence);
  message.known_objects(static_cast<uint32_t>(result.known_objects));
  for (const ObjectSighting& s : result.sightings) {
    if (message.sightings().size() >= 32) break;  // the IDL's bound
    gaze_msgs::msg::Sighting sighting;
    sighting.object(ObjectId(s.object));
    sighting.box_x(s.box.x);
    sighting.box_y(s.box.y);
    sighting.box_width(s.box.width);
    sighting.box_height(s.box.height);
    sighting.centre_u(s.centre.x);
    sighting.centre_v(s.centre.y);
    sighting.scale(static_cast<float>(s.scale));
    sighting.confidence(static_cast<float>(s.confidence));
    message.sightings().push_back(std::move(sighting));
  }
  writer_.Write(message);
  if (on_result_) on_result_(result);
}

}  // namespace gazed
