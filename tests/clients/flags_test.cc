#include "clients/tools/flags.h"

#include <gtest/gtest.h>

namespace gazed::tools {
namespace {

std::string ErrorOf(const std::vector<std::string>& args, Flags::Positional positional = Flags::Positional::kError) {
  try {
    Flags(args, {"out", "count"}, {"plain"}, positional);
  } catch (const UsageError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(FlagsTest, OptionsSwitchesAndValues) {
  const Flags flags({"--out", "/tmp/x", "--plain", "--count", "12"}, {"out", "count"}, {"plain"});
  EXPECT_EQ(flags.String("out", ""), "/tmp/x");
  EXPECT_TRUE(flags.Has("plain"));
  EXPECT_EQ(flags.Int("count", 0, 1, 100), 12);
  EXPECT_EQ(flags.Int("missing", 7, 1, 100), 7);
  EXPECT_TRUE(flags.rest().empty());
  EXPECT_THROW(flags.Int("count", 0, 1, 10), UsageError);
}

TEST(FlagsTest, EverySlipIsAUsageError) {
  EXPECT_EQ(ErrorOf({"--out"}), "--out needs a value");
  EXPECT_EQ(ErrorOf({"--verbose"}), "unknown option '--verbose'");
  EXPECT_EQ(ErrorOf({"-o", "x"}), "unknown option '-o'");
  EXPECT_EQ(ErrorOf({"x"}), "unexpected argument 'x'");
  // A single trailing flag is still seen (sim-snapshot once dropped it).
  EXPECT_EQ(ErrorOf({"--plain", "--bogus"}), "unknown option '--bogus'");
}

TEST(FlagsTest, PositionalStopEndsTheOptionsAtTheFirstArgument) {
  const Flags flags({"--count", "3", "watch", "--count", "9"}, {"count"}, {}, Flags::Positional::kStop);
  EXPECT_EQ(flags.Int("count", 0, 1, 10), 3);
  EXPECT_EQ(flags.rest(), (std::vector<std::string>{"watch", "--count", "9"}));
  EXPECT_EQ(ErrorOf({"--bogus", "watch"}, Flags::Positional::kStop), "unknown option '--bogus'");
}

TEST(FlagsTest, Numbers) {
  EXPECT_EQ(ParseDouble("--timeout", "0.5", 0.001, 3600), 0.5);
  EXPECT_EQ(ParseInt("--count", "1e3", 1, 1000), 1000);
  try {
    ParseDouble("--timeout", "nan", 0.001, 3600);
    FAIL() << "nan accepted";
  } catch (const UsageError& error) {
    EXPECT_STREQ(error.what(), "--timeout: 'nan' is not a number in [0.001, 3600]");
  }
  try {
    ParseInt("--count", "2.5", 1, 1000000000);
    FAIL() << "2.5 accepted";
  } catch (const UsageError& error) {
    EXPECT_STREQ(error.what(), "--count: '2.5' is not a whole number in [1, 1000000000]");
  }
  EXPECT_THROW(ParseInt("--count", "3x", 1, 10), UsageError);
  EXPECT_THROW(ParseDouble("--timeout", "", 0, 10), UsageError);
}

}  // namespace
}  // namespace gazed::tools
