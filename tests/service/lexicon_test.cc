// The words for things (thesis 10.2) and their SQLite file: the three-namings rule,
// mutual exclusivity as a bias, conflicts, moves, corrections, and what a restart keeps.
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "service/behaviour/lexicon.h"

namespace gazed {
namespace {

namespace fs = std::filesystem;

class LexiconTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = fs::temp_directory_path() / ("lexicon_test_" + std::to_string(getpid()) + ".sqlite");
    fs::remove(path_);
  }
  void TearDown() override {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path_.string() + suffix);
  }
  fs::path path_;
};

TEST_F(LexiconTest, AWordHeardThreeTimesForOneObjectIsFirm) {
  WordStore store(path_);
  Lexicon lexicon(store);
  EXPECT_EQ(lexicon.Name("Ball", "objects/2", NamingMode::kHear).change, "associated");
  const Naming second = lexicon.Name("  ball ", "objects/2", NamingMode::kHear);
  EXPECT_EQ(second.change, "associated");
  EXPECT_FALSE(second.entry.firm());
  EXPECT_EQ(second.entry.namings, 2);
  const Naming third = lexicon.Name("BALL", "objects/2", NamingMode::kHear);
  EXPECT_EQ(third.change, "made firm");
  EXPECT_TRUE(third.entry.firm());
  EXPECT_EQ(third.entry.word, "ball");
  EXPECT_EQ(lexicon.Name("ball", "objects/2", NamingMode::kHear).change, "confirmed");
  ASSERT_TRUE(lexicon.Find("Ball"));
  EXPECT_EQ(lexicon.Find("Ball")->holder, "objects/2");
  EXPECT_FALSE(lexicon.Find("cube"));
}

TEST_F(LexiconTest, AWordOfAnotherThingIsAConflictUnlessMovedOrCorrected) {
  WordStore store(path_);
  Lexicon lexicon(store);
  lexicon.Name("car", "objects/0", NamingMode::kHear);
  try {
    lexicon.Name("car", "objects/1", NamingMode::kHear);
    FAIL() << "a word heard for another thing is not associated with it";
  } catch (const NamingError& error) {
    EXPECT_EQ(error.code(), NamingError::Code::kConflict);
    EXPECT_EQ(error.holder(), "objects/0");
    EXPECT_NE(std::string(error.what()).find("names objects/0 (1 of 3 namings)"), std::string::npos) << error.what();
  }
  EXPECT_EQ(lexicon.Find("car")->holder, "objects/0") << "the conflict changed nothing";
  const Naming moved = lexicon.Name("car", "objects/1", NamingMode::kMove);
  EXPECT_EQ(moved.change, "moved");
  EXPECT_EQ(moved.previous_holder, "objects/0");
  EXPECT_EQ(moved.entry.namings, 1) << "a move starts the count again";
  const Naming corrected = lexicon.Name("car", "objects/3", NamingMode::kCorrect);
  EXPECT_EQ(corrected.change, "corrected");
  EXPECT_EQ(corrected.previous_holder, "objects/1");
  EXPECT_TRUE(corrected.entry.firm()) << "a correction is the user's word for it: firm at once";
  EXPECT_TRUE(lexicon.Words("objects/1").empty());
}

TEST_F(LexiconTest, ASecondWordForANamedThingNeedsMoreNamings) {
  WordStore store(path_);
  Lexicon lexicon(store);
  for (int i = 0; i < 3; ++i) lexicon.Name("cube", "objects/1", NamingMode::kHear);
  Naming synonym = lexicon.Name("block", "objects/1", NamingMode::kHear);
  EXPECT_EQ(synonym.entry.needed, Lexicon::kFirmNamings + Lexicon::kExclusivityExtra);
  for (int i = 0; i < 3; ++i) synonym = lexicon.Name("block", "objects/1", NamingMode::kHear);
  EXPECT_FALSE(synonym.entry.firm()) << "four namings of a second word are not enough";
  synonym = lexicon.Name("block", "objects/1", NamingMode::kHear);
  EXPECT_TRUE(synonym.entry.firm()) << "a bias, not a law: five namings make it firm";
  EXPECT_EQ(lexicon.Words("objects/1").size(), 2u);
  EXPECT_EQ(lexicon.Name("ball", "objects/4", NamingMode::kHear).entry.needed, Lexicon::kFirmNamings);
}

TEST_F(LexiconTest, MalformedWordsAreRefusedAndUnknownOnesCannotBeForgotten) {
  WordStore store(path_);
  Lexicon lexicon(store);
  for (const std::string& bad : std::vector<std::string>{"", "   ", "objects/2", "a;drop table words", std::string(41, 'a'), std::string("nul\0x", 5)}) {
    try {
      lexicon.Name(bad, "objects/0", NamingMode::kHear);
      FAIL() << "'" << bad << "' taken";
    } catch (const NamingError& error) {
      EXPECT_EQ(error.code(), NamingError::Code::kInvalid) << error.what();
    }
  }
  EXPECT_EQ(Lexicon::Normalise("teddy  Bear"), "teddy bear");
  EXPECT_EQ(Lexicon::Normalise("Café"), "café") << "UTF-8 letters are letters";
  try {
    lexicon.Forget("ghost");
    FAIL();
  } catch (const NamingError& error) {
    EXPECT_EQ(error.code(), NamingError::Code::kUnknownWord);
  }
  EXPECT_TRUE(lexicon.Words().empty());
}

TEST_F(LexiconTest, WordsOutliveARestartAndGoOrMoveWithTheirObject) {
  {
    WordStore store(path_);
    Lexicon lexicon(store);
    for (int i = 0; i < 3; ++i) lexicon.Name("car", "objects/0", NamingMode::kHear);
    lexicon.Name("ball", "objects/1", NamingMode::kHear);
    lexicon.Name("anna", "person", NamingMode::kHear);
    lexicon.Name("bottle", "objects/2", NamingMode::kHear);
    EXPECT_EQ(lexicon.Forget("bottle").holder, "objects/2");
  }
  WordStore store(path_);
  Lexicon lexicon(store);
  ASSERT_EQ(lexicon.Words().size(), 3u);
  EXPECT_TRUE(lexicon.Find("car")->firm());
  EXPECT_EQ(lexicon.Find("ball")->namings, 1);
  EXPECT_FALSE(lexicon.Find("bottle")) << "forgotten for good";
  lexicon.MoveHolder("objects/1", "objects/0");  // re-clustering: objects/1's views are objects/0's
  EXPECT_EQ(lexicon.Find("ball")->holder, "objects/0");
  EXPECT_EQ(lexicon.DropHolder("objects/0").size(), 2u);  // objects/0 forgotten
  WordStore again(path_);
  EXPECT_EQ(again.Load().size(), 1u) << "only anna's name is left on file";
}

TEST_F(LexiconTest, ACorruptFileIsRefusedWithAdvice) {
  std::ofstream(path_) << "this is not a database, but it is long enough to look like a header of one";
  try {
    WordStore store(path_);
    FAIL();
  } catch (const PokeStoreError& error) {
    EXPECT_NE(std::string(error.what()).find("move it aside"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace gazed
