// The orientation catalogs the service's pokes teach: learned from a finished poke's mask
// and contact frame, kept in a real SQLite poke store across a restart, corrupt ones replaced.
#include "service/behaviour/catalog_learning.h"

#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace gazed {
namespace {

class CatalogLearningTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() / ("catalog_learning_" + std::to_string(::getpid()) + ".sqlite")).string();
  }
  void TearDown() override {
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path_ + suffix);
  }
  // A finished poke whose mask is a bright square on a darker table.
  static PokeRecord Poked() {
    PokeRecord r;
    r.number = 1;
    r.stage = PokeStage::kDone;
    r.contact_rgb = cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 80, 70));
    r.mask = cv::Mat::zeros(240, 320, CV_8UC1);
    const cv::Rect box(140, 100, 40, 36);
    r.contact_rgb(box).setTo(cv::Scalar(220, 60, 40));
    r.mask(box).setTo(255);
    return r;
  }
  std::string path_;
};

TEST_F(CatalogLearningTest, APokesBoundaryTeachesTheCatalogAndItIsKeptAcrossARestart) {
  int64_t learned = 0;
  {
    PokeStore store(path_);
    CatalogLearning catalog(store);
    EXPECT_EQ(catalog.samples(), 0);
    PokeRecord refused = Poked();
    refused.mask.release();  // a refused poke has no mask: nothing to learn
    catalog.Learn(refused);
    EXPECT_EQ(catalog.samples(), 0);
    catalog.Learn(Poked());
    learned = catalog.samples();
    EXPECT_GT(learned, 300) << "about 150 outline points, three windows each";
    EXPECT_NE(catalog.Summary().find(std::to_string(learned) + " boundary samples"), std::string::npos) << catalog.Summary();
  }
  PokeStore reopened(path_);
  EXPECT_EQ(CatalogLearning(reopened).samples(), learned);
  // The steerable filter's reading of the contact frame is kept beside it: the square's
  // edges, and nothing of the flat table.
  const int64_t steered = CatalogLearning(reopened).steered().samples();
  EXPECT_GT(steered, 100);
  EXPECT_LT(steered, 2000);
}

TEST_F(CatalogLearningTest, ACorruptCatalogIsReplacedNotFatal) {
  {
    PokeStore store(path_);
    store.SaveLearned(CatalogLearning::kName, "not a catalog at all");
    store.SaveLearned(CatalogLearning::kSteeredName, "nor this");
  }
  PokeStore store(path_);
  CatalogLearning catalog(store);
  EXPECT_EQ(catalog.samples(), 0);
  EXPECT_EQ(catalog.steered().samples(), 0);
  catalog.Learn(Poked());
  EXPECT_GT(CatalogLearning(store).samples(), 0) << "the bad one was replaced";
  EXPECT_GT(CatalogLearning(store).steered().samples(), 0) << "the bad one was replaced";
  EXPECT_FALSE(store.LoadLearned("nothing by this name").has_value());
}

}  // namespace
}  // namespace gazed
