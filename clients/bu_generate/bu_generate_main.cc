// bu-generate: renders head-pose sequences in the Boston University dataset's layout
// (NAME.avi + NAME.dat, 200 frames of 320x240) from the project's head model wearing
// real face photographs. See `bu-generate --help`.
#include <filesystem>
#include <iostream>

#include "clients/bu_generate/sequence_generator.h"
#include "clients/tools/flags.h"
#include "clients/tools/progress_bar.h"
#include "common/units.h"
#include "robot_sim/render/camera_model.h"

namespace {

constexpr const char* kUsage = R"(usage: bu-generate --out DIR [options]

Writes head-pose sequences in the BU dataset layout into DIR: NAME.avi (MJPG) and NAME.dat
(stamp x y z roll yaw pitch per row, see headpose/bu_dataset.h). Names go jam1, jim1, llm1,
ssm1, vam1, jam2, ...; sequence k wears face k mod (number of faces).

  --out DIR            where to write (created if missing)
  --sequences N        how many, 1..45 (default 10)
  --frames N           per sequence (default 200)
  --faces A,B,...      faces from the catalogue (default grace_hopper,astronaut,franck)
  --faces-dir DIR      where fetched photos are (default ~/.cache/gazed/faces;
                       scripts/fetch-faces.sh DIR fills it)
  --catalogue FILE     the faces catalogue (default robot_sim/faces/faces.json)
  --noise SIGMA        sensor noise, grey levels (default 2)
  --plain              a plain wall behind the person instead of clutter
  --backgrounds A,B    photographs on the wall instead (sequence k gets photo k + k / 5
                       mod the number given, so five faces meet every photo;
                       scripts/fetch-backgrounds.sh fetches some)
  --fov DEG            the camera's horizontal field of view (default 50); the focal
                       length it gives is printed, for flattrack-eval --focal
  --seed N             first sequence's seed (default 1); the same seed gives the same frames
)";

int Run(const gazed::tools::Flags& flags) {
  using namespace gazed;
  if (!flags.Has("out")) throw tools::UsageError("--out DIR is required");
  const std::string out = flags.String("out", "");
  std::filesystem::create_directories(out);
  const int count = flags.Int("sequences", 10, 1, 45);
  const auto catalogue = render::LoadFaceCatalogue(flags.String("catalogue", render::DefaultFaceCatalogue()));
  const std::string faces_dir = flags.String("faces-dir", render::DefaultFacesDir());
  const render::HeadModel model;
  std::vector<cv::Mat> textures;
  for (const std::string& name : flags.List("faces", {"grace_hopper", "astronaut", "franck"}))
    textures.push_back(render::LoadHeadTexture(render::FindFace(catalogue, name, faces_dir), model));

  bu_generate::SequenceOptions options;
  options.frames = flags.Int("frames", 200, 2, 100000);
  options.noise_sigma = flags.Double("noise", 2, 0, 100);
  options.clutter = !flags.Has("plain");
  options.horizontal_fov_deg = flags.Double("fov", options.horizontal_fov_deg, 1, 179);
  const std::vector<std::string> backgrounds = flags.List("backgrounds", {});
  const int seed = flags.Int("seed", 1, 0, 1 << 30);
  const std::vector<std::string> names = headpose::BuSequenceNames();
  for (int k = 0; k < count; ++k) {
    const int subject = k % 5, take = k / 5;
    const std::string name = names[static_cast<size_t>(subject * 9 + take)];
    options.seed = static_cast<uint32_t>(seed + k);
    options.light_azimuth_deg = -40 + 80 * ((k * 37) % 11) / 10.0;
    if (!backgrounds.empty()) options.background_photo = backgrounds[static_cast<size_t>(k + take) % backgrounds.size()];
    tools::ProgressBar bar(name, options.frames);
    bu_generate::WriteSequence(out, name, options, model, textures[static_cast<size_t>(k) % textures.size()],
                               [&](int done) { bar.Update(done); });
    bar.Finish();
  }
  std::cout << "bu-generate: " << count << " sequences in " << out << ", focal length "
            << render::CameraModel::FromFieldOfView(options.size.width, options.size.height, Rad(options.horizontal_fov_deg)).fx
            << " px\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gazed::tools::RunTool("bu-generate", kUsage, argc, argv,
                               {"out", "sequences", "frames", "faces", "faces-dir", "catalogue", "noise", "seed", "backgrounds", "fov"},
                               {"plain"}, Run);
}
