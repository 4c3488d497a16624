#include "render/gl_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace hebbsim::gl {

namespace {

constexpr double kPi = 3.14159265358979323846;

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

// Corner k of the box [lo, hi]: bits 0, 1, 2 of k pick the high side in x, y, z.
Eigen::Vector3d corner(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int k) {
  return {k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z()};
}

}  // namespace

Mesh unit_cube() {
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

RoundMeshes::RoundMeshes(int slices)
    : sphere(unit_sphere_band(0, kPi, slices, slices / 2)),
      cylinder(unit_cylinder(slices, true)),
      tube(unit_cylinder(slices, false)),
      top_half(unit_sphere_band(0, kPi / 2, slices, slices / 4)),
      bottom_half(unit_sphere_band(kPi / 2, kPi, slices, slices / 4)) {}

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

SidePlanes side_planes(const CameraSpec& camera) {
  return {(-0.5 - camera.cx) / camera.fx, (camera.width - 0.5 - camera.cx) / camera.fx,
          (-0.5 - camera.cy) / camera.fy, (camera.height - 0.5 - camera.cy) / camera.fy};
}

bool upright_box(const Visual& visual) {
  return visual.shape == Shape::Box && visual.pose.linear() == Eigen::Matrix3d::Identity();
}

Rect top_face(const Visual& box) {
  const Eigen::Vector3d c = box.pose.translation(), h = 0.5 * box.size;
  return {c.z() + h.z(), c.x() - h.x(), c.x() + h.x(), c.y() - h.y(), c.y() + h.y()};
}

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

Rect shadow_at(const Rect& shade, const Eigen::Vector3d& eye, double z) {
  const double k = (eye.z() - z) / (eye.z() - shade.z);
  return {z, eye.x() + k * (shade.x0 - eye.x()), eye.x() + k * (shade.x1 - eye.x()),
          eye.y() + k * (shade.y0 - eye.y()), eye.y() + k * (shade.y1 - eye.y())};
}

bool in_shadow(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Rect& shade,
               const Eigen::Vector3d& eye) {
  if (shade.empty() || !(hi.z() < shade.z - kOcclusionGap)) return false;
  for (double z : {lo.z(), hi.z()}) {
    const Rect s = shadow_at(shade, eye, z);
    if (!(lo.x() > s.x0 && hi.x() < s.x1 && lo.y() > s.y0 && hi.y() < s.y1)) return false;
  }
  return true;
}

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

std::array<GLubyte, 4> to_bytes(const Rgba& rgba) {
  std::array<GLubyte, 4> bytes;
  for (int i = 0; i < 4; ++i)
    bytes[i] = static_cast<GLubyte>(std::lround(std::clamp(rgba[i], 0.0f, 1.0f) * 255));
  return bytes;
}

Eigen::Vector3d background_bytes() {
  const std::array<GLubyte, 4> b = to_bytes({kBackground[0], kBackground[1], kBackground[2], 1});
  return {double(b[0]), double(b[1]), double(b[2])};
}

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

}  // namespace hebbsim::gl
