#include "clients/natural_order.h"

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace gazectl {
namespace {

TEST(NaturalOrderTest, NumbersInNamesSortAsNumbers) {
  std::vector<std::string> ids = {"target-100", "target-10", "target-2", "ball", "target-1", "target-02b",
                                  "target-9", "target-"};
  std::sort(ids.begin(), ids.end(), [](const auto& a, const auto& b) { return NaturalLess(a, b); });
  EXPECT_EQ(ids, (std::vector<std::string>{"ball", "target-", "target-1", "target-2", "target-02b", "target-9",
                                           "target-10", "target-100"}));
}

TEST(NaturalOrderTest, IsAStrictOrder) {
  EXPECT_FALSE(NaturalLess("target-7", "target-7"));
  EXPECT_TRUE(NaturalLess("a7", "a07") != NaturalLess("a07", "a7"));
  EXPECT_TRUE(NaturalLess("a", "ab"));
  EXPECT_FALSE(NaturalLess("ab", "a"));
}

}  // namespace
}  // namespace gazectl
