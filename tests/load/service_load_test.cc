// gazed under the load issue 15 promises to bear: 100 gRPC clients at once (status, find,
// the event stream) and 10 DDS frame subscribers while the robot pokes, started as a user
// would start it. The figures are printed; what is asserted does not depend on how fast
// the machine is: every call answered within its deadline with a code the API documents,
// every stream and subscriber fed, and the perception loop keeping up with the camera
// (its gaze states against the frames a subscriber got, over the same window).
#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/integration/gazed_fixture.h"
#include "tests/load/service_load.h"

namespace gazed::testing {
namespace {

TEST(ServiceLoadTest, AHundredClientsAndTenFrameSubscribersWhileItPokes) {
  GazedProcess gazed({"--set", "camera.source=sim", "--set", "egomap.path=:memory:", "--set", "pokes.path=:memory:"});
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  ServiceLoadOptions options;
  options.address = gazed.address();
  options.domain = gazed.domain();
  options.seconds = 30;
  const ServiceLoadFigures f = ServiceLoad(options);
  const std::string report = ServiceLoadReport(options, f);
  std::printf("%s", report.c_str());

  ASSERT_EQ(f.status_outcomes.size(), 1u) << report;
  EXPECT_EQ(f.status_outcomes.begin()->first, "OK") << report;
  // A find gives way to a poke or to a newer find for the one head (ABORTED); it never misses its deadline.
  for (const auto& [code, n] : f.find_outcomes) EXPECT_TRUE(code == "OK" || code == "ABORTED") << report;
  EXPECT_GT(f.find_ms.size(), 0u) << report;
  // Each poke is taken and ends: done, or failed for what it struck (the car moves when struck).
  EXPECT_FALSE(f.poke_outcomes.empty()) << report;
  for (const auto& [outcome, n] : f.poke_outcomes) EXPECT_TRUE(outcome.rfind("refused", 0) != 0) << report;
  for (const long events : f.events) EXPECT_GT(events, 0) << report;
  const long best = *std::max_element(f.frames.begin(), f.frames.end());
  for (const long frames : f.frames) EXPECT_GE(frames, 0.8 * static_cast<double>(best)) << report;
  EXPECT_GE(static_cast<double>(f.gaze_states), 0.9 * static_cast<double>(best)) << report;
  EXPECT_EQ(gazed.process().Wait(std::chrono::milliseconds(0)), std::nullopt) << "gazed died: " << gazed.process().Stderr();
}

}  // namespace
}  // namespace gazed::testing
