#include "clients/reflection/raw_call.h"

#include <memory>
#include <vector>

#include <grpcpp/generic/generic_stub.h>

namespace gazectl {

grpc::Status RawCall(const std::shared_ptr<grpc::Channel>& channel, const std::string& method, const std::string& request,
                     std::chrono::system_clock::time_point deadline, std::string* reply) {
  // Step by step on a queue, as a bidirectional stream: on the wire a unary or server
  // streaming call looks the same from the client's side.
  grpc::CompletionQueue queue;
  grpc::GenericStub stub(channel);
  grpc::ClientContext context;
  context.set_deadline(deadline);
  const std::unique_ptr<grpc::GenericClientAsyncReaderWriter> call = stub.PrepareCall(&context, method, &queue);
  int tag = 0;
  const auto next = [&queue, &tag]() {
    void* got = nullptr;
    bool ok = false;
    return queue.Next(&got, &ok) && ok && got == &tag;
  };
  grpc::Slice slice(request);
  grpc::ByteBuffer received;
  call->StartCall(&tag);
  bool replied = next();
  if (replied) {
    call->Write(grpc::ByteBuffer(&slice, 1), &tag);
    replied = next();
  }
  if (replied) {
    call->WritesDone(&tag);
    replied = next();
  }
  if (replied) {
    call->Read(&received, &tag);
    replied = next();
  }
  if (replied) context.TryCancel();  // a stream's later replies are not wanted
  grpc::Status status;
  call->Finish(&status, &tag);
  next();
  queue.Shutdown();
  void* got = nullptr;
  for (bool ok = false; queue.Next(&got, &ok);) {
  }
  if (!replied) return status.ok() ? grpc::Status(grpc::StatusCode::INTERNAL, "no reply and no error") : status;
  std::vector<grpc::Slice> slices;
  if (!received.Dump(&slices).ok()) return {grpc::StatusCode::INTERNAL, "the reply cannot be read"};
  reply->clear();
  for (const grpc::Slice& s : slices) reply->append(reinterpret_cast<const char*>(s.begin()), s.size());
  return status.ok() || status.error_code() == grpc::StatusCode::CANCELLED ? grpc::Status::OK : status;
}

}  // namespace gazectl
