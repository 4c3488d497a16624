// `hebbsim teach`'s window (SDL2): at every control tick the teacher's view of the paper's
// Fig. 4 — the scene, the eye with what plugins draw on it (the pixel counters), the HUD
// (attempt, who acts, timer, RMSE, outcome) and the pacing (this tick's compute time, the
// speed) — held to real time x speed. Its keyboard is what the keyboard device reads;
// closing it, or Esc, ends the run (the attempt under way is not counted).
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "render/video.hpp"
#include "runner.hpp"

namespace hebbsim {

class LiveWindow : public RunObserver {
 public:
  struct Options {
    std::string title = "hebbsim teach";
    double speed = 1.0;      // x real time; 0: as fast as it goes
    double control_hz = 20;  // one frame per control tick
    double hold_s = 1.0;     // the outcome stays this long (real time)
    std::string eye = "left_eye", third_person = "overview";
    std::string screenshot;  // written when the run ends (and on F12)
  };
  // Opens the window; throws std::runtime_error when SDL finds no display.
  explicit LiveWindow(Options options);
  ~LiveWindow() override;

  void on_control_tick(const TickView& view) override;
  void on_attempt_end(const AttemptResult& result, SimWorld* world) override;

  const std::atomic<bool>& quit() const { return quit_; }
  // The compute time of every control tick so far (ms): simulation, plugins, drawing.
  const std::vector<double>& tick_ms() const { return tick_ms_; }
  void save_screenshot();  // the last frame, to options.screenshot

 private:
  void show(const Image& frame);
  void pump_events();
  void pace();  // sleep until the simulation is due, at real time x speed

  struct Sdl;
  std::unique_ptr<Sdl> sdl_;
  Options options_;
  std::atomic<bool> quit_{false};
  Image eye_, frame_;
  std::vector<double> tick_ms_;
  double wall_start_ = 0, simulated_ = 0, tick_start_ = 0, last_ms_ = 0;
  bool started_ = false;
};

}  // namespace hebbsim
