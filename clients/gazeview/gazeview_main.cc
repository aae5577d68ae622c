// gazeview: a live browser viewer of gazed, a bridge from its DDS topics and gRPC API to
// one web page (page/), served on loopback by default.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include <grpcpp/grpcpp.h>

#include "clients/gazeview/dds_feeds.h"
#include "clients/gazeview/grpc_bridge.h"
#include "clients/gazeview/live_clients.h"
#include "clients/gazeview/rpc_feeds.h"
#include "clients/gazeview/web_server.h"
#include "clients/tools/flags.h"
#include "service/base/net_address.h"

namespace {

constexpr const char* kUsage = R"(usage: gazeview [--address HOST:PORT] [--domain N] [--listen HOST:PORT]
                [--dds-interface IP] [--dds-peers IP,IP] [--timeout S] [--page DIR]

A live view of what gazed sees and knows, in a web browser: both eyes, the attention map,
the tracker, segmentation, recognition, flat-track's head pose, the egomap, the event
log and status; click to look, poke, name, find, pause and step the sim.

  --address HOST:PORT   gazed's gRPC address (default 127.0.0.1:50051)
  --domain N            gazed's DDS domain (default 0)
  --listen HOST:PORT    where the page is served (default 127.0.0.1:8080, loopback only;
                        0.0.0.0:8080 serves every interface)
  --dds-interface IP    as gazed's dds.interface (default 127.0.0.1; "any" for all)
  --dds-peers IP,IP     hosts to discover over unicast, as gazed's dds.peers (gazed on
                        another host)
  --timeout S           deadline of the page's calls but Find's (default 10)
  --page DIR            the page's files (default: this build's clients/gazeview/page)

Open the printed address in a browser. SIGINT or SIGTERM stops it.
)";

volatile std::sig_atomic_t g_stop = 0;
void OnStop(int) { g_stop = 1; }

int Run(const gazed::tools::Flags& flags) {
  using gazed::tools::UsageError;
  gazed::DdsOptions dds;
  dds.domain = flags.Int("domain", 0, 0, 232);
  dds.interface = flags.String("dds-interface", "127.0.0.1");
  if (dds.interface != "any" && !gazed::IsIpv4Address(dds.interface)) {
    throw UsageError("--dds-interface: '" + dds.interface + "' is not an IPv4 address (e.g. 192.168.1.20), or any");
  }
  std::string bad;
  if (!gazed::ParseIpv4List(flags.String("dds-peers", ""), &dds.peers, &bad)) {
    throw UsageError("--dds-peers: '" + bad + "' is not an IPv4 address (e.g. 192.168.1.20,192.168.1.21)");
  }
  dds.name = "gazeview";
  const std::string address = flags.String("address", "127.0.0.1:50051");
  const double timeout_s = flags.Double("timeout", 10, 0.1, 3600);
  gazeview::WebServerOptions web;
  web.listen = flags.String("listen", "127.0.0.1:8080");
  const size_t colon = web.listen.rfind(':');
  if (colon == std::string::npos || !gazed::IsIpv4Address(web.listen.substr(0, colon))) {
    throw UsageError("--listen: '" + web.listen + "' is not IPV4:PORT (e.g. 127.0.0.1:8080, or 0.0.0.0:8080 for every interface)");
  }
  gazed::tools::ParseInt("--listen's port", web.listen.substr(colon + 1), 1, 65535);
  web.page_dir = flags.String("page", GAZEVIEW_PAGE_DIR);

  const auto channel = grpc::CreateChannel(address, grpc::InsecureChannelCredentials());
  gazeview::LiveClients live;
  const gazeview::GrpcBridge bridge(channel, timeout_s);
  gazeview::WebServer server(web, &live, [&bridge](const std::string& method, const std::string& body) {
    return bridge.Call(method, body);
  });
  gazeview::DdsFeeds dds_feeds(dds, &live);
  gazeview::RpcFeeds rpc_feeds(channel, &live);
  std::signal(SIGINT, OnStop);
  std::signal(SIGTERM, OnStop);
  std::printf("gazeview: gazed at %s, DDS domain %d; open %s\n", address.c_str(), dds.domain, server.url().c_str());
  std::fflush(stdout);
  while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::printf("gazeview: stopping (%ld frames skipped for slow pages)\n", live.frames_skipped());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gazed::tools::RunTool("gazeview", kUsage, argc, argv,
                               {"address", "domain", "listen", "dds-interface", "dds-peers", "timeout", "page"}, {}, Run);
}
