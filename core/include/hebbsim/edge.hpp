// The edge between hebbsim and a plugin library: one C entry point returning a plain
// struct that hebbsim checks before any C++ object crosses.
//
// What can break a compiled plugin is a change to what it compiled in: the virtual
// functions of the interfaces (their order, names, types) and the layout of the structs
// passed across. Both are listed below, checked against the headers at compile time (types,
// field order) and by tests/test_contract.cpp (vtable order, against the compiler's own
// layout); their fingerprint is compiled into every plugin, and the loader refuses a plugin
// whose fingerprint is not its own. Changing the contract means changing these lists (and
// HEBBSIM_API_VERSION, for the message a user reads and for `find_package(hebbsim N)`:
// docs/architecture.md, "Migrating"). The types a plugin holds by value are checked by their layout
// (hebbsim/layouts.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <hebbsim/files.hpp>
#include <hebbsim/plugin.hpp>
#include <set>
#include <type_traits>
#include <utility>

namespace hebbsim {

// The plugin API: `#if HEBBSIM_API_VERSION >= 9` in a plugin's source; the major version of
// the CMake package (find_package(hebbsim 9)).
#define HEBBSIM_API_VERSION 9
inline constexpr int kApiVersion = HEBBSIM_API_VERSION;

// Every virtual function of the interfaces, in declaration (= vtable) order, destructors
// aside. An interface may not overload a virtual function.
#define HEBBSIM_CONTRACT_VIRTUALS(X)                                                              \
  X(Context, instance, const std::string&() const)                                                \
  X(Context, rate_hz, double() const)                                                             \
  X(Context, attempt, const AttemptInfo&() const)                                                 \
  X(Context, rng, std::mt19937_64&())                                                             \
  X(Context, output_dir, const std::string&() const)                                              \
  X(Context, log, void(const std::string&))                                                       \
  X(Context, publishes, void(const std::string&, const Location&, const std::vector<Channel>&))   \
  X(Context, reads, void(const std::string&, const Location&, Need, const std::vector<Channel>&)) \
  X(Context, shares, void(const std::string&, const std::string&))                                \
  X(Context, bus, Bus&())                                                                         \
  X(Context, has_world, bool() const)                                                             \
  X(Context, world, const World&() const)                                                         \
  X(Context, edit_world, World&())                                                                \
  X(Context, end_attempt, void(bool, const std::string&))                                         \
  X(Context, annotate, void(const std::string&, const std::string&))                              \
  X(Context, save_image, void(const std::string&, const Image&, const Overlay&, int))             \
  X(Context, offers_variants, void(const std::vector<std::string>&))                              \
  X(Context, add_figure, void(const Figure&))                                                     \
  X(Context, add_table, void(const ReportTable&))                                                 \
  X(Plugin, configure, void(const Params&, Context&))                                             \
  X(Plugin, start, void(Context&))                                                                \
  X(Plugin, begin_attempt, void(Context&))                                                        \
  X(Plugin, step, void(Context&))                                                                 \
  X(Plugin, end_attempt, void(bool, Context&))                                                    \
  X(Plugin, end_phase, void(Context&))                                                            \
  X(Plugin, finish, void(Context&))                                                               \
  X(Plugin, draw_overlay, void(Overlay&) const)                                                   \
  X(World, add_object, int(const ObjectSpec&))                                                    \
  X(World, joint_names, const std::vector<std::string>&() const)                                  \
  X(World, arm, const std::vector<ArmJoint>&() const)                                             \
  X(World, joint_index, int(const std::string&) const)                                            \
  X(World, joint_angle, double(int) const)                                                        \
  X(World, joint_velocity, double(int) const)                                                     \
  X(World, joint_limits, std::pair<double, double>(int) const)                                    \
  X(World, command_velocity, void(int, double))                                                   \
  X(World, joint_axis, std::pair<Eigen::Vector3d, Eigen::Vector3d>(int) const)                    \
  X(World, hand_pose, Eigen::Isometry3d() const)                                                  \
  X(World, hand_jacobian, Eigen::MatrixXd(const std::vector<int>&) const)                         \
  X(World, hand_at, World::HandAt(const std::vector<int>&, const std::vector<double>&) const)     \
  X(World, cameras, const std::vector<CameraSpec>&() const)                                       \
  X(World, camera_pose, Eigen::Isometry3d(const std::string&) const)                              \
  X(World, object_names, std::vector<std::string>() const)                                        \
  X(World, object_pose, Eigen::Isometry3d(int) const)                                             \
  X(World, set_object_pose, void(int, const Eigen::Isometry3d&))                                  \
  X(World, contacts, std::vector<Contact>() const)                                                \
  X(World, visuals, std::vector<Visual>() const)                                                  \
  X(World, render, const Image&(const std::string&) const)                                        \
  X(World, render_coloured, const Image&(const std::string&, const ColourRule&) const)            \
  X(World, time, double() const)

// SDK classes a plugin may derive from (checked where they are declared).
#define HEBBSIM_CONTRACT_PUSHING_TASK(X) \
  X(tasks::PushingTask, judge,           \
    std::optional<tasks::PushingTask::Verdict>(const Eigen::Vector3d&, int) const)

// The structs that cross the edge by value or reference, field by field in order.
#define HEBBSIM_CONTRACT_FIELDS(X)                                          \
  X(Location, file, std::string)                                            \
  X(Location, line, int)                                                    \
  X(Location, column, int)                                                  \
  X(ParamSpec, name, std::string)                                           \
  X(ParamSpec, type, ParamType)                                             \
  X(ParamSpec, default_yaml, std::string)                                   \
  X(ParamSpec, doc, std::string)                                            \
  X(ParamSpec, min, double)                                                 \
  X(ParamSpec, max, double)                                                 \
  X(ParamSpec, min_open, bool)                                              \
  X(ParamSpec, max_open, bool)                                              \
  X(Channel, name, std::string)                                             \
  X(Channel, min, double)                                                   \
  X(Channel, max, double)                                                   \
  X(Channel, neurons, int)                                                  \
  X(Channel, unit, std::string)                                             \
  X(Signal, channels, std::vector<Channel>)                                 \
  X(Signal, values, std::vector<double>)                                    \
  X(BusPorts, client, std::string)                                          \
  X(BusPorts, publishes, std::set<std::string>)                             \
  X(BusPorts, reads, std::set<std::string>)                                 \
  X(AttemptInfo, phase, std::string)                                        \
  X(AttemptInfo, phase_index, int)                                          \
  X(AttemptInfo, index, int)                                                \
  X(AttemptInfo, number, int)                                               \
  X(AttemptInfo, learn, bool)                                               \
  X(AttemptInfo, takeover_s, double)                                        \
  X(AttemptInfo, hypothesis, bool)                                          \
  X(AttemptInfo, time_limit_s, double)                                      \
  X(AttemptInfo, tasks, std::vector<std::string>)                           \
  X(AttemptInfo, time_s, double)                                            \
  X(AttemptInfo, variants, std::map<std::string, std::vector<std::string>>) \
  X(Visual, shape, Shape)                                                   \
  X(Visual, size, Eigen::Vector3d)                                          \
  X(Visual, rgba, Rgba)                                                     \
  X(Visual, pose, Eigen::Isometry3d)                                        \
  X(ObjectSpec, name, std::string)                                          \
  X(ObjectSpec, shape, Shape)                                               \
  X(ObjectSpec, size, Eigen::Vector3d)                                      \
  X(ObjectSpec, rgba, Rgba)                                                 \
  X(ObjectSpec, mass, double)                                               \
  X(ObjectSpec, fixed, bool)                                                \
  X(ObjectSpec, collides, bool)                                             \
  X(ObjectSpec, friction, double)                                           \
  X(ObjectSpec, pose, Eigen::Isometry3d)                                    \
  X(CameraSpec, name, std::string)                                          \
  X(CameraSpec, width, int)                                                 \
  X(CameraSpec, height, int)                                                \
  X(CameraSpec, fx, double)                                                 \
  X(CameraSpec, fy, double)                                                 \
  X(CameraSpec, cx, double)                                                 \
  X(CameraSpec, cy, double)                                                 \
  X(Image, width, int)                                                      \
  X(Image, height, int)                                                     \
  X(Image, rgb, std::vector<std::uint8_t>)                                  \
  X(Image, coloured_within, Image::Box)                                     \
  X(Image::Box, x0, int)                                                    \
  X(Image::Box, y0, int)                                                    \
  X(Image::Box, x1, int)                                                    \
  X(Image::Box, y1, int)                                                    \
  X(ColourRule, min_value, int)                                             \
  X(ColourRule, dominance, double)                                          \
  X(ArmJoint, joint, std::string)                                           \
  X(ArmJoint, max_speed, double)                                            \
  X(ArmJoint, neurons, int)                                                 \
  X(Contact, object, int)                                                   \
  X(Contact, link, std::string)                                             \
  X(Contact, force, double)                                                 \
  X(World::HandAt, pose, Eigen::Isometry3d)                                 \
  X(World::HandAt, jacobian, Eigen::MatrixXd)                               \
  X(Overlay::Line, text, std::string)                                       \
  X(Overlay::Line, colour, Rgba)                                            \
  X(Overlay::Box, camera, std::string)                                      \
  X(Overlay::Box, x0, int)                                                  \
  X(Overlay::Box, y0, int)                                                  \
  X(Overlay::Box, x1, int)                                                  \
  X(Overlay::Box, y1, int)                                                  \
  X(Overlay::Box, outline, Rgba)                                            \
  X(Overlay::Box, labels, std::vector<Overlay::Line>)                       \
  X(Overlay::Box, labels_at_top, bool)                                      \
  X(Overlay::Badge, text, std::string)                                      \
  X(Overlay::Badge, colour, Rgba)                                           \
  X(Overlay::Gauge, text, std::string)                                      \
  X(Overlay::Gauge, fraction, double)                                       \
  X(Overlay::Gauge, colour, Rgba)                                           \
  X(Overlay, boxes, std::vector<Overlay::Box>)                              \
  X(Overlay, badges, std::vector<Overlay::Badge>)                           \
  X(Overlay, gauges, std::vector<Overlay::Gauge>)                           \
  X(FigureLine, x, std::vector<double>)                                     \
  X(FigureLine, y, std::vector<double>)                                     \
  X(FigureLine, label, std::string)                                         \
  X(FigureLine, colour, int)                                                \
  X(FigureLine, style, int)                                                 \
  X(FigureLine, width, double)                                              \
  X(FigureHeat, z, std::vector<std::vector<double>>)                        \
  X(FigureHeat, xmin, double)                                               \
  X(FigureHeat, xmax, double)                                               \
  X(FigureHeat, ymin, double)                                               \
  X(FigureHeat, ymax, double)                                               \
  X(FigureHeat, zmin, double)                                               \
  X(FigureHeat, zmax, double)                                               \
  X(FigurePanel, title, std::string)                                        \
  X(FigurePanel, xlabel, std::string)                                       \
  X(FigurePanel, ylabel, std::string)                                       \
  X(FigurePanel, lines, std::vector<FigureLine>)                            \
  X(FigurePanel, heat, FigureHeat)                                          \
  X(FigurePanel, legend, bool)                                              \
  X(Figure, name, std::string)                                              \
  X(Figure, caption, std::string)                                           \
  X(Figure, width, int)                                                     \
  X(Figure, height, int)                                                    \
  X(Figure, columns, int)                                                   \
  X(Figure, rows, int)                                                      \
  X(Figure, panels, std::vector<FigurePanel>)                               \
  X(Figure, images, std::vector<std::string>)                               \
  X(ReportTable, name, std::string)                                         \
  X(ReportTable, caption, std::string)                                      \
  X(ReportTable, header, std::vector<std::string>)                          \
  X(ReportTable, rows, std::vector<std::vector<std::string>>)

namespace contract {

template <class C, class F>
using Member = F C::*;

constexpr std::uint64_t fnv1a(const char* s, std::uint64_t h = 1469598103934665603ull) {
  for (; *s; ++s) h = (h ^ static_cast<unsigned char>(*s)) * 1099511628211ull;
  return h;
}
constexpr std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) h = (h ^ ((v >> (8 * i)) & 0xff)) * 1099511628211ull;
  return h;
}

// The entries' types may hold commas: they are the variadic part.
#define HEBBSIM_CONTRACT_SIGNATURE(C, name, ...)                                      \
  static_assert(std::is_same_v<decltype(&C::name), contract::Member<C, __VA_ARGS__>>, \
                "hebbsim/edge.hpp: the type of " #C "::" #name                        \
                " changed: update HEBBSIM_CONTRACT_VIRTUALS and bump kApiVersion");
#define HEBBSIM_CONTRACT_TEXT(C, name, ...) #C "::" #name " " #__VA_ARGS__ "\n"
#define HEBBSIM_CONTRACT_FIELD_TYPE(C, name, ...)               \
  static_assert(std::is_same_v<decltype(C::name), __VA_ARGS__>, \
                "hebbsim/edge.hpp: the type of " #C "::" #name  \
                " changed: update HEBBSIM_CONTRACT_FIELDS and bump kApiVersion");
#define HEBBSIM_CONTRACT_LAYOUT(C, name, ...) h = mix(mix(h, sizeof(C)), offsetof(C, name));

HEBBSIM_CONTRACT_VIRTUALS(HEBBSIM_CONTRACT_SIGNATURE)
HEBBSIM_CONTRACT_FIELDS(HEBBSIM_CONTRACT_FIELD_TYPE)

inline constexpr const char kVirtuals[] = HEBBSIM_CONTRACT_VIRTUALS(HEBBSIM_CONTRACT_TEXT)
    HEBBSIM_CONTRACT_PUSHING_TASK(HEBBSIM_CONTRACT_TEXT);
inline constexpr const char kFields[] = HEBBSIM_CONTRACT_FIELDS(HEBBSIM_CONTRACT_TEXT);

// offsetof on structs with std::string members is conditionally supported; GCC and Clang
// support it.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Winvalid-offsetof"
constexpr std::uint64_t fingerprint() {
  std::uint64_t h = fnv1a(kFields, fnv1a(kVirtuals));
  HEBBSIM_CONTRACT_FIELDS(HEBBSIM_CONTRACT_LAYOUT)
  return mix(h, static_cast<std::uint64_t>(kApiVersion));
}
#pragma GCC diagnostic pop

}  // namespace contract

// The contract of the headers this file was compiled with.
inline constexpr std::uint64_t kContract = contract::fingerprint();

// One plugin of a library.
struct PluginInfo {
  int kind;  // Kind
  const char* name;
  const char* description;
  Plugin* (*create)();
  void (*destroy)(Plugin*);
  std::vector<ParamSpec> (*parameters)();
};

// One type of hebbsim/layouts.hpp as a library was compiled with it.
struct TypeLayout {
  const char* name;
  std::size_t size, align;
};

// What a library's entry point returns. The first two fields never move: hebbsim reads
// them before anything else.
struct LibraryInfo {
  int api_version;
  std::uint64_t contract;
  const char* compiler;  // compiler and C++ standard library the library was built with
  int count;
  const PluginInfo* plugins;
  int layout_count;  // hebbsim/layouts.hpp, as the library's SDK laid the types out
  const TypeLayout* layouts;
};

inline constexpr const char* kEntrySymbol = "hebbsim_plugin_library";

}  // namespace hebbsim

#define HEBBSIM_STRINGIFY2(x) #x
#define HEBBSIM_STRINGIFY(x) HEBBSIM_STRINGIFY2(x)
#if defined(__clang__)
#define HEBBSIM_COMPILER "clang " __clang_version__
#elif defined(__GNUC__)
#define HEBBSIM_COMPILER "gcc " __VERSION__
#else
#define HEBBSIM_COMPILER "unknown"
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI)
#define HEBBSIM_STDLIB "libstdc++ cxx11-abi=" HEBBSIM_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)
#else
#define HEBBSIM_STDLIB "other"
#endif

// The library's entry point; defined by the hebbsim::plugin library every plugin links.
extern "C" const hebbsim::LibraryInfo* hebbsim_plugin_library();

namespace hebbsim::detail {

// Adds one plugin to this library's list (hebbsim::plugin, hidden in each library).
__attribute__((visibility("hidden"))) bool add_plugin(const PluginInfo& info, int api_version,
                                                      std::uint64_t contract, const char* compiler);

template <class T>
bool register_plugin(Kind kind, const char* name, const char* description) {
  static_assert(std::is_base_of_v<Plugin, T>, "HEBBSIM_PLUGIN: the class must derive from Plugin");
  const PluginInfo info{static_cast<int>(kind),
                        name,
                        description,
                        []() -> Plugin* { return new T(); },
                        [](Plugin* p) { delete p; },
                        []() { return T::parameters(); }};
  return add_plugin(info, kApiVersion, kContract, HEBBSIM_COMPILER " / " HEBBSIM_STDLIB);
}

}  // namespace hebbsim::detail

#define HEBBSIM_CONCAT2(a, b) a##b
#define HEBBSIM_CONCAT(a, b) HEBBSIM_CONCAT2(a, b)

// Register `Class` (with a static `std::vector<hebbsim::ParamSpec> parameters()`) as a
// plugin of this library. KIND is a hebbsim::Kind enumerator name, e.g. Sensor. A library
// may register any number of plugins, in any of its files.
#define HEBBSIM_PLUGIN(Class, KIND, NAME, DESCRIPTION)                                  \
  [[maybe_unused]] static const bool HEBBSIM_CONCAT(hebbsim_registered_, __COUNTER__) = \
      ::hebbsim::detail::register_plugin<Class>(::hebbsim::Kind::KIND, NAME, DESCRIPTION)
