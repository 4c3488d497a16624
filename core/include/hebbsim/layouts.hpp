// The size and alignment of every SDK type a plugin can hold by value, as the compiler of
// the including file lays it out. hebbsim::plugin (core/sdk/plugin_entry.cpp) compiles this
// table into every plugin library with the SDK's headers; the loader compares it with its
// own, type by type: a plugin built against other headers is refused naming the types that
// differ, before one of them is constructed. The virtual functions and the fields of the
// structs passed across are in the contract fingerprint (hebbsim/edge.hpp).
#pragma once

#include <hebbsim/arm_solver.hpp>
#include <hebbsim/arm_teacher.hpp>
#include <hebbsim/config.hpp>
#include <hebbsim/device.hpp>
#include <hebbsim/files.hpp>
#include <hebbsim/goal.hpp>
#include <hebbsim/npy.hpp>
#include <hebbsim/pixel_counter.hpp>
#include <hebbsim/plugin.hpp>
#include <hebbsim/task.hpp>

// A type here changes size or alignment: old plugins are refused by name (no API bump
// needed). A type added: add it here.
// clang-format off
#define HEBBSIM_SDK_BY_VALUE(X)                                                             \
  X(Node) X(Params) X(Bus) X(ConfigError) X(FileError) X(ParseBudget) X(InputFile)          \
  X(StagedOutput) X(AppendFile) X(ArmSolver) X(ArmTeacherSignals) X(tasks::TargetAreas)     \
  X(tasks::VariantChooser) X(tasks::RestDetector) X(tasks::Table) X(tasks::StartSquare)     \
  X(PixelCounter) X(Region) X(RegionGrid) X(DeviceInput) X(Goal) X(NpyMatrix) X(Channel)    \
  X(Signal) X(ArmJoint) X(ObjectSpec) X(Visual) X(CameraSpec) X(Image) X(ColourRule)        \
  X(Overlay) X(AttemptInfo) X(ParamSpec) X(Location) X(Figure) X(FigurePanel) X(FigureLine) \
  X(FigureHeat) X(ReportTable)
// clang-format on

namespace hebbsim {

#define HEBBSIM_LAYOUT_ROW(T) TypeLayout{#T, sizeof(T), alignof(T)},
inline constexpr TypeLayout kSdkLayouts[] = {HEBBSIM_SDK_BY_VALUE(HEBBSIM_LAYOUT_ROW)};
#undef HEBBSIM_LAYOUT_ROW
inline constexpr int kSdkLayoutCount = sizeof(kSdkLayouts) / sizeof(kSdkLayouts[0]);

}  // namespace hebbsim
