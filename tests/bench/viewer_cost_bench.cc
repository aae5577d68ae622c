// What gazeview costs gazed: the perception loop's rate (gaze states published per second,
// one per frame the gaze stage finishes, counted over DDS), the camera's rate and gazed's
// CPU, with no viewer, then with gazeview and its page open in headless chromium, then with
// neither again, all in one run on one gazed (started here, on the simulated robot). Also
// the bridge's CPU and the page's own frame rate and latency.
//   viewer_cost_bench [--seconds S] [--width W --height H] [--nice-browser]
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "clients/tools/flags.h"
#include "gaze/v1/gaze.grpc.pb.h"
#include "gaze_msgs/msg/GazeStatePubSubTypes.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/dds_participant.h"
#include "service/dds/topics.h"
#include "tests/integration/gazed_fixture.h"

namespace {

using gazed::testing::GazedProcess;
using gazed::testing::Subprocess;

// CPU seconds (user + system) a process has used, from /proc.
double CpuSeconds(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(stat, line);
  std::istringstream fields(line.substr(line.rfind(')') + 2));
  std::string skip;
  for (int i = 0; i < 11; ++i) fields >> skip;  // fields 3..13
  double user = 0, system = 0;
  fields >> user >> system;
  return (user + system) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// The pids of every chromium process (the page's browser).
std::vector<pid_t> BrowserPids() {
  std::vector<pid_t> pids;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream comm(entry.path() / "comm");
    std::string name;
    if (std::getline(comm, name) && name.rfind("chrom", 0) == 0) pids.push_back(std::stoi(pid));
  }
  return pids;
}

// CPU seconds of every chromium process, or 0 if none runs.
double BrowserCpuSeconds() {
  double total = 0;
  for (const pid_t pid : BrowserPids()) total += CpuSeconds(pid);
  return total;
}

// Every chromium thread at nice 19. Nice is per thread on Linux, and chromium run as root
// raises some of its own processes to nice -8, so `nice -n 19 chromium` does not make it yield.
void YieldBrowser() {
  for (const pid_t pid : BrowserPids()) {
    try {
      for (const auto& task : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task")) {
        setpriority(PRIO_PROCESS, static_cast<id_t>(std::stoi(task.path().filename())), 19);
      }
    } catch (const std::filesystem::filesystem_error&) {  // the process ended meanwhile
    }
  }
}

struct Phase {
  double loop_hz = 0, camera_hz = 0, gazed_cpu = 0, viewer_cpu = -1, browser_cpu = 0;
};

// Counts gaze states and samples the camera rate for `seconds`.
Phase Measure(GazedProcess& gazed, double seconds, pid_t viewer) {
  gazed::DdsOptions options;
  options.domain = gazed.domain();
  options.name = "viewer_cost_bench";
  gazed::DdsParticipant dds(options);
  gazed::TypedReader<gaze_msgs::msg::GazeStatePubSubType> reader(dds, gazed::kGazeStateTopic, gazed::FrameReaderQos());
  gaze::v1::Gaze::Stub stub(gazed.channel());
  gaze_msgs::msg::GazeState state;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // discovery
  while (reader.Take(0, &state)) {}  // what was queued before the phase
  const double gazed_cpu0 = CpuSeconds(gazed.process().pid()), viewer_cpu0 = viewer > 0 ? CpuSeconds(viewer) : 0;
  const double browser_cpu0 = BrowserCpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  auto next_status = start;
  long states = 0, samples = 0;
  double camera_sum = 0;
  while (std::chrono::steady_clock::now() - start < std::chrono::duration<double>(seconds)) {
    if (reader.Take(0.1, &state)) ++states;
    if (std::chrono::steady_clock::now() >= next_status) {
      grpc::ClientContext context;
      context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(2));
      gaze::v1::Status status;
      if (stub.GetStatus(&context, {}, &status).ok()) camera_sum += status.frame_rate_hz(), ++samples;
      next_status += std::chrono::seconds(1);
    }
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Phase phase;
  phase.loop_hz = static_cast<double>(states) / elapsed;
  phase.camera_hz = samples > 0 ? camera_sum / static_cast<double>(samples) : 0;
  phase.gazed_cpu = (CpuSeconds(gazed.process().pid()) - gazed_cpu0) / elapsed;
  if (viewer > 0) phase.viewer_cpu = (CpuSeconds(viewer) - viewer_cpu0) / elapsed;
  phase.browser_cpu = (BrowserCpuSeconds() - browser_cpu0) / elapsed;
  return phase;
}

void Print(const char* label, const Phase& p) {
  std::printf("  %-34s loop %5.1f Hz   camera %5.1f Hz   gazed CPU %5.0f%%", label, p.loop_hz, p.camera_hz, 100 * p.gazed_cpu);
  if (p.viewer_cpu >= 0) std::printf("   gazeview CPU %4.0f%%", 100 * p.viewer_cpu);
  if (p.browser_cpu > 0.005) std::printf("   chromium CPU %4.0f%%", 100 * p.browser_cpu);
  std::printf("\n");
  std::fflush(stdout);
}

int Run(const gazed::tools::Flags& flags) {
  const double seconds = flags.Double("seconds", 15, 2, 600);
  const int width = flags.Int("width", 320, 16, 4096), height = flags.Int("height", 240, 16, 4096);
  GazedProcess gazed({"--set", "camera.source=sim", "--set", "camera.width=" + std::to_string(width), "--set",
                      "camera.height=" + std::to_string(height), "--set", "egomap.path=:memory:", "--set",
                      "pokes.path=:memory:"});
  if (!gazed.serving()) {
    std::fprintf(stderr, "viewer_cost_bench: gazed did not start: %s\n", gazed.process().Stderr().c_str());
    return 1;
  }
  std::printf("gazed on the simulated robot at %dx%d, %g s per phase\n", width, height, seconds);
  std::fflush(stdout);
  std::this_thread::sleep_for(std::chrono::seconds(3));  // past the start-up transient
  const Phase before = Measure(gazed, seconds, 0);
  Print("no viewer (baseline)", before);

  const std::string listen = "127.0.0.1:" + std::to_string(gazed::testing::FreePort());
  Subprocess viewer({GAZEVIEW_BINARY, "--address", gazed.address(), "--domain", std::to_string(gazed.domain()), "--listen",
                     listen});
  viewer.WaitForLine("open http", std::chrono::seconds(10));
  Print("gazeview, no page", Measure(gazed, seconds, viewer.pid()));
  Subprocess page({GAZED_PYTHON3, GAZED_HOLD_PAGE, "--url", "http://" + listen + "/", "--seconds", std::to_string(seconds + 4)});
  if (!page.WaitForLine("page: open", std::chrono::seconds(30))) {
    std::fprintf(stderr, "viewer_cost_bench: the page did not open: %s %s\n", page.Stdout().c_str(), page.Stderr().c_str());
    return 1;
  }
  // --nice-browser: the browser yields to gazed, as one on another machine would not compete.
  if (flags.Has("nice-browser")) YieldBrowser();
  const Phase with = Measure(gazed, seconds, viewer.pid());
  Print(flags.Has("nice-browser") ? "gazeview + page (browser at nice 19)" : "gazeview + page open, streaming", with);
  page.Wait(std::chrono::seconds(30));
  viewer.Signal(SIGTERM);
  viewer.Wait(std::chrono::seconds(10));
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const Phase after = Measure(gazed, seconds, 0);
  Print("no viewer again", after);

  const double baseline = (before.loop_hz + after.loop_hz) / 2;
  std::printf("\n  perception loop with the viewer / without: %.3f (%.1f Hz against %.1f)\n", with.loop_hz / baseline,
              with.loop_hz, baseline);
  const std::string out = page.Stdout();
  const size_t at = out.rfind("page: ");
  std::printf("  %s", at == std::string::npos ? "page: no report\n" : out.substr(at).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gazed::tools::RunTool("viewer_cost_bench", "usage: viewer_cost_bench [--seconds S] [--width W --height H] [--nice-browser]\n", argc,
                               argv, {"seconds", "width", "height"}, {"nice-browser"}, Run);
}
