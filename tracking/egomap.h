#pragma once

#include <cmath>
#include <cstdint>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/units.h"
#include "tracking/colour_histogram.h"
#include "tracking/gaze_geometry.h"

struct sqlite3;

namespace gazed::tracking {

/// The egomap file cannot be opened, read or written; the message names the file, what
/// failed and what to do about it.
class EgomapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One target in the egomap: where and when it was last seen.
struct EgomapEntry {
  std::string target;              ///< the target's id: "target-3" (anonymous), "objects/2" (recognised), "person"
  GazeDirection direction;         ///< from the egomap origin, torso frame
  double distance_m = 0;           ///< from the origin
  int azimuth_bin = 0, elevation_bin = 0;
  double seen_s = 0;               ///< time of the last sighting (or of the absence check)
  /// The same moment on the wall clock (Unix seconds): the robot clock restarts with a sim
  /// reset or a new gazed, the wall clock does not. 0 in maps written before it was kept.
  double seen_unix_s = 0;
  bool present = true;             ///< false once a look found it gone
  ColourHistogram histogram;

  /// The sighting as a torso-frame point, given the map's origin.
  Eigen::Vector3d Point(const Eigen::Vector3d& origin_Torso) const;
};

/// Options of Egomap.
struct EgomapOptions {
  double bin_rad = Rad(5);               ///< bin size in azimuth and elevation, (0, pi]
  Eigen::Vector3d origin_Torso{0, 0, 1.20};      ///< the point directions are taken from, finite
  /// A new target this like an entry (ColourHistogram::Similarity) within a bin of it is
  /// that entry seen again; [0, 1].
  double same_similarity = 0.8;
  /// An anonymous entry not seen again for this long (robot clock; at a sighting) is
  /// dropped: a fixation on nothing recognised (a patch of table, a shirt) is kept only
  /// while it may be asked for again. Named ones (objects, the person) are kept. > 0.
  double anonymous_keep_s = 30;

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// The egocentric map of thesis 8.6 (figures 8-10, 8-11): bins of azimuth and elevation
/// in the torso frame that hold which target was seen where and when, with its colour
/// histogram. Stored in SQLite: every change is one transaction, so a killed process
/// loses nothing committed. Thread-safe: perception records while requests read.
class Egomap {
 public:
  using Options = EgomapOptions;

  /// Opens or creates the map at `path` (":memory:" for none).
  /// @throws std::invalid_argument if !options.IsValid() (before the file is touched).
  /// @throws EgomapError if it cannot be opened or created, is not a SQLite database or
  /// is corrupt, or cannot be written.
  explicit Egomap(const std::string& path, const Options& options = {});
  ~Egomap();
  Egomap(const Egomap&) = delete;
  Egomap& operator=(const Egomap&) = delete;

  /// What the gaze calls a target it cannot name: "target-<n>".
  static constexpr const char* kAnonymousPrefix = "target-";
  static bool IsAnonymous(const std::string& target);

  /// Records a sighting of `target` at `p_Torso` at `time_s` (present again) and returns
  /// the id it is filed under. An anonymous target new to the map that looks like an entry
  /// less than a bin away (Options::same_similarity) is that entry seen again, so a thing
  /// keeps one id however often attention comes back to it. A named target (a recognised
  /// object, the person) takes the place of the anonymous entries less than a bin away
  /// that look like it: they were sightings of it before it was known. Anonymous entries
  /// last seen more than Options::anonymous_keep_s before `time_s` (or after it: on the
  /// clock of an earlier run) are dropped. One transaction.
  /// @throws EgomapError if the write fails.
  std::string Record(const std::string& target, const Eigen::Vector3d& p_Torso, double time_s,
                     const ColourHistogram& histogram);
  /// Removes `target`'s entry (a forgotten object); false if there is none.
  /// @throws EgomapError if the write fails.
  bool Remove(const std::string& target);
  /// Marks `target` absent: a look where it was found something else.
  /// @throws EgomapError if it is not in the map or the write fails.
  void MarkAbsent(const std::string& target, double time_s);

  std::optional<EgomapEntry> Find(const std::string& target) const;
  /// Entries whose bin is (azimuth_bin, elevation_bin).
  std::vector<EgomapEntry> InBin(int azimuth_bin, int elevation_bin) const;
  std::vector<EgomapEntry> entries() const;

  /// Bin indices of a direction: floor(angle / bin_rad).
  std::pair<int, int> BinOf(const GazeDirection& direction) const;
  const Options& options() const { return options_; }
  const std::string& path() const { return path_; }

 private:
  std::vector<EgomapEntry> Query(const std::string& where, const std::vector<std::string>& text,
                                 const std::vector<int>& numbers) const;
  void Execute(const std::string& sql) const;
  /// Drops the anonymous entries but `keep` outside anonymous_keep_s of `time_s`.
  void DropStale(double time_s, const std::string& keep);
  void Upsert(const std::string& id, const GazeDirection& direction, double distance_m, int az_bin, int el_bin,
              double time_s, const ColourHistogram& histogram);
  bool HasColumn(const std::string& column) const;
  [[noreturn]] void Fail(const std::string& what) const;

  std::string path_;
  Options options_;
  sqlite3* db_ = nullptr;
  mutable std::recursive_mutex mutex_;  // recursive: Record() looks in its bins
};

}  // namespace gazed::tracking
