// What the scheduler needs of a world beyond what plugins see (hebbsim/world.hpp).
#pragma once

#include <hebbsim/config.hpp>
#include <hebbsim/world.hpp>
#include <memory>
#include <string>

namespace hebbsim {

class Renderer;

class SimWorld : public World {
 public:
  SimWorld();
  ~SimWorld() override;

  // After every plugin added its objects: build the multibody system.
  virtual void build() = 0;
  // Start an attempt: the scene's initial posture, zero velocities, objects at their
  // spawn poses, time 0. Nothing of the previous attempt survives.
  virtual void reset() = 0;
  // Advance the physics by dt seconds (the world picks its own internal step).
  virtual void step(double dt) = 0;
  // "" while the state is sound; otherwise what went wrong (NaN, blow-up).
  virtual std::string health() const = 0;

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
