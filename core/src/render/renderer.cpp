// Fixed-function OpenGL in one OSMesa context (gallium: llvmpipe, or softpipe without LLVM),
// drawing into one framebuffer object per image size. The projection is built from the
// pinhole intrinsics so that a camera point (X, Y, Z) lands on pixel
// (fx X/Z + cx, fy Y/Z + cy), pixel centres at integer coordinates (the OpenCV convention),
// and so that GL's first framebuffer row is the image's top row: glReadPixels then fills
// hebbsim::Image directly, without a flip.
#include "render/renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace hebbsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNear = 0.01;  // m
constexpr double kFar = 50.0;   // m
constexpr int kSlices = 20;     // around a sphere or cylinder
constexpr int kStacks = 10;     // pole to pole on a sphere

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

void vertex(double x, double y, double z) { glVertex3d(x, y, z); }

// Unit primitives, counter-clockwise seen from outside.
void emit_cube() {  // [-0.5, 0.5]^3
  // Corner index bits: 1 = +x, 2 = +y, 4 = +z.
  static const int faces[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3},
                                  {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
  static const double normals[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                       {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f) {
    glNormal3dv(normals[f]);
    for (int corner : faces[f]) {
      vertex((corner & 1) ? 0.5 : -0.5, (corner & 2) ? 0.5 : -0.5, (corner & 4) ? 0.5 : -0.5);
    }
  }
  glEnd();
}

// Part of the unit sphere between polar angles [theta0, theta1] (0 = +z), shifted by dz.
void emit_sphere_band(double theta0, double theta1, int stacks, double dz) {
  for (int i = 0; i < stacks; ++i) {
    const double ta = theta0 + (theta1 - theta0) * i / stacks;
    const double tb = theta0 + (theta1 - theta0) * (i + 1) / stacks;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= kSlices; ++j) {
      const double phi = 2 * kPi * j / kSlices;
      const double c = std::cos(phi), s = std::sin(phi);
      glNormal3d(std::sin(ta) * c, std::sin(ta) * s, std::cos(ta));
      vertex(std::sin(ta) * c, std::sin(ta) * s, std::cos(ta) + dz);
      glNormal3d(std::sin(tb) * c, std::sin(tb) * s, std::cos(tb));
      vertex(std::sin(tb) * c, std::sin(tb) * s, std::cos(tb) + dz);
    }
    glEnd();
  }
}

// Radius 1, z in [-half, half].
void emit_tube(double half) {
  glBegin(GL_QUAD_STRIP);
  for (int j = 0; j <= kSlices; ++j) {
    const double phi = 2 * kPi * j / kSlices;
    const double c = std::cos(phi), s = std::sin(phi);
    glNormal3d(c, s, 0);
    vertex(c, s, half);
    vertex(c, s, -half);
  }
  glEnd();
}

void emit_cylinder() {  // radius 1, length 1 along z, with caps
  emit_tube(0.5);
  for (int side : {1, -1}) {
    glBegin(GL_TRIANGLE_FAN);
    glNormal3d(0, 0, side);
    vertex(0, 0, 0.5 * side);
    for (int j = 0; j <= kSlices; ++j) {
      const double phi = 2 * kPi * j / kSlices * side;
      vertex(std::cos(phi), std::sin(phi), 0.5 * side);
    }
    glEnd();
  }
}

GLuint compile(void (*emit)()) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  emit();
  glEndList();
  return list;
}

// Column-major 4x4 of an isometry, for glMultMatrixd.
void load_isometry(const Eigen::Isometry3d& pose, GLdouble out[16]) {
  const Eigen::Matrix4d m = pose.matrix();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[4 * c + r] = m(r, c);
}

struct Target {
  GLuint framebuffer = 0;
  GLuint colour = 0;
  GLuint depth = 0;
};

}  // namespace

struct Renderer::Impl {
  OSMesaContext context = nullptr;
  unsigned char dummy[4 * 4 * 4] = {};  // the default framebuffer is never drawn into
  GLuint cube = 0, sphere = 0, cylinder = 0, hemisphere_top = 0, hemisphere_bottom = 0;
  GLuint tube_unit = 0;
  std::map<std::pair<int, int>, Target> targets;
  std::map<std::string, Image> images;  // per camera name

  Impl() {
    // One rasteriser thread unless the user chose otherwise: the eye image is small, the
    // simulation runs on one core, and llvmpipe gives the same pixels for a fixed count.
    setenv("LP_NUM_THREADS", "1", /*overwrite=*/0);
    const int attributes[] = {OSMESA_FORMAT,       OSMESA_RGBA,         OSMESA_DEPTH_BITS, 24,
                              OSMESA_STENCIL_BITS, 0,                   OSMESA_ACCUM_BITS, 0,
                              OSMESA_PROFILE,      OSMESA_COMPAT_PROFILE, 0};
    context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context) throw std::runtime_error("OSMesa: could not create an off-screen GL context");
    make_current();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CW);  // the projection flips y, which flips the winding on screen
    glEnable(GL_NORMALIZE);  // visuals scale unit primitives non-uniformly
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

    cube = compile(emit_cube);
    sphere = compile([] { emit_sphere_band(0, kPi, kStacks, 0); });
    cylinder = compile(emit_cylinder);
    tube_unit = compile([] { emit_tube(0.5); });
    hemisphere_top = compile([] { emit_sphere_band(0, kPi / 2, kStacks / 2, 0); });
    hemisphere_bottom = compile([] { emit_sphere_band(kPi / 2, kPi, kStacks / 2, 0); });
    if (glGetError() != GL_NO_ERROR) throw std::runtime_error("OpenGL: setting up the renderer failed");
  }

  ~Impl() {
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
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                target.depth);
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

  void draw(const Visual& visual) {
    GLdouble m[16];
    load_isometry(visual.pose, m);
    glPushMatrix();
    glMultMatrixd(m);
    glColor4f(visual.rgba[0], visual.rgba[1], visual.rgba[2], visual.rgba[3]);
    const Eigen::Vector3d& s = visual.size;
    switch (visual.shape) {
      case Shape::Box:
        glScaled(s.x(), s.y(), s.z());
        glCallList(cube);
        break;
      case Shape::Sphere:
        glScaled(s.x(), s.x(), s.x());
        glCallList(sphere);
        break;
      case Shape::Cylinder:
        glScaled(s.x(), s.x(), s.z());
        glCallList(cylinder);
        break;
      case Shape::Capsule:
        glPushMatrix();
        glScaled(s.x(), s.x(), s.z());
        glCallList(tube_unit);
        glPopMatrix();
        for (int side : {1, -1}) {
          glPushMatrix();
          glTranslated(0, 0, side * s.z() / 2);
          glScaled(s.x(), s.x(), s.x());
          glCallList(side > 0 ? hemisphere_top : hemisphere_bottom);
          glPopMatrix();
        }
        break;
    }
    glPopMatrix();
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

const Image& Renderer::render(const std::vector<Visual>& scene, const CameraSpec& camera,
                              const Eigen::Isometry3d& camera_pose) {
  if (camera.width <= 0 || camera.height <= 0 || camera.fx <= 0 || camera.fy <= 0)
    throw std::invalid_argument("camera '" + camera.name + "': bad size or focal length");
  Impl& r = *impl_;
  r.make_current();
  r.bind_target(camera.width, camera.height);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  Impl::load_projection(camera);

  glLoadIdentity();
  glLightfv(GL_LIGHT1, GL_POSITION, kHeadDirection);  // fixed in the camera frame
  GLdouble view[16];
  load_isometry(camera_pose.inverse(), view);
  glLoadMatrixd(view);
  glLightfv(GL_LIGHT0, GL_POSITION, kSunDirection);  // fixed in the world frame
  for (const Visual& visual : scene) r.draw(visual);

  Image& image = r.images[camera.name];
  image.width = camera.width;
  image.height = camera.height;
  image.rgb.resize(3 * static_cast<size_t>(camera.width) * camera.height);
  glReadPixels(0, 0, camera.width, camera.height, GL_RGB, GL_UNSIGNED_BYTE, image.rgb.data());
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
    throw std::runtime_error("OpenGL error " + std::to_string(error) + " rendering camera '" +
                             camera.name + "'");
  return image;
}

}  // namespace hebbsim
