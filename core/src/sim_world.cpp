#include "sim_world.hpp"

#include <stdexcept>

#include "render/renderer.hpp"

namespace hebbsim {

SimWorld::SimWorld() = default;
SimWorld::~SimWorld() = default;

const Image& SimWorld::render(const std::string& camera) const { return draw(camera, nullptr); }

const Image& SimWorld::render_coloured(const std::string& camera, const ColourRule& rule) const {
  return draw(camera, &rule);
}

const Image& SimWorld::draw(const std::string& camera, const ColourRule* only_coloured) const {
  for (const CameraSpec& spec : cameras()) {
    if (spec.name != camera) continue;
    if (blank_) {
      blank_image_ = Image{};
      blank_image_.width = spec.width;
      blank_image_.height = spec.height;
      blank_image_.rgb.assign(3 * static_cast<size_t>(spec.width) * spec.height, 0);
      return blank_image_;
    }
    if (!renderer_) renderer_ = std::make_unique<Renderer>();  // the GL context only when asked
    return renderer_->render(visuals(), spec, camera_pose(camera), only_coloured);
  }
  std::string there;
  for (const CameraSpec& spec : cameras()) there += " " + spec.name;
  throw std::runtime_error("no camera '" + camera + "' in the scene (there are:" + there + ")");
}

}  // namespace hebbsim
