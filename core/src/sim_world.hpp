// What the scheduler needs of a world beyond what plugins see (hebbsim/world.hpp).
#pragma once

#include <hebbsim/config.hpp>
#include <hebbsim/scheduler.hpp>
#include <memory>
#include <string>

namespace hebbsim {

class Renderer;

// build() makes the multibody system; reset() puts the scene's initial posture, zero
// velocities and the objects' spawn poses; step(dt) lets the world pick its internal step.
class SimWorld : public SchedulerWorld {
 public:
  SimWorld();
  ~SimWorld() override;

  // Drawn by the off-screen renderer from visuals(), camera_pose() and cameras().
  const Image& render(const std::string& camera) const override;
  const Image& render_coloured(const std::string& camera, const ColourRule& rule) const override;
  // From now on every camera sees black (what a check without a run needs: no GL).
  void blank_images() { blank_ = true; }

 private:
  const Image& draw(const std::string& camera, const ColourRule* only_coloured) const;

  mutable std::unique_ptr<Renderer> renderer_;  // the GL context, made when first asked
  bool blank_ = false;
  mutable Image blank_image_;
};

// Build a world from a scene file (scenes/icub_table.yaml). Errors are ConfigErrors
// located in the scene file.
std::unique_ptr<SimWorld> make_world(const std::string& scene_file);

}  // namespace hebbsim
