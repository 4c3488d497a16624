// `hebbsim teach EXPERIMENT`: a person teaches the robot live. The experiment's teacher is
// replaced by one a person drives at an input device (configs/teach.yaml), the person's
// hand-over button reaches the arbiter as control.request, and the run goes at real time in
// a window; the outputs are a run's, plus the demonstrations (demos.h5) and the input trace
// (device_trace.csv), with the session above its rows: `hebbsim replay TRACE` runs it again.
#include <cstdlib>
#include <hebbsim/signals.hpp>
#include <iostream>

#include "cli/common.hpp"
#include "interrupt.hpp"
#include "record/demos.hpp"
#include "report/report.hpp"
#include "teach/live_window.hpp"
#include "teach/person.hpp"
#include "teach/session_trace.hpp"

namespace hebbsim::cli {
namespace {

struct TeachArgs : ExperimentArgs {
  std::string device = "keyboard", trace, out, record, screenshot;
  double speed = 1.0;
  bool quiet = false, report = true, joints = false;
};

// A window needs a display; without one, SDL would pick another video driver or fail late.
// SDL_VIDEODRIVER=offscreen (and a trace) runs it headless on purpose.
void check_display() {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") && !std::getenv("SDL_VIDEODRIVER"))
    throw ConfigError({"<environment>", 0, 0},
                      "hebbsim teach needs a display, and neither DISPLAY nor WAYLAND_DISPLAY "
                      "is set (over ssh: ssh -X; headless: SDL_VIDEODRIVER=offscreen with "
                      "--device trace --trace FILE)");
}

LiveWindow::Options window_options(const TeachArgs& args, const ExperimentSpec& spec) {
  LiveWindow::Options live;
  live.title = "hebbsim teach: " + spec.name;
  live.speed = args.speed;
  live.control_hz = spec.control_hz;
  live.screenshot = args.screenshot;
  // The window's own keys, and the keyboard device's (plugins/sensors/device/keyboard.cpp).
  live.keys = "Esc: end   F12: screenshot";
  if (args.device == "keyboard")
    live.keys = std::string(args.joints ? "arrows, PgUp/PgDn, I/K, J/L, U/O: one joint each"
                                        : "arrows, PgUp/PgDn: move the palm   IJKL UO: turn it") +
                "   space: hand over / take back   " + live.keys;
  return live;
}

}  // namespace

Action add_teach(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "teach",
      "teach the robot yourself: the experiment live in a window at real time, you steering the "
      "palm on a device (arrow keys, PgUp/PgDn; space hands control to the robot and back)");
  auto args = std::make_shared<TeachArgs>();
  args->add_to(*cmd);
  cmd->add_option("--device", args->device, "keyboard (default), gamepad, spacenav or trace")
      ->check(CLI::IsMember({"keyboard", "gamepad", "spacenav", "trace"}));
  cmd->add_option("--trace", args->trace,
                  "with --device trace: the device_trace.csv of an earlier teaching run");
  cmd->add_option("--speed", args->speed, "times real time (0: as fast as it goes)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", args->out, "output directory (default: out/EXPERIMENT)");
  cmd->add_option("--record", args->record, "the demonstrations (default: OUT/demos.h5)");
  cmd->add_option("--screenshot", args->screenshot,
                  "a PNG of the window when the run ends (and on F12)");
  cmd->add_flag("--joints", args->joints,
                "turn the arm's joints, one device axis each (kinesthetic teaching), instead "
                "of steering the palm");
  cmd->add_flag("--quiet", args->quiet, "no progress lines");
  cmd->add_flag("!--no-report", args->report, "skip the report at the end");
  return [args]() {
    catch_interrupts();
    if (args->device == "trace" && args->trace.empty())
      throw ConfigError({"<command line: --device>", 0, 0}, "--device trace needs --trace FILE");
    check_display();
    Fingerprint taught;  // the experiment as written: the person stands in for its teacher
    TeachSession session;
    session.joints = args->joints;
    auto spec = args->load([&](Node& config, const ExperimentSpec& written) {
      taught = demonstration_fingerprint(written);
      session.experiment = written.config.to_yaml();
      put_a_person_in(config, written, args->device, args->trace, args->joints);
    });
    if (!spec) return kExitBadInput;
    if (spec->scene.empty())
      throw ConfigError({args->file, 0, 0}, "hebbsim teach needs an experiment with a scene");
    RunDir dir(output_dir(args->out, *spec));
    const std::string record =
        dir.place(args->record.empty() ? dir.path() + "/demos.h5" : args->record, "--record");
    RunOptions options;
    options.progress = !args->quiet;
    options.controls = {signals::kRequest};  // the space bar: hand over, take back
    // Before the plugins: the keyboard device reads the window's keys.
    const std::unique_ptr<LiveWindow> window = open_live_window(window_options(*args, *spec));
    const std::unique_ptr<DemoRecorder> demos = record_demos(record, *spec, taught);
    SessionEndWatch end(window->quit());  // after the window, which sets quit
    options.observers = {window.get(), demos.get(), &end};
    options.stop = &window->quit();
    run_and_print(*spec, options, dir,
                  {[&] { demos->finish(); },
                   [&] {
                     session.ended = end.ended();
                     put_session_above_trace(dir.writes_into(), session);
                   }});
    window->save_screenshot();
    if (args->report) write_report(dir.path());
    return 0;
  };
}

}  // namespace hebbsim::cli
