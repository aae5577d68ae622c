#include "clients/gazeview/web_server.h"

#include <civetweb.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <set>
#include <stdexcept>
#include <vector>

namespace gazeview {
namespace {

constexpr size_t kMaxRequestBytes = 1 << 20;  // gaze.v1's requests are a few hundred bytes

thread_local std::string t_start_error;  // what civetweb said while mg_start ran on this thread

int LogMessage(const struct mg_connection*, const char* message) {
  t_start_error = message;
  return 1;  // handled: civetweb writes nothing to stderr itself
}

void SendJson(struct mg_connection* connection, int status, const std::string& json) {
  mg_response_header_start(connection, status);
  mg_response_header_add(connection, "Content-Type", "application/json", -1);
  mg_response_header_add(connection, "Cache-Control", "no-store", -1);
  mg_response_header_add(connection, "Content-Length", std::to_string(json.size()).c_str(), -1);
  mg_response_header_send(connection);
  mg_write(connection, json.data(), json.size());
}

std::string Host(const std::string& listen) { return listen.substr(0, listen.rfind(':')); }

}  // namespace

WebServer::WebServer(const WebServerOptions& options, LiveClients* live, CallHandler call)
    : live_(live), call_(std::move(call)) {
  mg_init_library(MG_FEATURES_WEBSOCKET);
  struct mg_callbacks callbacks;
  std::memset(&callbacks, 0, sizeof(callbacks));
  callbacks.log_message = LogMessage;
  // Each open page holds a worker thread for its WebSocket; calls take one while they run.
  // TCP_NODELAY: with Nagle's algorithm a frame's last segment waits for the page's delayed
  // TCP acknowledgement, and the page, waiting for the frame, halved its frame rate.
  const char* config[] = {"listening_ports", options.listen.c_str(), "document_root", options.page_dir.c_str(),
                          "num_threads", "32", "enable_directory_listing", "no", "websocket_timeout_ms", "3600000", "tcp_nodelay", "1",
                          nullptr};
  t_start_error.clear();
  context_ = mg_start(&callbacks, this, config);
  if (context_ == nullptr) {
    throw std::runtime_error("cannot serve the page at " + options.listen + ": " +
                             (t_start_error.empty() ? "civetweb did not start" : t_start_error) +
                             " (is another gazeview there? --listen HOST:PORT picks another)");
  }
  mg_set_request_handler(context_, "/api/call/", OnCall, this);
  mg_set_websocket_handler(context_, "/live", OnLiveConnect, OnLiveReady, OnLiveData, OnLiveClose, this);
  struct mg_server_port ports[4];
  const int bound = mg_get_server_ports(context_, 4, ports);
  const int port = bound > 0 ? ports[0].port : std::stoi(options.listen.substr(options.listen.rfind(':') + 1));
  url_ = "http://" + Host(options.listen) + ":" + std::to_string(port) + "/";
}

WebServer::~WebServer() { mg_stop(context_); }

int WebServer::OnCall(struct mg_connection* connection, void* self) {
  auto* server = static_cast<WebServer*>(self);
  const struct mg_request_info* request = mg_get_request_info(connection);
  const std::string method = std::string(request->local_uri).substr(std::strlen("/api/call/"));
  if (std::strcmp(request->request_method, "POST") != 0) {
    SendJson(connection, 405, R"({"ok":false,"error":{"code":"INVALID_ARGUMENT","message":"POST a JSON request to /api/call/<Method>"}})");
    return 405;
  }
  std::string body;
  char buffer[4096];
  for (int got; (got = mg_read(connection, buffer, sizeof(buffer))) > 0;) {
    body.append(buffer, static_cast<size_t>(got));
    if (body.size() > kMaxRequestBytes) {
      SendJson(connection, 413, R"({"ok":false,"error":{"code":"INVALID_ARGUMENT","message":"a request is at most 1 MiB of JSON"}})");
      return 413;
    }
  }
  const HttpReply reply = server->call_(method, body.empty() ? "{}" : body);
  SendJson(connection, reply.status, reply.json);
  return reply.status;
}

int WebServer::OnLiveConnect(const struct mg_connection*, void*) { return 0; }  // 0: accept

void WebServer::OnLiveReady(struct mg_connection* connection, void* self) {
  auto* server = static_cast<WebServer*>(self);
  const int id = server->live_->Add([connection](bool binary, const std::string& data) {
    const int opcode = binary ? MG_WEBSOCKET_OPCODE_BINARY : MG_WEBSOCKET_OPCODE_TEXT;
    return mg_websocket_write(connection, opcode, data.data(), data.size()) > 0;
  });
  mg_set_user_connection_data(connection, reinterpret_cast<void*>(static_cast<intptr_t>(id)));
}

// What a page says: which frame channels it wants ({"channels": ["left_eye", ...]}), how
// many frames of a channel it takes in flight ({"frames_in_flight": 2}), how wide it draws
// camera frames ({"frame_width": 300}), and that it has taken one ({"ack": "left_eye"}).
int WebServer::OnLiveData(struct mg_connection* connection, int bits, char* data, size_t length, void* self) {
  if ((bits & 0xf) != MG_WEBSOCKET_OPCODE_TEXT) return 1;  // 1: keep it open
  const auto id = static_cast<int>(reinterpret_cast<intptr_t>(mg_get_user_connection_data(connection)));
  LiveClients* live = static_cast<WebServer*>(self)->live_;
  const nlohmann::json message = nlohmann::json::parse(data, data + length, nullptr, false);
  if (!message.is_object()) return 1;
  if (const auto ack = message.find("ack"); ack != message.end() && ack->is_string()) live->Acknowledge(id, ack->get<std::string>());
  if (const auto window = message.find("frames_in_flight"); window != message.end() && window->is_number_integer())
    live->SetFramesInFlight(id, static_cast<int>(std::clamp<int64_t>(window->get<int64_t>(), 0, 64)));
  if (const auto width = message.find("frame_width"); width != message.end() && width->is_number_integer())
    live->SetFrameWidth(id, static_cast<int>(std::clamp<int64_t>(width->get<int64_t>(), 0, 8192)));
  if (const auto wanted = message.find("channels"); wanted != message.end() && wanted->is_array()) {
    std::set<std::string> channels;
    for (const auto& channel : *wanted) {
      if (channel.is_string()) channels.insert(channel.get<std::string>());
    }
    live->SetChannels(id, std::move(channels));
  }
  return 1;
}

void WebServer::OnLiveClose(const struct mg_connection* connection, void* self) {
  const auto id = static_cast<int>(reinterpret_cast<intptr_t>(mg_get_user_connection_data(connection)));
  static_cast<WebServer*>(self)->live_->Remove(id);
}

}  // namespace gazeview
