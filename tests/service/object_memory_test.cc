// The service's object memory on a real SQLite poke store: pokes enrolled as views of
// objects, the ids kept across a restart, a forgotten id never given again, and what is
// known handed on rebuilt through the catalog as it now is.
#include "service/behaviour/object_memory.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "service/stages/recognition_stage.h"
#include "tests/recognition/synthetic_views.h"

namespace gazed {
namespace {

namespace synthetic = recognition::testing;

class ObjectMemoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() / ("object_memory_" + std::to_string(::getpid()) + ".sqlite")).string();
  }
  void TearDown() override {
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path_ + suffix);
  }
  // A finished poke of `sides`, stored as the poke behaviour stores one, then learned from
  // as the service does: the catalog first, then the object memory.
  std::optional<int> Poke(PokeStore& store, CatalogLearning& catalog, ObjectMemory& memory,
                          const std::vector<std::pair<double, cv::Scalar>>& sides, double angle_deg) {
    const synthetic::ColourView view = synthetic::PokedView(sides, {150.0f + static_cast<float>(angle_deg) / 10, 120}, angle_deg, 1.0,
                                                             static_cast<unsigned>(angle_deg));
    PokeRecord r;
    r.number = store.NextNumber();
    r.stage = PokeStage::kDone;
    r.contact_rgb = view.rgb;
    r.before_rgb = view.rgb;
    r.mask = view.mask;
    store.Save(r);
    catalog.Learn(r);
    return memory.Enrol(r);
  }
  std::string path_;
  std::shared_ptr<const recognition::KnownObjects> known_;
  ObjectMemory::OnKnown on_known_ = [this](auto known) { known_ = std::move(known); };
};

TEST_F(ObjectMemoryTest, PokesBecomeViewsOfObjectsWhoseIdsSurviveARestart) {
  {
    PokeStore store(path_);
    CatalogLearning catalog(store);
    ObjectMemory memory(store, catalog, on_known_);
    ASSERT_NE(known_, nullptr) << "handed on at once, knowing nothing";
    EXPECT_EQ(known_->enrolment().objects(), 0);
    std::vector<std::optional<int>> ids;
    for (int k = 0; k < 4; ++k) ids.push_back(Poke(store, catalog, memory, k % 2 ? synthetic::kTile : synthetic::kCube, 20.0 * k));
    EXPECT_EQ(ids, (std::vector<std::optional<int>>{0, 1, 0, 1}));
    PokeRecord refused;
    refused.number = store.NextNumber();
    EXPECT_EQ(memory.Enrol(refused), std::nullopt) << "no mask, nothing to enrol";
    EXPECT_EQ(known_->enrolment().objects(), 2);
    EXPECT_NE(memory.Summary().find("2 objects from 4 poked views; pair hash "), std::string::npos) << memory.Summary();
  }
  known_.reset();
  PokeStore store(path_);
  CatalogLearning catalog(store);
  ObjectMemory memory(store, catalog, on_known_);
  const std::vector<PokeStore::StoredObject> objects = memory.Objects();
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].views, (std::vector<uint64_t>{1, 3}));
  EXPECT_EQ(objects[1].views, (std::vector<uint64_t>{2, 4}));
  EXPECT_EQ(memory.Views(objects[0]).size(), 2u) << "the views' images are the pokes'";
  // What is known after the restart finds the cube in a scene it has not seen.
  cv::Mat scene = synthetic::Mondrian(11);
  synthetic::DrawNested(scene, nullptr, synthetic::kCube, {215, 95}, 40, 1.2);
  scene = synthetic::Noisy(scene, 5);
  ASSERT_NE(known_, nullptr);
  const std::optional<recognition::Detection> seen = recognition::KnownObjects::At(known_->Recognise(scene), {215, 95});
  ASSERT_TRUE(seen.has_value());
  EXPECT_EQ(seen->object, 0);
}

TEST_F(ObjectMemoryTest, AForgottenObjectIsNotRecognisedAndItsIdIsNotGivenAgain) {
  PokeStore store(path_);
  CatalogLearning catalog(store);
  ObjectMemory memory(store, catalog, on_known_);
  ASSERT_EQ(Poke(store, catalog, memory, synthetic::kCube, 0), 0);
  ASSERT_EQ(Poke(store, catalog, memory, synthetic::kTile, 30), 1);
  EXPECT_TRUE(memory.Forget(0));
  EXPECT_FALSE(memory.Forget(0)) << "already forgotten";
  EXPECT_FALSE(memory.Forget(9)) << "never made";
  EXPECT_FALSE(memory.Find(0).has_value());
  EXPECT_EQ(known_->size(), 1u) << "what is known is rebuilt without it";
  EXPECT_EQ(Poke(store, catalog, memory, synthetic::kCube, 50), 2) << "the cube again is a new object, not 0";
  ASSERT_EQ(memory.Objects().size(), 2u);
  EXPECT_EQ(store.Get(1).has_value(), true) << "its poke is kept";
  PokeStore reopened(path_);
  EXPECT_EQ(reopened.NextObjectId(), 3);
}

// Enrolled apart, the cube and the tile; then a clustering that takes every view for one
// object (no floor, every view a neighbour) moves the tile's view under the cube's id, which
// has more views: the tile's id is retired and never given again, and the move is stored
// with the tile's fate, which whatever still names the tile follows after a restart.
TEST_F(ObjectMemoryTest, ViewsMovedByClusteringAgainAreStoredAndAnIdLeftWithoutViewsIsRetired) {
  {
    PokeStore store(path_);
    CatalogLearning catalog(store);
    ObjectMemory memory(store, catalog, on_known_);
    ASSERT_EQ(Poke(store, catalog, memory, synthetic::kCube, 0), 0);
    ASSERT_EQ(Poke(store, catalog, memory, synthetic::kTile, 30), 1);
  }
  recognition::ViewClusterOptions everything;
  everything.neighbours = 10;
  everything.min_similarity = 0;
  std::vector<int> retired;
  std::vector<std::optional<int>> into;
  {
    PokeStore store(path_);
    CatalogLearning catalog(store);
    ObjectMemory memory(store, catalog, on_known_, [&](int id, std::optional<int> to) {
      retired.push_back(id);
      into.push_back(to);
    }, everything);
    EXPECT_EQ(Poke(store, catalog, memory, synthetic::kCube, 60), 0);
    ASSERT_EQ(memory.Objects().size(), 1u);
    std::vector<uint64_t> views = memory.Objects()[0].views;
    std::sort(views.begin(), views.end());
    EXPECT_EQ(views, (std::vector<uint64_t>{1, 2, 3}));
    EXPECT_EQ(retired, std::vector<int>{1});
    EXPECT_EQ(into, std::vector<std::optional<int>>{0}) << "its views went to objects/0";
    EXPECT_FALSE(memory.Find(1).has_value());
    EXPECT_EQ(known_->size(), 1u) << "what is known is rebuilt with the views under their new ids";
  }
  PokeStore store(path_);
  CatalogLearning catalog(store);
  retired.clear();
  into.clear();
  ObjectMemory memory(store, catalog, on_known_, [&](int id, std::optional<int> to) {
    retired.push_back(id);
    into.push_back(to);
  });
  ASSERT_EQ(memory.Objects().size(), 1u) << "the move was stored";
  EXPECT_EQ(memory.Objects()[0].views.size(), 3u);
  EXPECT_EQ(store.NextObjectId(), 2) << "the retired id is not given again";
  EXPECT_EQ(store.Fates(), (std::map<int, std::optional<int>>{{1, 0}})) << "its fate is stored with the move";
  // A process killed after the move, before the words on objects/1 followed it: they follow
  // it after the restart. Ids alive are left be; one never made is gone, into nothing.
  memory.Reconcile({0, 1, 7});
  EXPECT_EQ(retired, (std::vector<int>{1, 7}));
  EXPECT_EQ(into, (std::vector<std::optional<int>>{0, std::nullopt}));
  // objects/0 forgotten: what still names objects/1 is dropped too, not sent to a ghost.
  ASSERT_TRUE(memory.Forget(0));
  EXPECT_EQ(store.Fates(), (std::map<int, std::optional<int>>{{0, std::nullopt}, {1, 0}}));
  retired.clear();
  into.clear();
  memory.Reconcile({1});
  EXPECT_EQ(into, std::vector<std::optional<int>>{std::nullopt});
  EXPECT_THROW(ObjectMemory(store, catalog, on_known_, {}, recognition::ViewClusterOptions{0, 0.5}), std::invalid_argument);
}

TEST(ObjectIdTest, IdsAreObjectsSlashANumber) {
  EXPECT_EQ(ObjectId(3), "objects/3");
  EXPECT_EQ(ParseObjectId("objects/12"), 12);
  for (const char* bad : {"objects/", "objects/-1", "objects/1x", "pokes/1", "3", "objects/99999999999"}) {
    EXPECT_FALSE(ParseObjectId(bad).has_value()) << bad;
  }
}

}  // namespace
}  // namespace gazed
