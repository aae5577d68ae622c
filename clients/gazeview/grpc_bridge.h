#pragma once

#include <memory>
#include <string>

#include <google/protobuf/message.h>
#include <grpcpp/grpcpp.h>

#include "clients/gazeview/web_server.h"

namespace gazeview {

/// The page's controls as gRPC calls: any unary method of gaze.v1.Gaze by name, its
/// request and reply as JSON (protobuf's JSON mapping, field names as in the .proto).
/// Answers, always a JSON object:
/// - {"ok": true, "reply": {...}} (HTTP 200);
/// - {"ok": false, "error": {"code": "NOT_FOUND", "reason": ..., "field": ..., "message": ...}}
///   with gazed's status and its google.rpc.ErrorInfo (HTTP 200: the bridge worked), or the
///   bridge's own refusal of an unknown method or a request that is not JSON (HTTP 400/404).
class GrpcBridge {
 public:
  /// `timeout_s`: the deadline of every call but Find, which may search for a minute.
  GrpcBridge(std::shared_ptr<grpc::Channel> channel, double timeout_s);

  HttpReply Call(const std::string& method, const std::string& json_request) const;

 private:
  std::shared_ptr<grpc::Channel> channel_;
  double timeout_s_;
};

/// {"ok": false, "error": {...}} for a refusal with a canonical code name and a message.
std::string ErrorJson(const std::string& code, const std::string& message, const std::string& reason = "",
                      const std::string& field = "");

/// `message` as the page reads it: protobuf's JSON with the .proto's field names and every
/// field, zero ones too.
std::string PageJson(const google::protobuf::Message& message);

}  // namespace gazeview
