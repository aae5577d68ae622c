// gazed under load (tests/load/service_load.h): 100 gRPC clients at once and 10 DDS frame
// subscribers while the robot pokes, against a running gazed on the simulated robot.
// Reports calls/s and latency of status and find, events received, each subscriber's frame
// rate, the perception loop against the camera, and gazed's camera rate before the load
// (the baseline) and under it. ServiceLoadTest runs the same load in ctest.
//
//   service_load_bench [--address HOST:PORT] [--domain N] [--seconds S]
#include <cstdio>
#include <string>

#include "tests/load/service_load.h"

int main(int argc, char** argv) {
  gazed::testing::ServiceLoadOptions options;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--address") options.address = argv[i + 1];
    if (flag == "--domain") options.domain = std::stoi(argv[i + 1]);
    if (flag == "--seconds") options.seconds = std::stod(argv[i + 1]);
  }
  const gazed::testing::ServiceLoadFigures figures = gazed::testing::ServiceLoad(options);
  if (figures.setup.empty()) {
    std::fprintf(stderr, "service_load_bench: no gazed at %s (start it on the simulated robot)\n", options.address.c_str());
    return 1;
  }
  std::printf("%s", gazed::testing::ServiceLoadReport(options, figures).c_str());
  return 0;
}
