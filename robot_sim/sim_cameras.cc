#include "robot_sim/sim_cameras.h"

#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"
#include "robot_sim/render/head_model.h"
#include "robot_sim/render/mesh.h"

namespace gazed::sim {
namespace {

const SimCameras::Options& Checked(const SimCameras::Options& options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("sim cameras options: " + error);
  return options;
}

}  // namespace

bool SimCameras::Options::IsValid(std::string* error) const {
  OptionChecks check;
  // render::CameraModel words its own complaint: it follows "camera: ".
  if (std::string camera_error; !camera.IsValid(&camera_error)) check.Add("camera: " + camera_error);
  check.Require(light.direction_W.allFinite() && !light.direction_W.isZero(0), "light.direction_W",
                OptionChecks::Text(light.direction_W), "a finite, non-zero vector");
  check.AtLeast("light.ambient", light.ambient, 0);
  check.AtLeast("light.diffuse", light.diffuse, 0);
  return check.Done(error);
}

render::Mesh MeshOf(const Visual& visual) {
  const Eigen::Vector3f size = visual.size.cast<float>();
  switch (visual.shape) {
    case Visual::Shape::kBox: return render::MakeBox(size / 2);
    case Visual::Shape::kSphere: return render::MakeSphere(size.x() / 2);
    case Visual::Shape::kCylinder: return render::MakeCylinder(size.x() / 2, size.z());
    case Visual::Shape::kEllipsoid: return render::MakeEllipsoid(size / 2);
  }
  throw std::logic_error("unknown shape");
}

render::Material MaterialOf(const Visual& visual) {
  render::Material material;
  material.rgb = visual.rgb;
  if (visual.face) {
    render::HeadModel head;
    head.radii = (visual.size / 2).cast<float>();
    material.texture = render::LoadHeadTexture(*visual.face, head);
  } else if (!visual.texture.empty()) {
    const cv::Mat bgr = cv::imread(visual.texture, cv::IMREAD_COLOR);
    if (bgr.empty()) throw std::runtime_error("cannot read texture '" + visual.texture + "'");
    cv::cvtColor(bgr, material.texture, cv::COLOR_BGR2RGB);
  }
  return material;
}

SimCameras::SimCameras(const SimWorld& world, const Options& options)
    : world_(world), options_(Checked(options)), renderer_(render::Renderer::Create()) {
  for (const Visual& visual : world.visuals()) {
    render::Instance instance;
    instance.mesh = renderer_->AddMesh(MeshOf(visual), MaterialOf(visual));
    instance.id = visual.truth_id;
    instances_.push_back(instance);
  }
}

SimCameras::~SimCameras() = default;

EyeView SimCameras::Capture(Eye eye) const {
  return {world_.visual_poses(), world_.X_WorldEye(eye), world_.time_s()};
}

EyeImage SimCameras::Draw(const EyeView& view) {
  for (size_t i = 0; i < instances_.size(); ++i) instances_[i].X_WorldObject = view.X_WorldVisual[i];
  EyeImage image;
  image.X_WorldCamera = view.X_WorldCamera;
  image.sim_time_s = view.sim_time_s;
  renderer_->Render(options_.camera, image.X_WorldCamera, instances_, options_.light, &image.rgb,
                    &image.truth_ids);
  return image;
}

}  // namespace gazed::sim
