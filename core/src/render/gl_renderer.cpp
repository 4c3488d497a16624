// libhebbsim_gl: the renderer's backend (render/renderer.hpp), loaded on first use.
//
// Fixed-function OpenGL in one OSMesa context (gallium: llvmpipe, or softpipe without LLVM),
// drawing into one framebuffer object per image size. The projection is built from the
// pinhole intrinsics so that a camera point (X, Y, Z) lands on pixel
// (fx X/Z + cx, fy Y/Z + cy), pixel centres at integer coordinates (the OpenCV convention),
// and so that GL's first framebuffer row is the image's top row: glReadPixels then fills
// hebbsim::Image in order, without a flip.
//
// Speed: llvmpipe pays a fixed cost per draw call and about 0.1 us per triangle, so the
// whole scene is one draw, visuals outside the view or hidden under a box's top (the table's)
// are skipped, and round shapes get only the slices their image size needs. Unit meshes are
// transformed into world coordinates on the CPU, into buffers reused from frame to frame; GL lights
// them with the view as its modelview. For a reader of coloured pixels only (the pixel
// counters), only the image box of what can show such a pixel is drawn (scissored).
#include "render/renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <immintrin.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace hebbsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNear = 0.01;  // m
constexpr double kFar = 50.0;   // m
// cos of the angle past edge-on from which a triangle surely faces away from the camera.
constexpr double kBackFaceMargin = 1e-3;
// Occlusion under a box's top face: how far (px) inside the face's image a hidden visual must
// project, so that rasterisation rounding never lets it show; and how far (m) below the face
// it must lie, so that the depth test never hesitates between the two.
constexpr double kOcclusionMarginPx = 2.0;
constexpr double kOcclusionGap = 0.01;
// Round primitives come in levels of detail: slices around the axis (multiples of 4, so
// that the outline reaches the extremes along both image axes), half as many stacks.
constexpr int kLevels = 5;
constexpr int kSlicesOfLevel[kLevels] = {8, 12, 16, 24, 32};
// The largest image radius (px) each level draws with an outline error under 0.75 px:
// r (1 - cos(pi / n)) < 0.75.
constexpr double kMaxRadiusOfLevel[kLevels] = {9.8, 22, 39, 87};

// Neutral grey: classified as no colour by any dominance rule.
constexpr GLfloat kBackground[4] = {0.62f, 0.62f, 0.64f, 1.0f};
// Ambient plus two diffuse lights (no specular, so colours stay flat and classifiable):
// a world light from above and behind the robot, and a weak headlight so that any face the
// camera sees is lit. Their sum saturates only on faces lit by both.
constexpr GLfloat kAmbient[4] = {0.38f, 0.38f, 0.38f, 1.0f};
constexpr GLfloat kSunDiffuse[4] = {0.50f, 0.50f, 0.50f, 1.0f};
constexpr GLfloat kHeadDiffuse[4] = {0.22f, 0.22f, 0.22f, 1.0f};
// World frame: x backward, y right, z up; w = 0: the direction towards the light.
constexpr GLfloat kSunDirection[4] = {0.35f, -0.25f, 1.0f, 0.0f};
// Camera frame: the camera looks along +z, so its light comes from -z.
constexpr GLfloat kHeadDirection[4] = {0.0f, 0.0f, -1.0f, 0.0f};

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

Mesh unit_cube() {  // [-0.5, 0.5]^3
  // Corner index bits: 1 = +x, 2 = +y, 4 = +z.
  static const int faces[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3},
                                  {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
  static const double normals[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                       {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  Mesh mesh;
  for (int f = 0; f < 6; ++f) {
    GLuint v[4];
    for (int i = 0; i < 4; ++i) {
      const int c = faces[f][i];
      v[i] = mesh.add({(c & 1) ? 0.5 : -0.5, (c & 2) ? 0.5 : -0.5, (c & 4) ? 0.5 : -0.5},
                      {normals[f][0], normals[f][1], normals[f][2]});
    }
    mesh.quad(v[0], v[1], v[2], v[3]);
  }
  return mesh;
}

// The unit sphere between polar angles theta0 < theta1 (0 = +z), as a grid of
// (stacks + 1) rings of slices + 1 vertices.
Mesh unit_sphere_band(double theta0, double theta1, int slices, int stacks) {
  Mesh mesh;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = theta0 + (theta1 - theta0) * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2 * kPi * j / slices;
      const Eigen::Vector3d p(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      mesh.add(p, p);
    }
  }
  const GLuint ring = slices + 1;
  for (GLuint i = 0; i < static_cast<GLuint>(stacks); ++i)
    for (GLuint j = 0; j < static_cast<GLuint>(slices); ++j)
      mesh.quad(i * ring + j, (i + 1) * ring + j, (i + 1) * ring + j + 1, i * ring + j + 1);
  return mesh;
}

// Radius 1, z in [-0.5, 0.5]; with flat caps when `caps`.
Mesh unit_cylinder(int slices, bool caps) {
  Mesh mesh;
  const Eigen::Vector3d up(0, 0, 0.5);
  for (int j = 0; j <= slices; ++j) {  // side: pairs (top, bottom)
    const double phi = 2 * kPi * j / slices;
    const Eigen::Vector3d a(std::cos(phi), std::sin(phi), 0);
    mesh.add(a + up, a);
    mesh.add(a - up, a);
  }
  for (GLuint j = 0; j < static_cast<GLuint>(slices); ++j)
    mesh.quad(2 * j, 2 * j + 1, 2 * j + 3, 2 * j + 2);
  if (!caps) return mesh;
  for (int side : {1, -1}) {
    const Eigen::Vector3d normal(0, 0, side);
    const GLuint centre = mesh.add(up * side, normal);
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2 * kPi * j / slices;
      mesh.add(Eigen::Vector3d(std::cos(phi), std::sin(phi), 0) + up * side, normal);
    }
    for (GLuint j = 0; j < static_cast<GLuint>(slices); ++j) {
      if (side > 0)
        mesh.triangles.insert(mesh.triangles.end(), {centre, centre + 1 + j, centre + 2 + j});
      else
        mesh.triangles.insert(mesh.triangles.end(), {centre, centre + 2 + j, centre + 1 + j});
    }
  }
  return mesh;
}

// Column-major 4x4 of an isometry, for glLoadMatrixd.
void load_isometry(const Eigen::Isometry3d& pose, GLdouble out[16]) {
  const Eigen::Matrix4d m = pose.matrix();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[4 * c + r] = m(r, c);
}

struct RoundMeshes {
  Mesh sphere, cylinder, tube, top_half, bottom_half;
  explicit RoundMeshes(int slices)
      : sphere(unit_sphere_band(0, kPi, slices, slices / 2)),
        cylinder(unit_cylinder(slices, true)),
        tube(unit_cylinder(slices, false)),
        top_half(unit_sphere_band(0, kPi / 2, slices, slices / 4)),
        bottom_half(unit_sphere_band(kPi / 2, kPi, slices, slices / 4)) {}
};

// Radius of a sphere around the visual's origin that holds it.
double bounding_radius(const Visual& visual) {
  const Eigen::Vector3d& s = visual.size;
  switch (visual.shape) {
    case Shape::Box:
      return 0.5 * s.norm();
    case Shape::Sphere:
      return s.x();
    case Shape::Cylinder:
      return std::hypot(s.x(), 0.5 * s.z());
    case Shape::Capsule:
      return s.x() + 0.5 * s.z();
  }
  return s.norm();
}

// Whether a world point lies inside the (convex) visual. From inside, every face of a
// convex shape faces away and is culled, so such a visual cannot be seen.
bool contains(const Visual& visual, const Eigen::Vector3d& point) {
  const Eigen::Vector3d p = visual.pose.inverse() * point;
  const Eigen::Vector3d& s = visual.size;
  switch (visual.shape) {
    case Shape::Box:
      return (p.cwiseAbs().array() < 0.5 * s.array()).all();
    case Shape::Sphere:
      return p.norm() < s.x();
    case Shape::Cylinder:
      return std::abs(p.z()) < 0.5 * s.z() && std::hypot(p.x(), p.y()) < s.x();
    case Shape::Capsule: {
      const double along = std::clamp(p.z(), -0.5 * s.z(), 0.5 * s.z());
      return (p - Eigen::Vector3d(0, 0, along)).norm() < s.x();
    }
  }
  return false;
}

// The view's four side planes, through the outer pixel edges (u = -0.5, u = width - 0.5, ...),
// as their slopes x/z (left, right) and y/z (top, bottom) in camera coordinates.
struct SidePlanes {
  double left, right, top, bottom;
};
SidePlanes side_planes(const CameraSpec& camera) {
  return {(-0.5 - camera.cx) / camera.fx, (camera.width - 0.5 - camera.cx) / camera.fx,
          (-0.5 - camera.cy) / camera.fy, (camera.height - 0.5 - camera.cy) / camera.fy};
}

// An axis-aligned rectangle in the world plane z = `z`.
struct Rect {
  double z = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool empty() const { return !(x0 < x1 && y0 < y1); }
  double area() const { return empty() ? 0 : (x1 - x0) * (y1 - y0); }
};

bool upright_box(const Visual& visual) {
  return visual.shape == Shape::Box && visual.pose.linear() == Eigen::Matrix3d::Identity();
}

Rect top_face(const Visual& box) {
  const Eigen::Vector3d c = box.pose.translation(), h = 0.5 * box.size;
  return {c.z() + h.z(), c.x() - h.x(), c.x() + h.x(), c.y() - h.y(), c.y() + h.y()};
}

// The top face of an upright box, seen from above, hides everything behind it: the part of
// a lower plane inside the face's shadow cast from the eye, and any visual whose bounding
// box lies wholly in that shadow. Returns the face shrunk so that what projects into it is
// at least kOcclusionMarginPx inside the face's image (a horizontal step d moves the image
// by at least f d h / r^2 px at height h and distance r), or an empty Rect when the face
// hides nothing for sure (the eye not above it, or the face reaching the near plane).
Rect occluder(const Visual& box, const CameraSpec& camera, const Eigen::Isometry3d& view,
              const Eigen::Vector3d& eye) {
  const Rect face = top_face(box);
  const double height = eye.z() - face.z;
  if (!(height > kOcclusionGap)) return {};
  double farthest = 0;
  for (double x : {face.x0, face.x1})
    for (double y : {face.y0, face.y1}) {
      const Eigen::Vector3d corner(x, y, face.z);
      if ((view * corner).z() < 2 * kNear) return {};
      farthest = std::max(farthest, (corner - eye).norm());
    }
  const double margin =
      kOcclusionMarginPx * farthest * farthest / (std::min(camera.fx, camera.fy) * height);
  return {face.z, face.x0 + margin, face.x1 - margin, face.y0 + margin, face.y1 - margin};
}

// The shadow of `shade` (a face seen from `eye` above it) in the plane z.
Rect shadow_at(const Rect& shade, const Eigen::Vector3d& eye, double z) {
  const double k = (eye.z() - z) / (eye.z() - shade.z);
  return {z, eye.x() + k * (shade.x0 - eye.x()), eye.x() + k * (shade.x1 - eye.x()),
          eye.y() + k * (shade.y0 - eye.y()), eye.y() + k * (shade.y1 - eye.y())};
}

// Whether every corner of the box [lo, hi] lies below `shade` and inside its shadow.
bool in_shadow(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Rect& shade,
               const Eigen::Vector3d& eye) {
  if (shade.empty() || !(hi.z() < shade.z - kOcclusionGap)) return false;
  for (double z : {lo.z(), hi.z()}) {
    const Rect s = shadow_at(shade, eye, z);
    if (!(lo.x() > s.x0 && hi.x() < s.x1 && lo.y() > s.y0 && hi.y() < s.y1)) return false;
  }
  return true;
}

// The world-axis-aligned box around the visual: its lowest and highest corners.
std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds(const Visual& visual) {
  const Eigen::Vector3d c = visual.pose.translation(), &s = visual.size;
  const Eigen::Vector3d axis = visual.pose.linear().col(2).cwiseAbs();  // round shapes' axis
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (visual.shape) {
    case Shape::Box:
      half = 0.5 * (visual.pose.linear().cwiseAbs() * s);
      break;
    case Shape::Sphere:
      half = Eigen::Vector3d::Constant(s.x());
      break;
    case Shape::Cylinder:  // the caps' discs, each across sqrt(1 - a_i^2) of the radius
      half = 0.5 * s.z() * axis +
             s.x() * (Eigen::Vector3d::Ones() - axis.cwiseAbs2()).cwiseMax(0).cwiseSqrt();
      break;
    case Shape::Capsule:
      half = 0.5 * s.z() * axis + Eigen::Vector3d::Constant(s.x());
      break;
  }
  return {c - half, c + half};
}

// The +z face of the unit cube with a hole (unit coordinates x0 < x1, y0 < y1, inside the
// face): four trapezoids between the face's corners and the hole's. The face's own edges
// stay whole, so it covers the same pixels as undivided, less the hole.
Mesh unit_top_with_hole(double x0, double x1, double y0, double y1) {
  Mesh mesh;
  const Eigen::Vector3d up(0, 0, 1);
  const double outer[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  const double inner[4][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (const auto& p : outer) mesh.add({p[0], p[1], 0.5}, up);
  for (const auto& p : inner) mesh.add({p[0], p[1], 0.5}, up);
  for (GLuint i = 0; i < 4; ++i) {
    const GLuint next = (i + 1) % 4;
    mesh.triangles.insert(mesh.triangles.end(), {i, next, 4 + next, i, 4 + next, 4 + i});
  }
  return mesh;
}

// Corner k of the box [lo, hi]: bits 0, 1, 2 of k pick the high side in x, y, z.
Eigen::Vector3d corner(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int k) {
  return {k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z()};
}

// Whether the box [lo, hi] (world) lies wholly outside the camera's view: all its corners
// behind the near plane or beyond one side plane through the outer pixel edges.
bool outside_view(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const CameraSpec& camera,
                  const Eigen::Isometry3d& view) {
  const auto [left, right, top, bottom] = side_planes(camera);
  int outside[5] = {};  // corners beyond: near, left, right, top, bottom
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c = view * corner(lo, hi, k);
    outside[0] += c.z() < kNear;
    outside[1] += c.x() < left * c.z();
    outside[2] += c.x() > right * c.z();
    outside[3] += c.y() < top * c.z();
    outside[4] += c.y() > bottom * c.z();
  }
  return std::find(std::begin(outside), std::end(outside), 8) != std::end(outside);
}

// A colour as GL gets it: one byte per channel.
std::array<GLubyte, 4> to_bytes(const Rgba& rgba) {
  std::array<GLubyte, 4> bytes;
  for (int i = 0; i < 4; ++i)
    bytes[i] = static_cast<GLubyte>(std::lround(std::clamp(rgba[i], 0.0f, 1.0f) * 255));
  return bytes;
}

// The cleared colour, as the image gets it.
Eigen::Vector3d background_bytes() {
  const std::array<GLubyte, 4> b = to_bytes({kBackground[0], kBackground[1], kBackground[2], 1});
  return {double(b[0]), double(b[1]), double(b[2])};
}

// Whether a pixel of the convex hull of corners[0, n) (channels 0-255, before rounding) can
// be one `rule` calls coloured. For each colour the rule is three linear tests on the pixel
// (bright enough, beating each other channel); a pixel passing all three needs each to pass
// at some corner, with a unit of slack for the rounding to bytes.
bool hull_may_be_coloured(const Eigen::Vector3d* corners, int n, const ColourRule& rule) {
  const int dominance_64 = rule.dominance_64();
  for (int c = 0; c < 3; ++c) {
    bool bright = false, beats[3] = {false, false, false};
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector3d& p = corners[k];
      bright |= p[c] + 1 >= rule.min_value;
      for (int o = 0; o < 3; ++o) beats[o] |= 64 * (p[c] + 1) > dominance_64 * (p[o] - 1);
    }
    if (bright && beats[(c + 1) % 3] && beats[(c + 2) % 3]) return true;
  }
  return false;
}

// Whether a visual of colour `bytes` can show a pixel `rule` calls coloured. Lit by the
// ambient and the two diffuse lights (all grey), a vertex gets min(255, m s) per channel for a
// light factor s between the ambient's and the sum of all three; a triangle interpolates its
// vertices. So every pixel lies in the convex hull of the curve s -> min(255, m s), whose
// corners are its two ends and the factors at which a channel saturates.
bool may_show_coloured(const std::array<GLubyte, 4>& bytes, const ColourRule& rule) {
  const double least = kAmbient[0], most = kAmbient[0] + kSunDiffuse[0] + kHeadDiffuse[0];
  double factors[5] = {least, most};
  int n = 2;
  for (int k = 0; k < 3; ++k)
    if (bytes[k] > 0 && 255.0 / bytes[k] > least && 255.0 / bytes[k] < most)
      factors[n++] = 255.0 / bytes[k];
  Eigen::Vector3d corners[5];
  for (int k = 0; k < n; ++k)
    corners[k] = (factors[k] * Eigen::Vector3d(bytes[0], bytes[1], bytes[2]))
                     .cwiseMin(Eigen::Vector3d::Constant(255));
  return hull_may_be_coloured(corners, n, rule);
}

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
                   const Eigen::Isometry3d& view) {
  const PixelBox whole{0, 0, camera.width, camera.height};
  double u0 = HUGE_VAL, u1 = -HUGE_VAL, v0 = HUGE_VAL, v1 = -HUGE_VAL;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c = view * corner(lo, hi, k);
    if (c.z() < kNear) return whole;
    const double u = camera.fx * c.x() / c.z() + camera.cx,
                 v = camera.fy * c.y() / c.z() + camera.cy;
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  // A pixel's centre is at integer coordinates: pixels ceil(u0) to floor(u1) can be covered.
  const auto clamp = [](double x, int n) {
    return static_cast<int>(std::clamp(x, 0.0, double(n)));
  };
  return {clamp(std::floor(u0) - 1, camera.width), clamp(std::floor(v0) - 1, camera.height),
          clamp(std::ceil(u1) + 2, camera.width), clamp(std::ceil(v1) + 2, camera.height)};
}

// Drops the alpha bytes. SSSE3 shuffles four pixels at a time where the CPU has it (chosen at
// run time, so one binary runs on any x86-64); else four-byte copies that overlap.
#if defined(__GNUC__) && defined(__x86_64__)
[[gnu::target("ssse3")]] void rgba_to_rgb_ssse3(const std::uint8_t* from, std::uint8_t* to,
                                                size_t pixels) {
  const __m128i pick = _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
  size_t i = 0;
  for (; i + 6 <= pixels; i += 4)  // each store writes 16 bytes, 4 of them the next pixels'
    _mm_storeu_si128(
        reinterpret_cast<__m128i*>(to + 3 * i),
        _mm_shuffle_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(from + 4 * i)), pick));
  for (; i < pixels; ++i) std::memcpy(to + 3 * i, from + 4 * i, 3);
}
#endif

void rgba_to_rgb(const std::uint8_t* from, std::uint8_t* to, size_t pixels) {
#if defined(__GNUC__) && defined(__x86_64__)
  static const bool ssse3 = __builtin_cpu_supports("ssse3");
  if (ssse3) return rgba_to_rgb_ssse3(from, to, pixels);
#endif
  if (pixels == 0) return;
  for (size_t i = 0; i + 1 < pixels; ++i) std::memcpy(to + 3 * i, from + 4 * i, 4);
  std::memcpy(to + 3 * (pixels - 1), from + 4 * (pixels - 1), 3);
}

struct Target {
  GLuint framebuffer = 0;
  GLuint colour = 0;
  GLuint depth = 0;
};

}  // namespace

class GlRenderer : public RendererBackend {
 public:
  OSMesaContext context = nullptr;
  unsigned char dummy[4 * 4 * 4] = {};  // the default framebuffer is never drawn into
  const Mesh cube = unit_cube();
  std::vector<RoundMeshes> levels;
  // The frame's triangles in world coordinates (reused: no allocation once warm).
  std::vector<GLfloat> positions, normals;
  std::vector<GLubyte> colours;
  std::vector<GLuint> triangles;
  std::vector<Eigen::Vector3d> world;  // one mesh's vertices, world frame
  Eigen::Vector3d eye;                 // the camera's position, world frame
  std::vector<Rect> occluders;         // this frame's shrunk box tops (occluder())
  // Per visual of the frame's scene: its bounds and whether an occluder hides it whole.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> bounds_of;
  std::vector<char> hidden;
  std::vector<PixelBox> boxes;  // their image boxes, when only coloured pixels are asked for
  const Mesh cube_sides = [] {  // the unit cube without its +z face (face 4)
    Mesh m = unit_cube();
    m.triangles.erase(m.triangles.begin() + 4 * 6, m.triangles.begin() + 5 * 6);
    return m;
  }();
  std::map<std::pair<int, int>, Target> targets;
  // Per camera name: its last image, and where it may hold more than background (the rest
  // need not be read back again while nothing is drawn there).
  struct Frame {
    Image image;
    PixelBox drawn;
  };
  std::map<std::string, Frame> frames;
  std::vector<std::uint8_t> rgba;  // read back as RGBA: Mesa's RGB path is far slower

  GlRenderer() {
    // llvmpipe rasterises in the calling thread unless the user chose otherwise: the eye
    // image is small, so worker threads cost more in hand-offs than they gain, the
    // simulation is meant to run on one core, and a fixed thread count keeps the pixels
    // deterministic. Read once, when the first context is created in the process.
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    for (int slices : kSlicesOfLevel) levels.emplace_back(slices);
    // RGBA colour, a depth buffer, the compatibility profile for fixed-function GL.
    // clang-format off
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                              OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0,
                              OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    // clang-format on
    context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context) throw std::runtime_error("OSMesa: could not create an off-screen GL context");
    make_current();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CW);  // the projection flips y, which flips the winding on screen
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, kAmbient);
    const GLfloat black[4] = {0, 0, 0, 1};
    for (GLenum light : {GL_LIGHT0, GL_LIGHT1}) {
      glEnable(light);
      glLightfv(light, GL_AMBIENT, black);
      glLightfv(light, GL_SPECULAR, black);
    }
    glLightfv(GL_LIGHT0, GL_DIFFUSE, kSunDiffuse);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, kHeadDiffuse);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glMaterialfv(GL_FRONT, GL_SPECULAR, black);
    glClearColor(kBackground[0], kBackground[1], kBackground[2], kBackground[3]);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    if (glGetError() != GL_NO_ERROR)
      throw std::runtime_error("OpenGL: setting up the renderer failed");
  }

  ~GlRenderer() override {
    if (!context) return;
    make_current();
    for (auto& [size, target] : targets) {
      glDeleteFramebuffers(1, &target.framebuffer);
      glDeleteRenderbuffers(1, &target.colour);
      glDeleteRenderbuffers(1, &target.depth);
    }
    OSMesaDestroyContext(context);
  }

  void make_current() {
    if (OSMesaGetCurrentContext() == context) return;
    if (!OSMesaMakeCurrent(context, dummy, GL_UNSIGNED_BYTE, 4, 4))
      throw std::runtime_error("OSMesa: could not make the context current");
  }

  void bind_target(int width, int height) {
    auto [it, fresh] = targets.try_emplace({width, height});
    Target& target = it->second;
    if (fresh) {
      glGenFramebuffers(1, &target.framebuffer);
      glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
      glGenRenderbuffers(1, &target.colour);
      glBindRenderbuffer(GL_RENDERBUFFER, target.colour);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                target.colour);
      glGenRenderbuffers(1, &target.depth);
      glBindRenderbuffer(GL_RENDERBUFFER, target.depth);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, target.depth);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("OpenGL: incomplete framebuffer for " + std::to_string(width) +
                                 "x" + std::to_string(height));
    } else {
      glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    }
    glViewport(0, 0, width, height);
  }

  // Camera coordinates (x right, y down, z forward) to clip coordinates; see the top.
  static void load_projection(const CameraSpec& camera) {
    const double w = camera.width, h = camera.height;
    GLdouble p[16] = {};  // column-major
    p[0] = 2 * camera.fx / w;
    p[8] = (2 * camera.cx + 1 - w) / w;
    p[5] = 2 * camera.fy / h;
    p[9] = (2 * camera.cy + 1 - h) / h;
    p[10] = (kFar + kNear) / (kFar - kNear);
    p[14] = -2 * kFar * kNear / (kFar - kNear);
    p[11] = 1;
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(p);
    glMatrixMode(GL_MODELVIEW);
  }

  // Appends `mesh` under x -> pose * (scale .* x + offset); normals by the inverse
  // transpose, renormalised (scales may differ per axis). Triangles clearly facing away
  // from the camera are left out: GL would cull them (the margin keeps the nearly edge-on
  // ones, whose side float rounding decides, for GL), so the pixels are the same and GL
  // shades fewer vertices.
  void append(const Mesh& mesh, const Eigen::Isometry3d& pose, const Eigen::Vector3d& scale,
              const Eigen::Vector3d& offset, const std::array<GLubyte, 4>& rgba) {
    const Eigen::Matrix3d linear = pose.linear() * scale.asDiagonal();
    const Eigen::Vector3d translation = pose * offset;
    // (A zero extent, a flat box, keeps finite normals.)
    const Eigen::Matrix3d normal_map =
        pose.linear() * scale.cwiseMax(1e-12).cwiseInverse().asDiagonal();
    const size_t base = positions.size() / 3, n = mesh.positions.size();
    world.resize(n);
    positions.resize(3 * (base + n));
    normals.resize(3 * (base + n));
    colours.resize(4 * (base + n));
    for (size_t i = 0; i < n; ++i) {
      world[i] = linear * mesh.positions[i] + translation;
      const Eigen::Vector3d normal = (normal_map * mesh.normals[i]).normalized();
      for (int k = 0; k < 3; ++k) {
        positions[3 * (base + i) + k] = static_cast<GLfloat>(world[i][k]);
        normals[3 * (base + i) + k] = static_cast<GLfloat>(normal[k]);
      }
      std::copy(rgba.begin(), rgba.end(), &colours[4 * (base + i)]);
    }
    for (size_t t = 0; t < mesh.triangles.size(); t += 3) {
      const Eigen::Vector3d& a = world[mesh.triangles[t]];
      const Eigen::Vector3d to_eye = eye - a;
      const Eigen::Vector3d face =
          (world[mesh.triangles[t + 1]] - a).cross(world[mesh.triangles[t + 2]] - a);
      const double facing = face.dot(to_eye);  // the test below, squared: no roots
      if (facing < 0 && facing * facing > kBackFaceMargin * kBackFaceMargin * face.squaredNorm() *
                                              to_eye.squaredNorm())
        continue;
      for (int k = 0; k < 3; ++k)
        triangles.push_back(static_cast<GLuint>(base) + mesh.triangles[t + k]);
    }
  }

  // Adds the visual unless it lies outside the camera's view or around the camera (an eye
  // ball); round shapes with as many slices as their size in the image needs. `view` maps
  // world to camera coordinates.
  void add(const std::vector<Visual>& scene, size_t index, const CameraSpec& camera,
           const Eigen::Isometry3d& view, const Eigen::Vector3d& camera_position) {
    const Visual& visual = scene[index];
    const double radius = bounding_radius(visual);
    const Eigen::Vector3d c = view * visual.pose.translation();
    if (c.z() + radius < kNear) return;
    if (c.norm() < radius && contains(visual, camera_position)) return;
    const auto [left, right, top, bottom] = side_planes(camera);
    if ((c.x() - left * c.z()) < -radius * std::hypot(1.0, left) ||
        (right * c.z() - c.x()) < -radius * std::hypot(1.0, right) ||
        (c.y() - top * c.z()) < -radius * std::hypot(1.0, top) ||
        (bottom * c.z() - c.y()) < -radius * std::hypot(1.0, bottom))
      return;
    if (hidden[index]) return;
    // The round cross-section's radius in the image, at the visual's nearest possible depth.
    const double round_radius = visual.shape == Shape::Box ? 0 : visual.size.x();
    const double image_radius =
        std::max(camera.fx, camera.fy) * round_radius / std::max(c.z() - radius, kNear);
    int level = 0;
    while (level < kLevels - 1 && image_radius > kMaxRadiusOfLevel[level]) ++level;
    const RoundMeshes& round = levels[level];

    const std::array<GLubyte, 4> rgba = to_bytes(visual.rgba);
    const Eigen::Vector3d& s = visual.size;
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    switch (visual.shape) {
      case Shape::Box:
        if (upright_box(visual))
          append_upright_box(scene, index, camera, view, rgba);
        else
          append(cube, visual.pose, s, zero, rgba);
        break;
      case Shape::Sphere:
        append(round.sphere, visual.pose, Eigen::Vector3d::Constant(s.x()), zero, rgba);
        break;
      case Shape::Cylinder:
        append(round.cylinder, visual.pose, {s.x(), s.x(), s.z()}, zero, rgba);
        break;
      case Shape::Capsule:
        append(round.tube, visual.pose, {s.x(), s.x(), s.z()}, zero, rgba);
        append(round.top_half, visual.pose, Eigen::Vector3d::Constant(s.x()), {0, 0, s.z() / 2},
               rgba);
        append(round.bottom_half, visual.pose, Eigen::Vector3d::Constant(s.x()), {0, 0, -s.z() / 2},
               rgba);
        break;
    }
  }

  // An upright box, less the part of its top in the shadow of the occluder that hides most
  // of it (a floor under a table: those pixels would only lose the depth test). Only when
  // every other visual touching the top is hidden whole: the divided top's depths may differ
  // from the undivided one's in the last bit, which would decide where something meets it.
  void append_upright_box(const std::vector<Visual>& scene, size_t index, const CameraSpec& camera,
                          const Eigen::Isometry3d& view, const std::array<GLubyte, 4>& rgba) {
    const Visual& box = scene[index];
    const Rect face = top_face(box);
    Rect hole;
    for (const Rect& shade : occluders) {
      if (!(face.z < shade.z - kOcclusionGap)) continue;
      const Rect s = shadow_at(shade, eye, face.z);
      const Rect cut{face.z, std::max(s.x0, face.x0), std::min(s.x1, face.x1),
                     std::max(s.y0, face.y0), std::min(s.y1, face.y1)};
      if (cut.area() > hole.area()) hole = cut;
    }
    for (size_t i = 0; i < scene.size() && !hole.empty(); ++i) {
      if (i == index || hidden[i]) continue;
      // Where the visual's bounds meet the top's plane, if they do.
      const Eigen::Vector3d lo(std::max(bounds_of[i].first.x(), face.x0),
                               std::max(bounds_of[i].first.y(), face.y0),
                               std::max(bounds_of[i].first.z(), face.z - kOcclusionGap));
      const Eigen::Vector3d hi(std::min(bounds_of[i].second.x(), face.x1),
                               std::min(bounds_of[i].second.y(), face.y1),
                               std::min(bounds_of[i].second.z(), face.z + kOcclusionGap));
      if (!(lo.array() < hi.array()).all()) continue;
      const bool in_hole =
          lo.x() > hole.x0 && hi.x() < hole.x1 && lo.y() > hole.y0 && hi.y() < hole.y1;
      if (!in_hole && !outside_view(lo, hi, camera, view)) hole = {};
    }
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero(), c = box.pose.translation();
    // The hole in unit coordinates, strictly inside the face.
    constexpr double kInside = 0.5 - 1e-6;
    const double x0 = std::max((hole.x0 - c.x()) / box.size.x(), -kInside),
                 x1 = std::min((hole.x1 - c.x()) / box.size.x(), kInside),
                 y0 = std::max((hole.y0 - c.y()) / box.size.y(), -kInside),
                 y1 = std::min((hole.y1 - c.y()) / box.size.y(), kInside);
    if (hole.empty() || !(x0 < x1 && y0 < y1)) {
      append(cube, box.pose, box.size, zero, rgba);
      return;
    }
    append(cube_sides, box.pose, box.size, zero, rgba);
    append(unit_top_with_hole(x0, x1, y0, y1), box.pose, box.size, zero, rgba);
  }
  const Image& render(const std::vector<Visual>& scene, const CameraSpec& camera,
                      const Eigen::Isometry3d& camera_pose,
                      const ColourRule* only_coloured) override;
  void skip_hidden(bool on) override { skipping_hidden = on; }
  std::size_t triangles_drawn() const override { return triangles.size() / 3; }
  bool skipping_hidden = true;
};

const Image& GlRenderer::render(const std::vector<Visual>& scene, const CameraSpec& camera,
                                const Eigen::Isometry3d& camera_pose,
                                const ColourRule* only_coloured) {
  if (camera.width <= 0 || camera.height <= 0 || camera.fx <= 0 || camera.fy <= 0)
    throw std::invalid_argument("camera '" + camera.name + "': bad size or focal length");
  GlRenderer& r = *this;
  r.make_current();
  r.bind_target(camera.width, camera.height);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  load_projection(camera);

  glLoadIdentity();
  glLightfv(GL_LIGHT1, GL_POSITION, kHeadDirection);  // fixed in the camera frame
  const Eigen::Isometry3d view = camera_pose.inverse();
  GLdouble view_matrix[16];
  load_isometry(view, view_matrix);
  glLoadMatrixd(view_matrix);
  glLightfv(GL_LIGHT0, GL_POSITION, kSunDirection);  // fixed in the world frame

  r.positions.clear();
  r.normals.clear();
  r.colours.clear();
  r.triangles.clear();
  r.eye = camera_pose.translation();
  r.occluders.clear();
  for (const Visual& visual : scene) {
    if (!r.skipping_hidden || !upright_box(visual)) continue;
    const Rect shade = occluder(visual, camera, view, r.eye);
    if (!shade.empty()) r.occluders.push_back(shade);
  }
  r.bounds_of.clear();
  r.hidden.assign(scene.size(), 0);
  for (size_t i = 0; i < scene.size(); ++i) {
    r.bounds_of.push_back(bounds(scene[i]));
    for (const Rect& shade : r.occluders)
      if (in_shadow(r.bounds_of[i].first, r.bounds_of[i].second, shade, r.eye)) r.hidden[i] = 1;
  }
  // For a reader of coloured pixels, only the part of the image where a visual that can show
  // one lies is drawn (scissored; what lies wholly outside it is left out), the rest stays
  // background, which must be uncoloured for it.
  const Eigen::Vector3d background = background_bytes();
  const bool focused = only_coloured && !hull_may_be_coloured(&background, 1, *only_coloured);
  PixelBox focus;
  r.boxes.clear();
  if (focused)
    for (size_t i = 0; i < scene.size(); ++i) {
      const auto& [lo, hi] = r.bounds_of[i];
      r.boxes.push_back(image_box(lo, hi, camera, view));
      if (!r.hidden[i] && may_show_coloured(to_bytes(scene[i].rgba), *only_coloured) &&
          !outside_view(lo, hi, camera, view))
        focus.add(r.boxes[i]);
    }
  for (size_t i = 0; i < scene.size(); ++i)
    if (!focused || r.boxes[i].meets(focus))
      r.add(scene, i, camera, view, camera_pose.translation());
  if (focused) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(focus.x0, focus.y0, focus.x1 - focus.x0, focus.y1 - focus.y0);
  }
  if (!r.triangles.empty()) {
    glVertexPointer(3, GL_FLOAT, 0, r.positions.data());
    glNormalPointer(GL_FLOAT, 0, r.normals.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, r.colours.data());
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(r.triangles.size()), GL_UNSIGNED_INT,
                   r.triangles.data());
  }

  if (focused) glDisable(GL_SCISSOR_TEST);

  Frame& frame = r.frames[camera.name];
  Image& image = frame.image;
  const PixelBox whole{0, 0, camera.width, camera.height};
  if (image.width != camera.width || image.height != camera.height) {
    image.width = camera.width;
    image.height = camera.height;
    image.rgb.assign(3 * static_cast<size_t>(camera.width) * camera.height, 0);
    frame.drawn = whole;
  }
  // Read back the rows drawn into now and those still holding an earlier frame's drawing;
  // every other row is background in the image as on the screen.
  const PixelBox drawn = focused ? focus : whole;
  PixelBox read = drawn;
  read.add(frame.drawn);
  if (!read.empty()) {
    const size_t pixels = static_cast<size_t>(camera.width) * (read.y1 - read.y0);
    r.rgba.resize(4 * pixels);
    glReadPixels(0, read.y0, camera.width, read.y1 - read.y0, GL_RGBA, GL_UNSIGNED_BYTE,
                 r.rgba.data());
    rgba_to_rgb(r.rgba.data(), image.rgb.data() + 3 * static_cast<size_t>(camera.width) * read.y0,
                pixels);
  }
  frame.drawn = drawn;
  image.coloured_within =
      focused ? Image::Box{focus.x0, focus.y0, focus.x1, focus.y1} : Image::Box{};
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
    throw std::runtime_error("OpenGL error " + std::to_string(error) + " rendering camera '" +
                             camera.name + "'");
  return image;
}

}  // namespace hebbsim

extern "C" __attribute__((visibility("default"))) hebbsim::RendererBackend*
hebbsim_make_gl_renderer() {
  return new hebbsim::GlRenderer();
}
