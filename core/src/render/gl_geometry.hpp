// The geometry the GL backend (gl_renderer.cpp) works out on the CPU: the unit meshes it
// draws, and what a camera can see of a scene (the view's side planes, what a box's top
// hides, a visual's world box and image box, whether its colour can show a pixel a colour
// rule counts). Also the lights, which decide the colours a visual can show.
#pragma once

#include <GL/gl.h>

#include <Eigen/Geometry>
#include <array>
#include <hebbsim/world.hpp>
#include <utility>
#include <vector>

namespace hebbsim::gl {

constexpr double kNear = 0.01;  // m
// Occlusion under a box's top face: how far (px) inside the face's image a hidden visual must
// project, so that rasterisation rounding never lets it show; and how far (m) below the face
// it must lie, so that the depth test never hesitates between the two.
constexpr double kOcclusionMarginPx = 2.0;
constexpr double kOcclusionGap = 0.01;
// Neutral grey: classified as no colour by any dominance rule.
constexpr GLfloat kBackground[4] = {0.62f, 0.62f, 0.64f, 1.0f};
// Ambient plus two diffuse lights (no specular, so colours stay flat and classifiable):
// a world light from above and behind the robot, and a weak headlight so that any face the
// camera sees is lit. Their sum saturates only on faces lit by both.
constexpr GLfloat kAmbient[4] = {0.38f, 0.38f, 0.38f, 1.0f};
constexpr GLfloat kSunDiffuse[4] = {0.50f, 0.50f, 0.50f, 1.0f};
constexpr GLfloat kHeadDiffuse[4] = {0.22f, 0.22f, 0.22f, 1.0f};

// A unit primitive: shared vertices and triangles, counter-clockwise seen from outside.
struct Mesh {
  std::vector<Eigen::Vector3d> positions, normals;
  std::vector<GLuint> triangles;  // vertex indices, three per triangle
  GLuint add(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    positions.push_back(p);
    normals.push_back(n);
    return static_cast<GLuint>(positions.size() - 1);
  }
  void quad(GLuint a, GLuint b, GLuint c, GLuint d) {  // a-b-c-d counter-clockwise
    triangles.insert(triangles.end(), {a, b, c, a, c, d});
  }
};

Mesh unit_cube();  // [-0.5, 0.5]^3

// A round shape's meshes with `slices` around the axis (and half as many stacks): sphere,
// cylinder with caps, tube (without), a capsule's two half spheres.
struct RoundMeshes {
  Mesh sphere, cylinder, tube, top_half, bottom_half;
  explicit RoundMeshes(int slices);
};

// The +z face of the unit cube with a hole (unit coordinates x0 < x1, y0 < y1, inside the
// face): four trapezoids between the face's corners and the hole's. The face's own edges
// stay whole, so it covers the same pixels as undivided, less the hole.
Mesh unit_top_with_hole(double x0, double x1, double y0, double y1);

// Radius of a sphere around the visual's origin that holds it.
double bounding_radius(const Visual& visual);

// Whether a world point lies inside the (convex) visual. From inside, every face of a
// convex shape faces away and is culled, so such a visual cannot be seen.
bool contains(const Visual& visual, const Eigen::Vector3d& point);

// The view's four side planes, through the outer pixel edges (u = -0.5, u = width - 0.5, ...),
// as their slopes x/z (left, right) and y/z (top, bottom) in camera coordinates.
struct SidePlanes {
  double left, right, top, bottom;
};
SidePlanes side_planes(const CameraSpec& camera);

// An axis-aligned rectangle in the world plane z = `z`.
struct Rect {
  double z = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool empty() const { return !(x0 < x1 && y0 < y1); }
  double area() const { return empty() ? 0 : (x1 - x0) * (y1 - y0); }
};

bool upright_box(const Visual& visual);

Rect top_face(const Visual& box);

// The top face of an upright box, seen from above, hides everything behind it: the part of
// a lower plane inside the face's shadow cast from the eye, and any visual whose bounding
// box lies wholly in that shadow. Returns the face shrunk so that what projects into it is
// at least kOcclusionMarginPx inside the face's image (a horizontal step d moves the image
// by at least f d h / r^2 px at height h and distance r), or an empty Rect when the face
// hides nothing for sure (the eye not above it, or the face reaching the near plane).
Rect occluder(const Visual& box, const CameraSpec& camera, const Eigen::Isometry3d& view,
              const Eigen::Vector3d& eye);

// The shadow of `shade` (a face seen from `eye` above it) in the plane z.
Rect shadow_at(const Rect& shade, const Eigen::Vector3d& eye, double z);

// Whether every corner of the box [lo, hi] lies below `shade` and inside its shadow.
bool in_shadow(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Rect& shade,
               const Eigen::Vector3d& eye);

// The world-axis-aligned box around the visual: its lowest and highest corners.
std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds(const Visual& visual);

// Whether the box [lo, hi] (world) lies wholly outside the camera's view: all its corners
// behind the near plane or beyond one side plane through the outer pixel edges.
bool outside_view(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const CameraSpec& camera,
                  const Eigen::Isometry3d& view);

// A colour as GL gets it: one byte per channel.
std::array<GLubyte, 4> to_bytes(const Rgba& rgba);

// The cleared colour, as the image gets it.
Eigen::Vector3d background_bytes();

// Whether a pixel of the convex hull of corners[0, n) (channels 0-255, before rounding) can
// be one `rule` calls coloured. For each colour the rule is three linear tests on the pixel
// (bright enough, beating each other channel); a pixel passing all three needs each to pass
// at some corner, with a unit of slack for the rounding to bytes.
bool hull_may_be_coloured(const Eigen::Vector3d* corners, int n, const ColourRule& rule);

// Whether a visual of colour `bytes` can show a pixel `rule` calls coloured. Lit by the
// ambient and the two diffuse lights (all grey), a vertex gets min(255, m s) per channel for a
// light factor s between the ambient's and the sum of all three; a triangle interpolates its
// vertices. So every pixel lies in the convex hull of the curve s -> min(255, m s), whose
// corners are its two ends and the factors at which a channel saturates.
bool may_show_coloured(const std::array<GLubyte, 4>& bytes, const ColourRule& rule);

// Pixels [x0, x1) x [y0, y1) (GL's window rows are the image's rows, top first).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return !(x0 < x1 && y0 < y1); }
  bool meets(const PixelBox& o) const {
    return !empty() && !o.empty() && x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
  void add(const PixelBox& o) {
    if (o.empty()) return;
    if (empty()) {
      *this = o;
      return;
    }
    x0 = std::min(x0, o.x0), y0 = std::min(y0, o.y0), x1 = std::max(x1, o.x1),
    y1 = std::max(y1, o.y1);
  }
};

// The pixels that anything inside the world box [lo, hi] can cover: the image box of its
// corners' projections with a pixel to spare on each side, or the whole image when a
// corner lies before the near plane.
PixelBox image_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const CameraSpec& camera,
                   const Eigen::Isometry3d& view);

}  // namespace hebbsim::gl
