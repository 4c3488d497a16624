// Random sphere (paper §IV.D.2): a red sphere at a random place in a square on the floor
// in front of the robot, moved at every attempt. The default square lies beyond the floor
// that the table hides from the left eye (about x > -1.1 m), so the sphere shows in the
// upper part of the image, as in the paper. A visual distractor only: it never
// collides and never decides an attempt; it runs beside the main task as its own instance.
#include <hebbsim/plugin.hpp>
#include <hebbsim/random.hpp>
#include <hebbsim/task.hpp>
#include <string>
#include <vector>

namespace hebbsim::tasks {

class RandomSphere : public Plugin {
 public:
  static std::vector<ParamSpec> parameters() {
    return {
        {"square_center", ParamType::Doubles, "[-1.30, -0.15]",
         "centre [x, y] of the square on the floor (m)"},
        ParamSpec{"square_size", ParamType::Double, "0.4", "side of the square (m)"}.above(0),
        {"floor_z", ParamType::Double, "-0.60", "height of the floor (m); must match the scene"},
        ParamSpec{"radius", ParamType::Double, "0.06", "sphere radius (m)"}.above(0),
        ParamSpec{"rgba", ParamType::Doubles, "[1, 0, 0, 1]", "colour [r, g, b, a], each in 0..1"}
            .in(0, 1),
    };
  }

  void configure(const Params& params, Context& ctx) override {
    square_.center = read_xy(params.node("square_center"), "square_center");
    square_.side = params.get_double("square_size");
    floor_z_ = params.get_double("floor_z");
    radius_ = params.get_double("radius");
    std::vector<double> rgba = params.get_doubles("rgba");
    if (rgba.size() != 4) params.fail("rgba", "must be [r, g, b, a] in 0..1");
    ObjectSpec sphere;
    sphere.name = ctx.instance() + ".sphere";
    sphere.shape = Shape::Sphere;
    sphere.size = Eigen::Vector3d::Constant(radius_);
    sphere.rgba = {float(rgba[0]), float(rgba[1]), float(rgba[2]), float(rgba[3])};
    sphere.fixed = true;
    sphere.collides = false;
    sphere.pose = translation(on_floor(square_.center));
    sphere_ = ctx.edit_world().add_object(sphere);
  }

  void begin_attempt(Context& ctx) override {
    World& world = ctx.edit_world();
    if (!ctx.attempt().task_active(ctx.instance())) {  // not in this phase: out of sight
      park(world, {sphere_});
      return;
    }
    const Eigen::Vector2d p = square_.sample(ctx.rng());
    world.set_object_pose(sphere_, translation(on_floor(p)));
    ctx.annotate("sphere_x", metres(p.x()));
    ctx.annotate("sphere_y", metres(p.y()));
  }

  // Nothing to judge: the sphere only has to be seen.
  void step(Context& /*ctx*/) override {}

 private:
  Eigen::Vector3d on_floor(const Eigen::Vector2d& xy) const {
    return {xy.x(), xy.y(), floor_z_ + radius_};
  }

  StartSquare square_;
  double floor_z_ = 0, radius_ = 0;
  int sphere_ = -1;
};

}  // namespace hebbsim::tasks

HEBBSIM_PLUGIN(hebbsim::tasks::RandomSphere, Task, "random_sphere",
               "a red sphere at a random place on the floor in front of the robot (distractor)");
