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

#include "runner.hpp"

namespace hebbsim {

class LiveWindow : public RunObserver {
 public:
  struct Options {
    std::string title = "hebbsim teach";
    double speed = 1.0;      // x real time; 0: as fast as it goes
    double control_hz = 20;  // one frame per control tick
    double hold_s = 2.5;     // the outcome stays this long (real time), long enough to read
    std::string keys;        // the key legend shown along the bottom
    std::string eye = "left_eye", third_person = "overview";
    std::string screenshot;  // written when the run ends (and on F12)
  };

  // Closing the window or Esc sets it.
  virtual const std::atomic<bool>& quit() const = 0;
  // The compute time of every control tick so far (ms): simulation, plugins, drawing.
  virtual const std::vector<double>& tick_ms() const = 0;
  virtual void save_screenshot() = 0;  // the last frame, to options.screenshot
};

// Opens the window, from libhebbsim_teach (SDL2 and what it pulls in: X11, Wayland, audio),
// loaded on first use (module.hpp). Throws std::runtime_error when SDL finds no display.
std::unique_ptr<LiveWindow> open_live_window(const LiveWindow::Options& options);

}  // namespace hebbsim
