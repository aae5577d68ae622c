#pragma once

#include "gaze/v1/gaze.grpc.pb.h"
#include "service/behaviour/poke_behaviour.h"

namespace gazed {

/// gaze.v1.Gaze's poking area: Poke as a long-running operation (AIP-151), followed with
/// GetPoke or WatchPoke, stopped with CancelPoke, finished ones listed by ListPokes.
/// Handlers only validate, call the behaviour and map the result. Thread-safe.
class PokeHandlers {
 public:
  /// `poke` (null without a robot) must outlive the handlers.
  explicit PokeHandlers(PokeBehaviour* poke) : poke_(poke) {}

  grpc::Status Poke(const gaze::v1::PokeRequest* request, gaze::v1::PokeOperation* response);
  grpc::Status GetPoke(const gaze::v1::GetPokeRequest* request, gaze::v1::PokeOperation* response);
  grpc::Status ListPokes(const gaze::v1::ListPokesRequest* request, gaze::v1::ListPokesResponse* response);
  grpc::Status CancelPoke(const gaze::v1::CancelPokeRequest* request, gaze::v1::PokeOperation* response);
  grpc::Status WatchPoke(grpc::ServerContext* context, const gaze::v1::WatchPokeRequest* request,
                         grpc::ServerWriter<gaze::v1::PokeOperation>* writer);

 private:
  PokeBehaviour* poke_;
};

/// The operation as the API shows it; images only if `with_images`.
void ToPokeOperation(const PokeRecord& record, bool with_images, gaze::v1::PokeOperation* operation);

}  // namespace gazed
