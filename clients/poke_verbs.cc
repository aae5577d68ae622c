// The poking verbs: poke (start one and follow it, or cancel one) and pokes (list them).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "clients/grpc_call.h"
#include "clients/out_dir.h"
#include "clients/verbs.h"
#include "gaze/v1/gaze.grpc.pb.h"

namespace gazectl {
namespace {

namespace fs = std::filesystem;

constexpr double kPokeWaitS = 120;  // a poke takes seconds of robot time; a loaded sim runs slower

std::string StageName(gaze::v1::PokeStage stage) {
  std::string name = gaze::v1::PokeStage_Name(stage);
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  return name;
}

std::string ActionName(gaze::v1::PokeAction action) {
  if (action == gaze::v1::POKE_ACTION_UNSPECIFIED) action = gaze::v1::SIDE_TAP;
  std::string name = gaze::v1::PokeAction_Name(action);
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return c == '_' ? '-' : std::tolower(c); });
  return name;
}

gaze::v1::PokeAction ActionOf(const std::string& name) {
  if (name == "back-slap") return gaze::v1::BACK_SLAP;
  if (name == "pull-in") return gaze::v1::PULL_IN;
  if (name == "push-away") return gaze::v1::PUSH_AWAY;
  if (name == "watch") return gaze::v1::WATCH;
  return gaze::v1::SIDE_TAP;
}

void PrintResult(const gaze::v1::PokeOperation& op) {
  const gaze::v1::PokeResult& r = op.result();
  const std::string by = op.who() == "robot" ? "by the " + r.arm() + " arm" : "by someone else (" + op.who() + ")";
  std::printf("%s done: %s, struck %s at (%.3f, %.3f, %.3f) m (torso frame, by stereo)\n", op.id().c_str(),
              ActionName(op.action()).c_str(), by.c_str(), r.target_x(), r.target_y(), r.target_z());
  std::printf("  contact at %.3f s robot time; object %d px, box (%d, %d) %dx%d px; Hu phi2 %.5f\n", r.contact_s(),
              r.area_px(), r.box_x(), r.box_y(), r.box_width(), r.box_height(),
              r.hu_moments_size() > 1 ? r.hu_moments(1) : 0.0);
  std::printf("  contact to mask %.1f ms; the whole poke %.2f s of robot time%s\n", r.segment_ms(), r.cycle_s(),
              r.manipulator_mask_png().empty() ? "; the manipulator could not be segmented" : "");
}

// The result's images into `dir`: false (having said why) if one cannot be written.
bool WriteImages(const gaze::v1::PokeResult& r, const fs::path& dir) {
  const struct {
    const char* name;
    const std::string& png;
    const char* what;
  } files[] = {
      {"mask.png", r.mask_png(), "the object's mask"},
      {"strip.png", r.strip_png(), "figure 3-11: contact frame, motion evidence, object"},
      {"manipulator.png", r.manipulator_mask_png(), "the arm's mask"},
      {"evidence.png", r.evidence_png(), "the motion evidence (255 object, 128 arm)"},
      {"before.png", r.before_png(), "the frame before contact"},
      {"contact.png", r.contact_png(), "the contact frame"},
  };
  for (const auto& file : files) {
    if (file.png.empty()) continue;
    const fs::path path = dir / file.name;
    try {
      WriteFile(path, file.png);
    } catch (const std::runtime_error& error) {
      std::fprintf(stderr, "gazectl: %s\n", error.what());
      return false;
    }
    std::printf("  %s  %s\n", path.c_str(), file.what);
  }
  return true;
}

int Cancel(const Args& args, const std::string& id) {
  const auto channel = Connect(args);
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::CancelPokeRequest request;
  request.set_id(id);
  gaze::v1::PokeOperation op;
  const grpc::Status result = gaze::v1::Gaze::NewStub(channel)->CancelPoke(&context, request, &op);
  if (!result.ok()) return ReportFailure(args, result, *channel);
  std::printf("%s: %s: %s\n", op.id().c_str(), StageName(op.stage()).c_str(), op.message().c_str());
  return 0;
}

}  // namespace

int RunPoke(const Args& args) {
  const PokeArgs poke = ParsePokeArgs(args.rest);
  if (!poke.cancel.empty()) return Cancel(args, poke.cancel);
  fs::path dir;
  if (!poke.out.empty()) {  // before anything moves
    const std::optional<fs::path> out = MakeOutDir(poke.out);
    if (!out) return 1;
    dir = *out;
  }
  gaze::v1::PokeRequest request;
  switch (poke.target.kind) {
    case LookArgs::Kind::kPixel:
      request.mutable_pixel()->set_u(poke.target.a);
      request.mutable_pixel()->set_v(poke.target.b);
      break;
    case LookArgs::Kind::kDirection:
      request.mutable_direction()->set_azimuth_deg(poke.target.a);
      request.mutable_direction()->set_elevation_deg(poke.target.b);
      break;
    default: request.set_egomap_target(poke.target.object); break;
  }
  request.set_action(ActionOf(poke.action));
  request.set_watch_s(poke.watch_for_s);
  const auto channel = Connect(args);
  auto stub = gaze::v1::Gaze::NewStub(channel);
  gaze::v1::PokeOperation op;
  {
    grpc::ClientContext context;
    SetDeadline(args, &context);
    const grpc::Status result = stub->Poke(&context, request, &op);
    if (!result.ok()) return ReportFailure(args, result, *channel);
  }
  const auto start = std::chrono::steady_clock::now();
  std::printf("%s: %s (%s)\n", op.id().c_str(), StageName(op.stage()).c_str(), op.message().c_str());
  std::fflush(stdout);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() +
                       std::chrono::milliseconds(static_cast<int64_t>(std::max(args.timeout_s, kPokeWaitS + poke.watch_for_s) * 1000)));
  gaze::v1::WatchPokeRequest watch;
  watch.set_id(op.id());
  auto reader = stub->WatchPoke(&context, watch);
  gaze::v1::PokeStage shown = op.stage();
  while (!op.done() && reader->Read(&op)) {
    if (op.stage() == shown) continue;
    shown = op.stage();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s: %-10s %5.1f s  %s\n", op.id().c_str(), StageName(op.stage()).c_str(), s, op.message().c_str());
    std::fflush(stdout);
  }
  const grpc::Status result = reader->Finish();
  if (!op.done()) {
    if (!result.ok()) return ReportFailure(args, result, *channel);
    std::fprintf(stderr, "gazectl: %s did not finish in time; it goes on (gazectl poke --cancel %s stops it)\n",
                 op.id().c_str(), op.id().c_str());
    return 1;
  }
  if (op.stage() != gaze::v1::DONE) {
    std::fprintf(stderr, "gazectl: %s %s: %s\n", op.id().c_str(), StageName(op.stage()).c_str(), op.message().c_str());
    if (!dir.empty() && op.has_result()) WriteImages(op.result(), dir);  // the frames, to see why
    return 1;
  }
  PrintResult(op);
  if (!dir.empty() && !WriteImages(op.result(), dir)) return 1;
  return 0;
}

int RunPokes(const Args& args) {
  const int limit = ParsePokesLimit(args.rest);
  const auto channel = Connect(args);
  auto stub = gaze::v1::Gaze::NewStub(channel);
  gaze::v1::ListPokesRequest request;
  int shown = 0;
  do {
    request.set_page_size(limit == 0 ? 100 : std::min(100, limit - shown));
    grpc::ClientContext context;
    SetDeadline(args, &context);
    gaze::v1::ListPokesResponse page;
    const grpc::Status result = stub->ListPokes(&context, request, &page);
    if (!result.ok()) return ReportFailure(args, result, *channel);
    if (shown == 0 && page.pokes().empty()) std::printf("no pokes yet (gazectl poke --object ID makes one)\n");
    for (const gaze::v1::PokeOperation& op : page.pokes()) {
      const std::string what = op.stage() == gaze::v1::DONE
                                   ? std::to_string(op.result().area_px()) + " px, " + op.result().arm() + " arm"
                                   : op.message();
      std::printf("%-10s %-9s %-9s %-6s %8.2f s  %s\n", op.id().c_str(), StageName(op.stage()).c_str(),
                  ActionName(op.action()).c_str(), op.who().c_str(), op.finished_s(), what.c_str());
      ++shown;
    }
    request.set_page_token(page.next_page_token());
  } while (!request.page_token().empty() && (limit == 0 || shown < limit));
  return 0;
}

}  // namespace gazectl
