// The recognition verbs: objects (list the object memory), object (one object, or forget
// it) and recognise (the known objects in the latest frame).
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <google/protobuf/util/time_util.h>

#include "clients/grpc_call.h"
#include "clients/out_dir.h"
#include "clients/verbs.h"
#include "gaze/v1/gaze.grpc.pb.h"

namespace gazectl {
namespace {

namespace fs = std::filesystem;

// "2026-12-22 03:10:04" (local time).
std::string When(const google::protobuf::Timestamp& stamp) {
  const std::time_t t = stamp.seconds();
  std::tm local{};
  localtime_r(&t, &local);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M:%S", &local);
  return text;
}

void PrintObject(const gaze::v1::Object& o) {
  std::printf("%-11s %3d view%s  made %s  last seen %s  %s\n", o.id().c_str(), o.views_size(), o.views_size() == 1 ? " " : "s",
              When(o.created()).c_str(), When(o.last_seen()).c_str(),
              o.egomap_target().empty() ? "not yet in the egomap" : ("egomap " + o.egomap_target()).c_str());
}

// `png` as `dir`/`name`, saying so; false (having said why) if it cannot be written.
bool Write(const fs::path& dir, const std::string& name, const std::string& png, const char* what) {
  try {
    WriteFile(dir / name, png);
  } catch (const std::runtime_error& error) {
    std::fprintf(stderr, "gazectl: %s\n", error.what());
    return false;
  }
  std::printf("  %s  %s\n", (dir / name).c_str(), what);
  return true;
}

// "pokes/12" -> "pokes_12".
std::string FileStem(std::string id) {
  for (char& c : id) c = c == '/' ? '_' : c;
  return id;
}

}  // namespace

int RunObjects(const Args& args) {
  if (!args.rest.empty()) throw UsageError("objects takes no arguments");
  const auto channel = Connect(args);
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::ListObjectsResponse response;
  const grpc::Status result = gaze::v1::Gaze::NewStub(channel)->ListObjects(&context, {}, &response);
  if (!result.ok()) return ReportFailure(args, result, *channel);
  if (response.objects().empty()) std::printf("no objects yet: each poke that cuts its object out teaches one (gazectl poke)\n");
  for (const gaze::v1::Object& o : response.objects()) PrintObject(o);
  std::printf("orientation catalog: %s\n", response.catalog().c_str());
  return 0;
}

int RunObject(const Args& args) {
  const ObjectArgs options = ParseObjectArgs(args.rest);
  fs::path dir;
  if (!options.out.empty()) {
    const std::optional<fs::path> out = MakeOutDir(options.out);
    if (!out) return 1;
    dir = *out;
  }
  const auto channel = Connect(args);
  auto stub = gaze::v1::Gaze::NewStub(channel);
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::Object object;
  if (options.forget) {
    gaze::v1::ForgetObjectRequest request;
    request.set_id(options.id);
    const grpc::Status result = stub->ForgetObject(&context, request, &object);
    if (!result.ok()) return ReportFailure(args, result, *channel);
    std::printf("%s forgotten (%d views; its pokes are kept)\n", object.id().c_str(), object.views_size());
    return 0;
  }
  gaze::v1::GetObjectRequest request;
  request.set_id(options.id);
  const grpc::Status result = stub->GetObject(&context, request, &object);
  if (!result.ok()) return ReportFailure(args, result, *channel);
  PrintObject(object);
  std::string views;
  for (const std::string& v : object.views()) views += (views.empty() ? "" : ", ") + v;
  std::printf("  views: %s\n  prototype: %s (the view most like their average)\n", views.c_str(), object.prototype().c_str());
  if (dir.empty()) return 0;
  if (!Write(dir, "average.png", object.average_png(), "the views aligned and averaged (thesis 5.9)")) return 1;
  for (const gaze::v1::ObjectView& v : object.view_images()) {
    const std::string stem = FileStem(v.poke()) + (v.poke() == object.prototype() ? "_prototype" : "");
    if (!Write(dir, stem + "_rgb.png", v.rgb_png(), "a view, cut out") || !Write(dir, stem + "_mask.png", v.mask_png(), "its mask")) {
      return 1;
    }
  }
  return 0;
}

int RunRecognise(const Args& args) {
  const SnapshotArgs options = ParseSnapshotArgs(args.rest);  // the same [--out DIR]
  const std::optional<fs::path> out = MakeOutDir(options.out);
  if (!out) return 1;
  const auto channel = Connect(args);
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::Recognition recognition;
  const grpc::Status result = gaze::v1::Gaze::NewStub(channel)->RecogniseOnce(&context, {}, &recognition);
  if (!result.ok()) return ReportFailure(args, result, *channel);
  std::printf("frame %llu: %d known object%s searched in %.1f ms; %d seen\n",
              static_cast<unsigned long long>(recognition.frame_sequence()), recognition.known_objects(),
              recognition.known_objects() == 1 ? "" : "s", recognition.recognise_ms(), recognition.sightings_size());
  for (const gaze::v1::Sighting& s : recognition.sightings()) {
    std::printf("  %-11s confidence %.2f at (%.0f, %.0f) px, box (%d, %d) %dx%d, scale %.2f\n", s.object().c_str(),
                s.confidence(), s.centre_u(), s.centre_v(), s.box_x(), s.box_y(), s.box_width(), s.box_height(), s.scale());
  }
  return Write(*out, "recognition.png", recognition.overlay_png(), "the frame with what was recognised") ? 0 : 1;
}

}  // namespace gazectl
