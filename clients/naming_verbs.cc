// The naming verbs (thesis 10.2): name (hear a word for a thing, or forget it), words
// (what the robot has names for) and find (turn to what a word names and fixate it).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "clients/grpc_call.h"
#include "clients/verbs.h"
#include "gaze/v1/gaze.grpc.pb.h"

namespace gazectl {
namespace {

constexpr double kFindWaitS = 30;  // Find searches around the last place: several looks

void PrintWord(const gaze::v1::Word& w) {
  std::printf("'%s' -> %s  %s (%d of %d namings)\n", w.word().c_str(), w.target().c_str(), w.firm() ? "firm" : "tentative",
              w.namings(), w.namings_needed());
}

}  // namespace

int RunName(const Args& args) {
  const NameArgs options = ParseNameArgs(args.rest);
  const auto channel = Connect(args);
  auto stub = gaze::v1::Gaze::NewStub(channel);
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::Word word;
  if (options.forget) {
    gaze::v1::ForgetWordRequest request;
    request.set_word(options.word);
    const grpc::Status result = stub->ForgetWord(&context, request, &word);
    if (!result.ok()) return ReportFailure(args, result, *channel);
    std::printf("'%s' forgotten (it named %s)\n", word.word().c_str(), word.target().c_str());
    return 0;
  }
  gaze::v1::NameRequest request;
  request.set_word(options.word);
  if (!options.object.empty()) request.set_object(options.object);
  if (!options.egomap.empty()) request.set_egomap_target(options.egomap);
  request.set_mode(options.move ? gaze::v1::MOVE : options.correct ? gaze::v1::CORRECT : gaze::v1::HEAR);
  const grpc::Status result = stub->Name(&context, request, &word);
  if (!result.ok()) return ReportFailure(args, result, *channel);
  std::printf("%s%s: ", word.change().c_str(),
              word.previous_target().empty() ? "" : (" from " + word.previous_target()).c_str());
  PrintWord(word);
  return 0;
}

int RunWords(const Args& args) {
  if (args.rest.size() > 1) throw UsageError("words takes at most one id, e.g. gazectl words objects/0");
  gaze::v1::ListWordsRequest request;
  if (!args.rest.empty()) {
    const std::string& id = args.rest[0];
    request.set_target(id.find_first_not_of("0123456789") == std::string::npos ? "objects/" + id : id);
  }
  const auto channel = Connect(args);
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::ListWordsResponse response;
  const grpc::Status result = gaze::v1::Gaze::NewStub(channel)->ListWords(&context, request, &response);
  if (!result.ok()) return ReportFailure(args, result, *channel);
  if (response.words().empty()) std::printf("no words yet: gazectl name WORD while the robot fixates a poked object\n");
  for (const gaze::v1::Word& w : response.words()) PrintWord(w);
  return 0;
}

int RunFind(const Args& args) {
  if (args.rest.size() != 1 || args.rest[0].empty() || args.rest[0][0] == '-') {
    throw UsageError("find needs one word, e.g. gazectl find ball (quote a word with spaces)");
  }
  const auto channel = Connect(args);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() +
                       std::chrono::milliseconds(static_cast<int64_t>(std::max(args.timeout_s, kFindWaitS) * 1000)));
  gaze::v1::FindRequest request;
  request.set_word(args.rest[0]);
  gaze::v1::FindResult found;
  const grpc::Status result = gaze::v1::Gaze::NewStub(channel)->Find(&context, request, &found);
  if (!result.ok()) return ReportFailure(args, result, *channel);
  std::printf("'%s' is %s, found %s: azimuth %.1f, elevation %.1f deg, %.2f m; pixel (%.0f, %.0f); confidence %.2f\n",
              found.word().c_str(), found.target().c_str(),
              found.found_by() == gaze::v1::LAST_PLACE ? "where it was last seen" : "by searching around there",
              found.azimuth_deg(), found.elevation_deg(), found.distance_m(), found.u(), found.v(), found.confidence());
  std::printf("  %d looks, %.1f s robot time, %.0f ms wall time\n", found.looks(), found.robot_s(), found.wall_ms());
  return 0;
}

}  // namespace gazectl
