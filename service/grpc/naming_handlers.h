#pragma once

#include <grpcpp/grpcpp.h>

#include "gaze/v1/gaze.grpc.pb.h"
#include "service/behaviour/find_behaviour.h"
#include "service/behaviour/lexicon.h"
#include "service/behaviour/object_memory.h"
#include "service/stages/gaze_stage.h"
#include "service/stages/recognition_stage.h"

namespace gazed {

/// gaze.v1.Gaze's naming area (thesis 10.2): words heard for what the robot fixates or
/// for an object, forgotten and listed, and Find by name, a callback method that holds no
/// server thread while the head searches. Handlers only validate, call the core and map
/// the result. Thread-safe.
class NamingHandlers {
 public:
  /// All null without a robot; those given must outlive the handlers.
  NamingHandlers(Lexicon* lexicon, FindBehaviour* find, ObjectMemory* objects, GazeStage* gaze,
                 RecognitionStage* recognition)
      : lexicon_(lexicon), find_(find), objects_(objects), gaze_(gaze), recognition_(recognition) {}

  grpc::Status Name(const gaze::v1::NameRequest* request, gaze::v1::Word* response);
  grpc::Status ForgetWord(const gaze::v1::ForgetWordRequest* request, gaze::v1::Word* response);
  grpc::Status ListWords(const gaze::v1::ListWordsRequest* request, gaze::v1::ListWordsResponse* response);
  grpc::ServerUnaryReactor* Find(grpc::CallbackServerContext* context, const gaze::v1::FindRequest* request,
                                 gaze::v1::FindResult* response);

 private:
  /// What a NameRequest names: "objects/<n>" or "person"; else the status saying why not.
  grpc::Status HolderOf(const gaze::v1::NameRequest& request, std::string* holder) const;
  /// `id` if it is the person or a known object; else NOT_FOUND / INVALID_ARGUMENT naming
  /// `field`, the request field it came from ("" for none).
  grpc::Status KnownHolder(const std::string& id, const std::string& field) const;

  Lexicon* lexicon_;
  FindBehaviour* find_;
  ObjectMemory* objects_;
  GazeStage* gaze_;
  RecognitionStage* recognition_;
};

}  // namespace gazed
