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

#include "render/gl_geometry.hpp"

namespace hebbsim {
namespace {

using namespace gl;  // meshes and what the camera can see (gl_geometry.hpp)

constexpr double kFar = 50.0;  // m
// cos of the angle past edge-on from which a triangle surely faces away from the camera.
constexpr double kBackFaceMargin = 1e-3;
// Round primitives come in levels of detail: slices around the axis (multiples of 4, so
// that the outline reaches the extremes along both image axes), half as many stacks.
constexpr int kLevels = 5;
constexpr int kSlicesOfLevel[kLevels] = {8, 12, 16, 24, 32};
// The largest image radius (px) each level draws with an outline error under 0.75 px:
// r (1 - cos(pi / n)) < 0.75.
constexpr double kMaxRadiusOfLevel[kLevels] = {9.8, 22, 39, 87};
// World frame: x backward, y right, z up; w = 0: the direction towards the light.
constexpr GLfloat kSunDirection[4] = {0.35f, -0.25f, 1.0f, 0.0f};
// Camera frame: the camera looks along +z, so its light comes from -z.
constexpr GLfloat kHeadDirection[4] = {0.0f, 0.0f, -1.0f, 0.0f};

// Column-major 4x4 of an isometry, for glLoadMatrixd.
void load_isometry(const Eigen::Isometry3d& pose, GLdouble out[16]) {
  const Eigen::Matrix4d m = pose.matrix();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[4 * c + r] = m(r, c);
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
  // render()'s steps: the target cleared, the projection, view and lights loaded, the
  // triangle buffers emptied; the occluders and the visuals they hide whole (`hidden`); for a
  // reader of coloured pixels, the image box where `rule` may find one (each visual's image
  // box in `boxes`); the one draw call, scissored to `focus` if given; the image read back.
  void start_frame(const CameraSpec& camera, const Eigen::Isometry3d& view);
  void find_hidden(const std::vector<Visual>& scene, const CameraSpec& camera,
                   const Eigen::Isometry3d& view);
  PixelBox coloured_focus(const std::vector<Visual>& scene, const CameraSpec& camera,
                          const Eigen::Isometry3d& view, const ColourRule& rule);
  void draw(const PixelBox* focus);
  const Image& read_back(const CameraSpec& camera, const PixelBox* focus);
  void skip_hidden(bool on) override { skipping_hidden = on; }
  std::size_t triangles_drawn() const override { return triangles.size() / 3; }
  bool skipping_hidden = true;
};

void GlRenderer::start_frame(const CameraSpec& camera, const Eigen::Isometry3d& view) {
  make_current();
  bind_target(camera.width, camera.height);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  load_projection(camera);
  glLoadIdentity();
  glLightfv(GL_LIGHT1, GL_POSITION, kHeadDirection);  // fixed in the camera frame
  GLdouble view_matrix[16];
  load_isometry(view, view_matrix);
  glLoadMatrixd(view_matrix);
  glLightfv(GL_LIGHT0, GL_POSITION, kSunDirection);  // fixed in the world frame
  positions.clear();
  normals.clear();
  colours.clear();
  triangles.clear();
}

void GlRenderer::find_hidden(const std::vector<Visual>& scene, const CameraSpec& camera,
                             const Eigen::Isometry3d& view) {
  occluders.clear();
  for (const Visual& visual : scene) {
    if (!skipping_hidden || !upright_box(visual)) continue;
    const Rect shade = occluder(visual, camera, view, eye);
    if (!shade.empty()) occluders.push_back(shade);
  }
  bounds_of.clear();
  hidden.assign(scene.size(), 0);
  for (size_t i = 0; i < scene.size(); ++i) {
    bounds_of.push_back(bounds(scene[i]));
    for (const Rect& shade : occluders)
      if (in_shadow(bounds_of[i].first, bounds_of[i].second, shade, eye)) hidden[i] = 1;
  }
}

PixelBox GlRenderer::coloured_focus(const std::vector<Visual>& scene, const CameraSpec& camera,
                                    const Eigen::Isometry3d& view, const ColourRule& rule) {
  PixelBox focus;
  for (size_t i = 0; i < scene.size(); ++i) {
    const auto& [lo, hi] = bounds_of[i];
    boxes.push_back(image_box(lo, hi, camera, view));
    if (!hidden[i] && may_show_coloured(to_bytes(scene[i].rgba), rule) &&
        !outside_view(lo, hi, camera, view))
      focus.add(boxes[i]);
  }
  return focus;
}

void GlRenderer::draw(const PixelBox* focus) {
  if (focus) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(focus->x0, focus->y0, focus->x1 - focus->x0, focus->y1 - focus->y0);
  }
  if (!triangles.empty()) {
    glVertexPointer(3, GL_FLOAT, 0, positions.data());
    glNormalPointer(GL_FLOAT, 0, normals.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours.data());
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(triangles.size()), GL_UNSIGNED_INT,
                   triangles.data());
  }
  if (focus) glDisable(GL_SCISSOR_TEST);
}

const Image& GlRenderer::read_back(const CameraSpec& camera, const PixelBox* focus) {
  Frame& frame = frames[camera.name];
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
  const PixelBox drawn = focus ? *focus : whole;
  PixelBox read = drawn;
  read.add(frame.drawn);
  if (!read.empty()) {
    const size_t pixels = static_cast<size_t>(camera.width) * (read.y1 - read.y0);
    rgba.resize(4 * pixels);
    glReadPixels(0, read.y0, camera.width, read.y1 - read.y0, GL_RGBA, GL_UNSIGNED_BYTE,
                 rgba.data());
    rgba_to_rgb(rgba.data(), image.rgb.data() + 3 * static_cast<size_t>(camera.width) * read.y0,
                pixels);
  }
  frame.drawn = drawn;
  image.coloured_within =
      focus ? Image::Box{focus->x0, focus->y0, focus->x1, focus->y1} : Image::Box{};
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
    throw std::runtime_error("OpenGL error " + std::to_string(error) + " rendering camera '" +
                             camera.name + "'");
  return image;
}

const Image& GlRenderer::render(const std::vector<Visual>& scene, const CameraSpec& camera,
                                const Eigen::Isometry3d& camera_pose,
                                const ColourRule* only_coloured) {
  if (camera.width <= 0 || camera.height <= 0 || camera.fx <= 0 || camera.fy <= 0)
    throw std::invalid_argument("camera '" + camera.name + "': bad size or focal length");
  const Eigen::Isometry3d view = camera_pose.inverse();
  start_frame(camera, view);
  eye = camera_pose.translation();
  find_hidden(scene, camera, view);
  // For a reader of coloured pixels, only the part of the image where a visual that can show
  // one lies is drawn (scissored; what lies wholly outside it is left out), the rest stays
  // background, which must be uncoloured for it.
  const Eigen::Vector3d background = background_bytes();
  const bool focused = only_coloured && !hull_may_be_coloured(&background, 1, *only_coloured);
  boxes.clear();
  const PixelBox focus = focused ? coloured_focus(scene, camera, view, *only_coloured) : PixelBox{};
  for (size_t i = 0; i < scene.size(); ++i)
    if (!focused || boxes[i].meets(focus)) add(scene, i, camera, view, camera_pose.translation());
  draw(focused ? &focus : nullptr);
  return read_back(camera, focused ? &focus : nullptr);
}

}  // namespace hebbsim

extern "C" __attribute__((visibility("default"))) hebbsim::RendererBackend*
hebbsim_make_gl_renderer() {
  return new hebbsim::GlRenderer();
}
