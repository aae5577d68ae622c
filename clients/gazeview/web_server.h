#pragma once

#include <functional>
#include <string>

#include "clients/gazeview/live_clients.h"

struct mg_connection;
struct mg_context;

namespace gazeview {

/// What a page's POST /api/call/<Method> is answered with: an HTTP status and a JSON body.
struct HttpReply {
  int status = 200;
  std::string json;
};

struct WebServerOptions {
  std::string listen = "127.0.0.1:8080";  ///< HOST:PORT, a numeric IPv4 host
  std::string page_dir;                   ///< index.html and the files it loads
};

/// The viewer's web server (civetweb): the page's files, GET /live (a WebSocket that
/// LiveClients feeds; the page sends {"channels": [...]} to choose its frames), and POST /api/call/<Method> with a JSON body, answered by `call`.
class WebServer {
 public:
  using CallHandler = std::function<HttpReply(const std::string& method, const std::string& body)>;

  /// Listens at once. @throws std::runtime_error with civetweb's reason (e.g. the port is
  /// taken) and what to do about it.
  WebServer(const WebServerOptions& options, LiveClients* live, CallHandler call);
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;
  ~WebServer();

  /// "http://HOST:PORT/", with the port actually bound.
  const std::string& url() const { return url_; }

 private:
  static int OnCall(struct mg_connection* connection, void* self);
  static int OnLiveConnect(const struct mg_connection* connection, void* self);
  static void OnLiveReady(struct mg_connection* connection, void* self);
  static int OnLiveData(struct mg_connection* connection, int bits, char* data, size_t length, void* self);
  static void OnLiveClose(const struct mg_connection* connection, void* self);

  LiveClients* live_;
  CallHandler call_;
  mg_context* context_ = nullptr;
  std::string url_;
};

}  // namespace gazeview
