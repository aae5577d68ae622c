#include "service/behaviour/find_behaviour.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <iomanip>
#include <sstream>

#include "common/units.h"
#include "service/base/log.h"

namespace gazed {
namespace {

constexpr auto kPoll = std::chrono::milliseconds(10);
constexpr double kNearTargetPx = 48;  // a sighting this near the tracked pixel is of what is tracked
constexpr int kConfirmFrames = 3;     // recognition may miss an object on a frame or two
// Around the last place, from near to far: the view spans 60 x 45 deg, so these overlap it by half.
constexpr double kSearchDeg[][2] = {{25, 0}, {-25, 0}, {0, -18}, {0, 18}, {25, -18}, {-25, -18}, {25, 18}, {-25, 18}};

std::string Degrees(const tracking::GazeDirection& d) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(1) << "azimuth " << Deg(d.azimuth_rad) << ", elevation " << Deg(d.elevation_rad)
       << " deg";
  return text.str();
}

}  // namespace

const char* FoundByName(FoundBy by) { return by == FoundBy::kLastPlace ? "last_place" : "searched_nearby"; }

struct FindBehaviour::Job {
  struct Waiter {
    std::function<bool()> cancelled;
    Done done;
  };
  std::string word, target;
  std::chrono::steady_clock::time_point started;
  double started_robot_s = 0;
  int looks = 0;
  std::atomic<bool> superseded{false};

  /// A find for the same thing joins the one on its way: it ends when the last of them.
  void Join(Waiter waiter, std::chrono::steady_clock::time_point until) {
    const std::lock_guard lock(mutex);
    waiters.push_back(std::move(waiter));
    deadline = std::max(deadline, until);
  }
  std::chrono::steady_clock::time_point Deadline() {
    const std::lock_guard lock(mutex);
    return deadline;
  }
  /// Every client that asked has gone.
  bool Cancelled() {
    const std::lock_guard lock(mutex);
    return std::all_of(waiters.begin(), waiters.end(), [](const Waiter& w) { return w.cancelled && w.cancelled(); });
  }
  void End(const Result& result) {
    std::vector<Waiter> ending;
    {
      const std::lock_guard lock(mutex);
      ending.swap(waiters);
    }
    for (const Waiter& w : ending) w.done(result);
  }

 private:
  std::mutex mutex;
  std::vector<Waiter> waiters;
  std::chrono::steady_clock::time_point deadline;
};

FindBehaviour::FindBehaviour(const Lexicon& lexicon, LookBehaviour& look, const Arbiter& arbiter, GazeStage& gaze,
                             Sight sight, PokedAt poked_at, OnEnd on_end)
    : lexicon_(lexicon), look_(look), arbiter_(arbiter), gaze_(gaze), sight_(std::move(sight)), poked_at_(std::move(poked_at)),
      on_end_(std::move(on_end)), worker_([this] { Work(); }) {}

FindBehaviour::~FindBehaviour() {
  Stop();
  worker_.join();
}

void FindBehaviour::Stop() {
  std::deque<std::shared_ptr<Job>> dropped;
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    dropped.swap(queue_);
  }
  wake_.notify_all();
  for (const auto& job : dropped) job->End(FindError(FindError::Code::kShuttingDown, "gazed is shutting down"));
}

void FindBehaviour::Find(const std::string& word, std::chrono::steady_clock::time_point deadline,
                         std::function<bool()> cancelled, Done done) {
  const std::optional<WordEntry> entry = lexicon_.Find(word);
  if (!entry) {
    throw FindError(FindError::Code::kNeverNamed, "'" + Lexicon::Normalise(word) +
                                                      "' has never been named: name what it is while the robot "
                                                      "fixates it (gazectl name WORD), three times to make it firm");
  }
  Job::Waiter waiter{std::move(cancelled), std::move(done)};
  std::deque<std::shared_ptr<Job>> superseded;
  {
    const std::lock_guard lock(mutex_);
    if (stopping_) throw FindError(FindError::Code::kShuttingDown, "gazed is shutting down");
    // Many clients asking for the same thing share one find rather than supersede each other.
    for (const std::shared_ptr<Job>& same : {running_, queue_.empty() ? nullptr : queue_.back()}) {
      if (same && !same->superseded && same->target == entry->holder) return same->Join(std::move(waiter), deadline);
    }
    auto job = std::make_shared<Job>();
    job->word = entry->word;
    job->target = entry->holder;
    job->Join(std::move(waiter), deadline);
    superseded.swap(queue_);
    if (running_) running_->superseded = true;
    queue_.push_back(job);
  }
  wake_.notify_all();
  for (const auto& old : superseded) old->End(FindError(FindError::Code::kSuperseded, "superseded by a newer find"));
}

void FindBehaviour::Work() {
  for (;;) {
    std::shared_ptr<Job> job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      job = queue_.front();
      queue_.pop_front();
      running_ = job;
    }
    const Result result = Run(*job);
    {
      const std::lock_guard lock(mutex_);
      running_.reset();
    }
    if (on_end_) on_end_(job->word, result);
    job->End(result);
  }
}

void FindBehaviour::CheckGoing(Job& job) const {
  using Code = FindError::Code;
  if (job.superseded) throw FindError(Code::kSuperseded, "superseded by a newer find");
  if (job.Cancelled()) throw FindError(Code::kCancelled, "the client cancelled the find");
  if (std::chrono::steady_clock::now() > job.Deadline()) {
    throw FindError(Code::kDeadline, "'" + job.word + "' (" + job.target + ") not found before the deadline, after " +
                                         std::to_string(job.looks) + " looks (is the simulation paused? gazectl sim resume)");
  }
  if (stopping_) throw FindError(Code::kShuttingDown, "gazed is shutting down");
}

FindBehaviour::Result FindBehaviour::Run(Job& job) {
  job.started = std::chrono::steady_clock::now();
  job.started_robot_s = gaze_.Snapshot().time_s;
  try {
    if (job.target != "person") return FindObject(job, job.target);
    const LookBehaviour::Result looked = LookAndWait(job, PersonTarget{});
    if (const auto* error = std::get_if<GazeRequestError>(&looked)) throw FindError(FindError::Code::kNotReady, error->what());
    const GazeSnapshot& s = std::get<GazeSnapshot>(looked);
    if (s.target != "person" || !tracking::FollowsTarget(s.tracker_state)) {
      throw FindError(FindError::Code::kGone, "'" + job.word + "' is the person's name, and no face is where the person "
                                                               "was last seen (" + Degrees(s.gaze) + ")");
    }
    return FoundAt(job, job.target, FoundBy::kLastPlace, ObjectSighting{0, {}, cv::Point2f(s.target_px), 1, 1});
  } catch (const FindError& error) {
    GAZED_LOG(Info) << "find '" << job.word << "': " << error.what();
    return error;
  }
}

FindBehaviour::Result FindBehaviour::FindObject(Job& job, const std::string& target) {
  std::optional<tracking::EgomapEntry> entry;
  for (const tracking::EgomapEntry& e : gaze_.EgomapEntries()) {
    if (e.target == target) entry = e;
  }
  const Eigen::Vector3d origin = gaze_.egomap().options().origin_Torso;
  Eigen::Vector3d place;  // torso frame
  std::string last;
  if (entry) {
    place = entry->Point(origin);
    // The wall clock: the robot's restarts with a new gazed.
    const double now_unix_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    const double ago_s = entry->seen_unix_s > 0 ? now_unix_s - entry->seen_unix_s : job.started_robot_s - entry->seen_s;
    last = "last seen at " + Degrees(entry->direction) + " (from the egomap origin) " + std::to_string(std::lround(ago_s)) +
           " s ago";
    const LookBehaviour::Result looked = LookAndWait(job, target);
    if (std::holds_alternative<GazeSnapshot>(looked)) {
      if (const auto seen = Confirm(job, target, true)) return FoundAt(job, target, FoundBy::kLastPlace, *seen);
    }
  } else if (const std::optional<Eigen::Vector3d> poked = poked_at_(target)) {
    place = *poked;
    last = "never seen since it was poked at " + Degrees(tracking::DirectionOf(place - origin)) + " (from the egomap origin)";
    LookAndWait(job, gaze_.DirectionFromEye(place));
  } else {
    throw FindError(FindError::Code::kNeverSeen, "'" + job.word + "' names " + target +
                                                     ", which the robot has neither seen nor poked: there is no place to look");
  }
  // Not where it was: anywhere in this view, then around it.
  for (size_t i = 0;; ++i) {
    if (const auto seen = Confirm(job, target, false)) {
      LookAndWait(job, Eigen::Vector2d(seen->centre.x, seen->centre.y));
      if (const auto fixated = Confirm(job, target, true)) return FoundAt(job, target, FoundBy::kSearchedNearby, *fixated);
    }
    if (i == std::size(kSearchDeg)) break;
    const tracking::GazeDirection centre = gaze_.DirectionFromEye(place);
    const tracking::GazeDirection next{centre.azimuth_rad + Rad(kSearchDeg[i][0]), centre.elevation_rad + Rad(kSearchDeg[i][1])};
    if (std::holds_alternative<GazeRequestError>(LookAndWait(job, next))) continue;  // out of reach: the next
  }
  throw FindError(FindError::Code::kGone, "'" + job.word + "' names " + target + ", " + last +
                                              "; it is not there now, nor within 25 deg of there");
}

LookBehaviour::Result FindBehaviour::LookAndWait(Job& job, const LookTarget& target) {
  CheckGoing(job);
  // A strike half done would leave the arm where it stopped and the object half pushed.
  while (arbiter_.Holder(Resource::kHead) == "poke") {
    std::this_thread::sleep_for(kPoll);
    CheckGoing(job);
  }
  auto done = std::make_shared<std::promise<LookBehaviour::Result>>();
  std::future<LookBehaviour::Result> result = done->get_future();
  try {
    look_.Look(target, job.Deadline(), [done](const LookBehaviour::Result& r) { done->set_value(r); });
  } catch (const GazeRequestError& error) {
    return error;  // out of reach: nothing moved
  }
  ++job.looks;
  while (result.wait_for(kPoll) != std::future_status::ready) CheckGoing(job);
  LookBehaviour::Result looked = result.get();
  GAZED_LOG(Debug) << "find '" << job.word << "': look " << job.looks << " ended "
                   << (std::holds_alternative<GazeSnapshot>(looked) ? "on " + std::get<GazeSnapshot>(looked).target + " (" +
                                                                      tracking::TrackerStateName(std::get<GazeSnapshot>(looked).tracker_state) + ")"
                                                                : std::string(std::get<GazeRequestError>(looked).what()));
  if (const auto* error = std::get_if<GazeRequestError>(&looked)) {
    using Code = GazeRequestError::Code;
    switch (error->code()) {  // what ends the find, not just this look
      case Code::kSuperseded: throw FindError(FindError::Code::kSuperseded, std::string("the head was taken: ") + error->what());
      case Code::kShuttingDown: throw FindError(FindError::Code::kShuttingDown, error->what());
      case Code::kDeadline: CheckGoing(job); break;  // the find's deadline is the look's
      default: break;
    }
  }
  return looked;
}

std::optional<ObjectSighting> FindBehaviour::Confirm(Job& job, const std::string& target, bool near_target) {
  double after_s = gaze_.Snapshot().time_s;
  for (int frame = 0; frame < kConfirmFrames; ++frame) {
    std::optional<GazeView> view;
    for (;;) {
      CheckGoing(job);
      view = gaze_.LatestView();
      if (view && view->time_s > after_s) break;
      std::this_thread::sleep_for(kPoll);
    }
    after_s = view->time_s;
    const std::optional<ObjectSighting> seen = sight_(view->left_rgb, target);
    const GazeSnapshot s = gaze_.Snapshot();
    GAZED_LOG(Debug) << "find '" << job.word << "': frame at " << view->time_s << " s: " << target
                     << (seen ? " seen at (" + std::to_string(seen->centre.x) + ", " + std::to_string(seen->centre.y) + ")" : " not seen")
                     << "; tracker " << tracking::TrackerStateName(s.tracker_state) << " at (" << s.target_px.x << ", " << s.target_px.y << ")";
    if (!seen) continue;
    if (!near_target) return seen;
    // Tracked, near the tracker's target; a plain object looked at by its pixel is held by
    // its place, so near the fovea.
    const cv::Point2d at = tracking::FollowsTarget(s.tracker_state) ? s.target_px : cv::Point2d(view->left_rgb.cols / 2.0, view->left_rgb.rows / 2.0);
    if (std::hypot(seen->centre.x - at.x, seen->centre.y - at.y) >= kNearTargetPx) continue;
    if (s.target != target) FileSighting(job, target, *view, *seen);
    return seen;
  }
  return std::nullopt;
}

// The gaze files what it tracks; a plain object it holds by its place (or tracks under
// another id) the find files itself, so that the next find looks where it is now.
void FindBehaviour::FileSighting(const Job& job, const std::string& target, const GazeView& view,
                                 const ObjectSighting& seen) {
  const cv::Rect box = seen.box.area() > 0 ? seen.box : cv::Rect(cv::Point(seen.centre) - cv::Point(8, 8), cv::Size(16, 16));
  try {
    gaze_.FileSighting(target, Eigen::Vector2d(seen.centre.x, seen.centre.y), tracking::ColourHistogram::Of(view.left_rgb, box));
  } catch (const tracking::EgomapError& error) {
    GAZED_LOG(Warn) << "find '" << job.word << "': " << target << " found, but its egomap entry is not refreshed: "
                    << error.what();
  }
}

Found FindBehaviour::FoundAt(const Job& job, const std::string& target, FoundBy by, const ObjectSighting& seen) const {
  Found found;
  found.word = job.word;
  found.target = target;
  found.by = by;
  found.gaze = gaze_.Snapshot();
  const Eigen::Vector3d from_origin = found.gaze.fixation_Torso - gaze_.egomap().options().origin_Torso;
  found.direction = tracking::DirectionOf(from_origin);
  found.distance_m = from_origin.norm();
  found.pixel = cv::Point2d(seen.centre);
  found.confidence = seen.confidence;
  found.looks = job.looks;
  found.robot_s = found.gaze.time_s - job.started_robot_s;
  found.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - job.started).count();
  GAZED_LOG(Info) << "find '" << job.word << "': " << target << " by " << FoundByName(by) << " after " << job.looks
                  << " looks, " << found.robot_s << " s";
  return found;
}

}  // namespace gazed
