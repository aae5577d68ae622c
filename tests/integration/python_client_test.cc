// The Python client's example session (clients/python/example_session.py), run as a user
// runs it, on Debian's python3 against a real gazed on the simulated robot.
#include <gtest/gtest.h>

#include "tests/integration/gazed_fixture.h"

namespace gazed::testing {
namespace {

TEST(PythonClientTest, TheExampleSessionPokesNamesAndFindsTheCar) {
  GazedProcess gazed({"--set", "camera.source=sim", "--set", "sim.mode=fast", "--set", "egomap.path=:memory:", "--set",
                      "pokes.path=:memory:"});
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  Subprocess example({"/usr/bin/env", "PYTHONPATH=" GAZED_PYTHON_PATH, GAZED_PYTHON3, GAZED_PYTHON_EXAMPLE, "--address",
                      gazed.address()});
  const std::optional<int> exit_code = example.Wait(std::chrono::minutes(5));
  const std::string out = example.Stdout();
  std::printf("%s", out.c_str());
  ASSERT_EQ(exit_code, 0) << out << example.Stderr();
  EXPECT_NE(out.find("'car' -> objects/0: made firm, firm (3 of 3 namings)"), std::string::npos) << out;
  EXPECT_NE(out.find("naming the person 'car' is refused: FAILED_PRECONDITION"), std::string::npos) << out;
  EXPECT_NE(out.find("found 'car' (objects/0)"), std::string::npos) << out;
  EXPECT_NE(out.find("find 'boat': NOT_FOUND (NEVER_NAMED, field word)"), std::string::npos) << out;
  EXPECT_NE(out.find("naming.made firm"), std::string::npos) << "resumed from the first sequence: " << out;
  EXPECT_LT(out.find("segmentation.reaching"), out.find("segmentation.done")) << "the poke's stages, then its end: " << out;
}

}  // namespace
}  // namespace gazed::testing
