// gazeview as a user meets it: a real gazed on the simulated robot, gazeview in front of
// it, and the page in Debian's chromium, headless, driven over the DevTools protocol by
// tests/clients/browser/viewer_test.py (frames, a click that looks, errors, screenshots) and
// outage_test.py (gazed killed and gazeview restarted under an open page).
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "tests/integration/gazed_fixture.h"

namespace gazed::testing {
namespace {

// Waits until the viewer printed its address; "" if it exited or said nothing in 20 s.
std::string ViewerUrl(Subprocess& viewer) {
  const std::optional<std::string> rest = viewer.WaitForLine("open http://", std::chrono::seconds(20));
  return rest ? "http://" + *rest : "";
}

TEST(GazeviewBrowserTest, ThePageShowsTheEyesLooksWhereClickedPokesAndShowsErrors) {
  GazedProcess gazed({"--set", "camera.source=sim", "--set", "egomap.path=:memory:", "--set", "pokes.path=:memory:"});
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  const std::string listen = "127.0.0.1:" + std::to_string(FreePort());
  Subprocess viewer({GAZEVIEW_BINARY, "--address", gazed.address(), "--domain", std::to_string(gazed.domain()),
                     "--listen", listen});
  const std::string url = ViewerUrl(viewer);
  ASSERT_EQ(url, "http://" + listen + "/") << viewer.Stdout() << viewer.Stderr();

  Subprocess page({GAZED_PYTHON3, GAZED_VIEWER_TEST, "--url", url, "--out", GAZED_VIEWER_SHOTS});
  const std::optional<int> exit_code = page.Wait(std::chrono::minutes(3));
  const std::string out = page.Stdout();
  std::printf("%s", out.c_str());
  EXPECT_EQ(exit_code, 0) << out << page.Stderr() << "\ngazeview: " << viewer.Stderr();
  EXPECT_NE(out.find("ok: the left eye advances"), std::string::npos) << out;
  EXPECT_NE(out.find("ok: the click turned the gaze left"), std::string::npos) << out;
  EXPECT_NE(out.find("ok: the poke's progress ends DONE"), std::string::npos) << out;
  EXPECT_NE(out.find("ok: the page shows gazed's refusal: NOT_FOUND (NEVER_NAMED, field word)"), std::string::npos) << out;

  viewer.Signal(SIGTERM);
  EXPECT_EQ(viewer.Wait(std::chrono::seconds(10)), 0) << viewer.Stderr();
}

TEST(GazeviewBrowserTest, AnOpenPageOutlivesGazedKilledAndGazeviewRestarted) {
  const std::vector<std::string> sim = {"--set", "camera.source=sim", "--set", "egomap.path=:memory:", "--set",
                                        "pokes.path=:memory:"};
  auto gazed = std::make_unique<GazedProcess>(sim);
  ASSERT_TRUE(gazed->serving()) << gazed->process().Stderr();
  const std::string address = gazed->address(), listen = "127.0.0.1:" + std::to_string(FreePort());
  const int domain = gazed->domain();
  const std::vector<std::string> viewer_argv = {GAZEVIEW_BINARY, "--address", address, "--domain",
                                                std::to_string(domain), "--listen", listen};
  auto viewer = std::make_unique<Subprocess>(viewer_argv);
  const std::string url = ViewerUrl(*viewer);
  ASSERT_EQ(url, "http://" + listen + "/") << viewer->Stdout() << viewer->Stderr();

  Subprocess page({GAZED_PYTHON3, GAZED_OUTAGE_TEST, "--url", url});
  const auto step = [&](const std::string& what) {
    const bool reached = page.WaitForLine("step: " + what, std::chrono::seconds(90)).has_value();
    EXPECT_TRUE(reached) << "the page script did not reach '" << what << "': " << page.Stdout() << page.Stderr();
    return reached;
  };
  if (step("gazed may go")) {
    gazed->process().Signal(SIGKILL);
    gazed->process().Wait(std::chrono::seconds(10));
  }
  if (step("gazed may return")) {
    gazed = std::make_unique<GazedProcess>(address, domain, sim);
    ASSERT_TRUE(gazed->serving()) << gazed->process().Stderr();
  }
  if (step("gazeview may go")) {
    viewer->Signal(SIGTERM);
    EXPECT_EQ(viewer->Wait(std::chrono::seconds(10)), 0) << viewer->Stderr();
  }
  if (step("gazeview may return")) {
    viewer = std::make_unique<Subprocess>(viewer_argv);
    EXPECT_EQ(ViewerUrl(*viewer), url) << viewer->Stdout() << viewer->Stderr();
  }
  const std::optional<int> exit_code = page.Wait(std::chrono::minutes(2));
  const std::string out = page.Stdout();
  std::printf("%s", out.c_str());
  EXPECT_EQ(exit_code, 0) << out << page.Stderr() << "\ngazeview: " << viewer->Stderr();
  EXPECT_NE(out.find("ok: gazed restarted, the page carries on by itself"), std::string::npos) << out;
  EXPECT_NE(out.find("ok: gazeview restarted, the page reconnected by itself"), std::string::npos) << out;
  viewer->Signal(SIGTERM);
  EXPECT_EQ(viewer->Wait(std::chrono::seconds(10)), 0) << viewer->Stderr();
}

TEST(GazeviewBrowserTest, ATakenPortIsOneLineAndExitCodeOne) {
  const std::string listen = "127.0.0.1:" + std::to_string(FreePort());
  Subprocess first({GAZEVIEW_BINARY, "--listen", listen, "--domain", std::to_string(PrivateDomain())});
  ASSERT_FALSE(ViewerUrl(first).empty()) << first.Stderr();
  Subprocess second({GAZEVIEW_BINARY, "--listen", listen, "--domain", std::to_string(PrivateDomain())});
  EXPECT_EQ(second.Wait(std::chrono::seconds(10)), 1);
  EXPECT_NE(second.Stderr().find("cannot serve the page at " + listen), std::string::npos) << second.Stderr();
  Subprocess bad_flag({GAZEVIEW_BINARY, "--listen", "8080"});
  EXPECT_EQ(bad_flag.Wait(std::chrono::seconds(10)), 2) << bad_flag.Stderr();
}

}  // namespace
}  // namespace gazed::testing
