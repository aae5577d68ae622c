// The egomap's bins, its SQLite file, and what it does with bad files and killed processes.
#include "common/units.h"
#include "tracking/egomap.h"

#include <sys/wait.h>
#include <unistd.h>

#include <sqlite3.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace gazed::tracking {
namespace {

class EgomapTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("egomap_test_" + std::to_string(getpid()) + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::string Path(const std::string& name) const { return (directory_ / name).string(); }

  static ColourHistogram Blue() { return Plain(cv::Scalar(30, 90, 220)); }
  static ColourHistogram Red() { return Plain(cv::Scalar(220, 40, 30)); }
  static ColourHistogram Plain(const cv::Scalar& rgb) {
    return ColourHistogram::Of(cv::Mat(20, 20, CV_8UC3, rgb), cv::Rect(0, 0, 20, 20));
  }
  static double UnixNow() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  }

  std::filesystem::path directory_;
};

TEST_F(EgomapTest, RecordsBinsAndReadsBackAfterReopening) {
  const Eigen::Vector3d origin = Egomap::Options().origin_Torso;
  const Eigen::Vector3d p = origin + Eigen::Vector3d(0.5, 0.2, -0.45);
  {
    Egomap map(Path("map.db"));
    map.Record("target-1", p, 12.5, Blue());
    map.Record("target-2", origin + Eigen::Vector3d(0.5, -0.3, -0.4), 13, Blue());
  }
  Egomap map(Path("map.db"));
  const std::optional<EgomapEntry> entry = map.Find("target-1");
  ASSERT_TRUE(entry.has_value());
  EXPECT_LT((entry->Point(origin) - p).norm(), 1e-12);
  EXPECT_EQ(entry->seen_s, 12.5);
  EXPECT_TRUE(entry->present);
  EXPECT_NEAR(entry->histogram.Similarity(Blue()), 1.0, 1e-6);
  const auto [az, el] = map.BinOf(entry->direction);
  EXPECT_EQ(az, static_cast<int>(std::floor(std::atan2(0.2, 0.5) / (Rad(5)))));
  ASSERT_EQ(map.InBin(az, el).size(), 1u);
  EXPECT_EQ(map.InBin(az, el)[0].target, "target-1");
  EXPECT_EQ(map.entries().size(), 2u);
  EXPECT_FALSE(map.Find("target-9").has_value());
}

TEST_F(EgomapTest, ARemovedTargetIsMarkedAbsentAndComesBackWhenSeen) {
  Egomap map(":memory:");
  map.Record("target-1", {0.6, 0, 1}, 1, Blue());
  map.MarkAbsent("target-1", 2);
  EXPECT_FALSE(map.Find("target-1")->present);
  EXPECT_EQ(map.Find("target-1")->seen_s, 2);
  map.Record("target-1", {0.6, 0.1, 1}, 3, Blue());
  EXPECT_TRUE(map.Find("target-1")->present);
  try {
    map.MarkAbsent("target-7", 4);
    FAIL() << "no exception";
  } catch (const EgomapError& error) {
    EXPECT_EQ(std::string(error.what()), "egomap ':memory:': no target 'target-7' to mark absent");
  }
}

TEST_F(EgomapTest, ANewTargetLookingLikeAnEntryBesideItIsThatEntrySeenAgain) {
  Egomap map(":memory:");
  const Eigen::Vector3d origin = Egomap::Options().origin_Torso;
  EXPECT_EQ(map.Record("target-1", origin + Eigen::Vector3d(0.6, 0.1, -0.3), 1, Blue()), "target-1");
  // 2 deg along, perhaps across a bin edge: the same blue thing.
  EXPECT_EQ(map.Record("target-2", origin + Eigen::Vector3d(0.6, 0.12, -0.3), 2, Blue()), "target-1");
  EXPECT_EQ(map.Record("target-3", origin + Eigen::Vector3d(0.6, 0.1, -0.3), 3, Red()), "target-3") << "other colours";
  EXPECT_EQ(map.Record("target-4", origin + Eigen::Vector3d(0.6, -0.3, -0.3), 4, Blue()), "target-4") << "elsewhere";
  EXPECT_EQ(map.Record("target-3", origin + Eigen::Vector3d(0.6, 0.1, -0.3), 5, Blue()), "target-3")
      << "a target the map knows keeps its id";
  EXPECT_EQ(map.entries().size(), 3u);
  EXPECT_EQ(map.Find("target-1")->seen_s, 2);
}

// Recognition names what the gaze saw before as anonymous fixations: the named entry takes
// their place, and from then on an anonymous fixation of it is filed under its name.
TEST_F(EgomapTest, ARecognisedObjectTakesThePlaceOfItsAnonymousSightings) {
  Egomap map(":memory:");
  const Eigen::Vector3d origin = Egomap::Options().origin_Torso;
  const Eigen::Vector3d at = origin + Eigen::Vector3d(0.6, 0.1, -0.3);
  map.Record("target-1", at, 1, Blue());
  map.Record("target-2", at, 2, Red());                                     // beside it, other colours
  map.Record("target-3", origin + Eigen::Vector3d(0.6, -0.3, -0.3), 3, Blue());  // elsewhere
  EXPECT_EQ(map.Record("objects/0", origin + Eigen::Vector3d(0.6, 0.11, -0.3), 4, Blue()), "objects/0");
  EXPECT_FALSE(map.Find("target-1")) << "it was the object";
  EXPECT_TRUE(map.Find("target-2")) << "other colours: something else";
  EXPECT_TRUE(map.Find("target-3")) << "another place";
  EXPECT_EQ(map.Record("target-4", at, 5, Blue()), "objects/0") << "a fixation recognition missed";
  EXPECT_EQ(map.Record("objects/1", at, 6, Blue()), "objects/1") << "a named one is never filed under another's name";
  EXPECT_TRUE(map.Find("objects/0")) << "nor does it take a named one's place";
  EXPECT_TRUE(Egomap::IsAnonymous("target-12"));
  EXPECT_FALSE(Egomap::IsAnonymous("person"));
  EXPECT_TRUE(map.Remove("objects/1"));
  EXPECT_FALSE(map.Remove("objects/1"));
  EXPECT_EQ(map.entries().size(), 3u);
}

// Looking around for minutes, the map holds the things it knows and only the anonymous
// fixations recent enough to be asked for again.
TEST_F(EgomapTest, AnonymousFixationsAreKeptOnlyWhileRecentNamedOnesForGood) {
  Egomap::Options options;
  options.anonymous_keep_s = 25;
  Egomap map(":memory:", options);
  const Eigen::Vector3d origin = options.origin_Torso;
  map.Record("objects/0", origin + Eigen::Vector3d(0.6, 0.1, -0.3), 1, Blue());
  map.Record("person", origin + Eigen::Vector3d(1.3, 0, 0.1), 2, Red());
  for (int i = 1; i <= 20; ++i) {  // a fixation every 10 s, each somewhere new
    const double azimuth = Rad(-80 + 8.0 * i);
    map.Record("target-" + std::to_string(i), origin + Eigen::Vector3d(0.6 * std::cos(azimuth), 0.6 * std::sin(azimuth), -0.3),
               10.0 * i, Red());
  }
  std::vector<std::string> ids;
  for (const EgomapEntry& e : map.entries()) ids.push_back(e.target);
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<std::string>{"objects/0", "person", "target-18", "target-19", "target-20"}));
  map.Record("target-21", origin + Eigen::Vector3d(0.6, -0.4, -0.3), 5, Red());  // a new run's clock, from 0
  EXPECT_FALSE(map.Find("target-20")) << "seen at 200 s of an earlier run's clock";
  EXPECT_TRUE(map.Find("objects/0"));
  options.anonymous_keep_s = 0;
  EXPECT_THROW(Egomap(":memory:", options), std::invalid_argument);
}

TEST_F(EgomapTest, SightingsKeepTheWallClockBesideTheRobotClock) {
  Egomap map(":memory:");
  const double before = UnixNow();
  map.Record("target-1", {0.6, 0, 1}, 1.5, Blue());
  const double recorded = map.Find("target-1")->seen_unix_s;
  EXPECT_GE(recorded, before);
  EXPECT_LE(recorded, UnixNow());
  map.MarkAbsent("target-1", 0.2);  // a reset robot clock starts again near 0
  EXPECT_EQ(map.Find("target-1")->seen_s, 0.2);
  EXPECT_GE(map.Find("target-1")->seen_unix_s, recorded);
}

TEST_F(EgomapTest, AMapWrittenBeforeTheWallClockWasKeptOpensAndGainsIt) {
  const std::string path = Path("old.db");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "CREATE TABLE egomap (target TEXT PRIMARY KEY, azimuth REAL NOT NULL, elevation REAL NOT NULL,"
                         " distance REAL NOT NULL, azimuth_bin INTEGER NOT NULL, elevation_bin INTEGER NOT NULL,"
                         " seen_s REAL NOT NULL, present INTEGER NOT NULL, histogram BLOB NOT NULL);"
                         " INSERT INTO egomap VALUES ('target-1', 0, -0.5, 0.7, 0, -6, 4, 1, zeroblob(512));",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  Egomap map(path);
  ASSERT_TRUE(map.Find("target-1").has_value());
  EXPECT_EQ(map.Find("target-1")->seen_unix_s, 0) << "unknown for old sightings";
  map.Record("target-2", {0.6, 0.3, 1}, 5, Blue());
  EXPECT_GT(map.Find("target-2")->seen_unix_s, 0);
}

TEST_F(EgomapTest, ACorruptFileIsRefusedWithAClearError) {
  std::ofstream(Path("corrupt.db")) << std::string(4096, 'x');
  try {
    Egomap map(Path("corrupt.db"));
    FAIL() << "no exception";
  } catch (const EgomapError& error) {
    EXPECT_NE(std::string(error.what()).find("is not an egomap database or is corrupt"), std::string::npos)
        << error.what();
  }
}

TEST_F(EgomapTest, AnUnwritablePlaceIsRefusedWithAClearError) {
  try {
    Egomap map(Path("no/such/directory/map.db"));
    FAIL() << "no exception";
  } catch (const EgomapError& error) {
    EXPECT_NE(std::string(error.what()).find("cannot open the egomap"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("writable"), std::string::npos) << error.what();
  }
}

TEST_F(EgomapTest, AKilledProcessLosesNoCommittedSighting) {
  const std::string path = Path("killed.db");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    Egomap map(path);
    for (int i = 0; i < 50; ++i) {  // 6 deg apart: each its own entry
      const double azimuth = Rad(-147 + 6 * i);
      map.Record("target-" + std::to_string(i), {0.6 * std::cos(azimuth), 0.6 * std::sin(azimuth), 1}, 0.1 * i, Blue());
    }
    raise(SIGKILL);  // no destructor, no close
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  Egomap map(path);
  EXPECT_EQ(map.entries().size(), 50u);
}


TEST(EgomapOptionsTest, NameEachFieldOutOfRange) {
  Egomap::Options options;
  EXPECT_TRUE(options.IsValid(nullptr));
  options.bin_rad = 0;
  options.origin_Torso.z() = std::numeric_limits<double>::infinity();
  options.same_similarity = -0.1;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "bin_rad 0 is not in (0, pi]; origin_Torso (0, 0, inf) is not finite; "
                   "same_similarity -0.1 is not in [0, 1]");
  EXPECT_THROW(Egomap(":memory:", options), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::tracking
