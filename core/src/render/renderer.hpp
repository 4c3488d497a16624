// Off-screen rendering (OSMesa, no display, no GPU) of a list of primitives through a
// pinhole camera. Camera frame: optical axis +z, image x to the right, image y down.
#pragma once

#include <hebbsim/world.hpp>
#include <memory>
#include <vector>

namespace hebbsim {

// What draws: OSMesa in libhebbsim_gl, loaded when the first renderer is made (module.hpp).
class RendererBackend {
 public:
  virtual ~RendererBackend() = default;
  virtual const Image& render(const std::vector<Visual>& scene, const CameraSpec& camera,
                              const Eigen::Isometry3d& camera_pose,
                              const ColourRule* only_coloured) = 0;
  virtual void skip_hidden(bool on) = 0;
  virtual std::size_t triangles_drawn() const = 0;
};

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Deterministic: the same inputs give the same pixels. The image stays valid until the
  // next render of a camera of the same name (so an eye and an overview image can be held
  // at the same time).
  //
  // With `only_coloured`, only the pixels the rule calls coloured are guaranteed (as
  // World::render_coloured): the renderer draws only the part of the image where a visual
  // that can show such a pixel lies, leaves the rest background and says where in
  // Image::coloured_within (only the rows drawn into, now or before, are read back).
  const Image& render(const std::vector<Visual>& scene, const CameraSpec& camera,
                      const Eigen::Isometry3d& camera_pose,
                      const ColourRule* only_coloured = nullptr) {
    return backend_->render(scene, camera, camera_pose, only_coloured);
  }
  // Whether to leave out what a box's top surely hides from the camera (on by default; the
  // pixels are the same either way, which a test checks by turning it off).
  void skip_hidden(bool on) { backend_->skip_hidden(on); }
  // The triangles the last render gave GL, after every culling.
  std::size_t triangles_drawn() const { return backend_->triangles_drawn(); }

 private:
  std::unique_ptr<RendererBackend> backend_;
};

}  // namespace hebbsim
