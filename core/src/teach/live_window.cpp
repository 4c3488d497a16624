// libhebbsim_teach: see teach/live_window.hpp.
#include "teach/live_window.hpp"

#include <SDL.h>
#include <fmt/format.h>

#include <chrono>
#include <hebbsim/config.hpp>
#include <hebbsim/signals.hpp>
#include <stdexcept>
#include <thread>

#include "bench/bench.hpp"
#include "render/video.hpp"

namespace hebbsim {
namespace {

class SdlWindow : public LiveWindow {
 public:
  explicit SdlWindow(Options options);
  ~SdlWindow() override;

  void on_control_tick(const TickView& view) override;
  void on_attempt_end(const AttemptResult& result, SimWorld* world) override;
  const std::atomic<bool>& quit() const override { return quit_; }
  const std::vector<double>& tick_ms() const override { return tick_ms_; }
  void save_screenshot() override;

 private:
  void show(const Image& frame);
  void pump_events();
  void pace();  // sleep until the simulation is due, at real time x speed
  // The HUD of a video, with what the person needs: numbering as the console's, the
  // target (and whether the network is told it), the keys, why the attempt ended.
  Hud person_hud(const AttemptInfo& attempt, const Overlay& overlay,
                 std::optional<bool> success = {}, const std::string& reason = "") const;

  struct Sdl;
  std::unique_ptr<Sdl> sdl_;
  Options options_;
  std::atomic<bool> quit_{false};
  Image eye_, frame_;
  std::vector<double> tick_ms_;
  double wall_start_ = 0, simulated_ = 0, tick_start_ = 0, last_ms_ = 0;
  bool started_ = false;
  std::string target_;  // the attempt's, as the task last published it
};

// The attempt's target: the channel of task.hypotheses that is on (0/1 per target).
std::string target_of(const Bus& bus) {
  const Signal* s = bus.find(signals::kHypotheses);
  if (!s) return "";
  for (size_t i = 0; i < s->channels.size() && i < s->values.size(); ++i)
    if (s->values[i] > 0.5) return s->channels[i].name;
  return "";
}

// Frames are blitted to the window's surface in software: an SDL renderer would use GL,
// and the GL of the window and the OSMesa renderer of the eye do not share one process.
struct SdlWindow::Sdl {
  SDL_Window* window = nullptr;
  int width = 0, height = 0;
};

SdlWindow::SdlWindow(Options options)
    : sdl_(std::make_unique<Sdl>()), options_(std::move(options)) {
  SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");  // no GL: see Sdl
  SDL_SetHint(SDL_HINT_RENDER_DRIVER, "software");
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");  // a signal is hebbsim's "interrupted", not Quit
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0)
    throw ConfigError({"<environment>", 0, 0},
                      std::string("hebbsim teach needs a display (SDL: ") + SDL_GetError() +
                          "); without one, SDL_VIDEODRIVER=offscreen runs it headless");
  sdl_->window = SDL_CreateWindow(options_.title.c_str(), SDL_WINDOWPOS_CENTERED,
                                  SDL_WINDOWPOS_CENTERED, 1280, 576, SDL_WINDOW_SHOWN);
  if (!sdl_->window) throw std::runtime_error(std::string("SDL: no window: ") + SDL_GetError());
  wall_start_ = tick_start_ = seconds_now();
}

SdlWindow::~SdlWindow() {
  if (sdl_->window) SDL_DestroyWindow(sdl_->window);
  SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

void SdlWindow::pump_events() {
  SDL_Event e;
  while (SDL_PollEvent(&e)) {
    if (e.type == SDL_QUIT || (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_ESCAPE))
      quit_ = true;
    if (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_F12) save_screenshot();
  }
}

void SdlWindow::show(const Image& frame) {
  if (sdl_->width != frame.width || sdl_->height != frame.height) {
    SDL_SetWindowSize(sdl_->window, frame.width, frame.height);
    sdl_->width = frame.width, sdl_->height = frame.height;
  }
  SDL_Surface* image =
      SDL_CreateRGBSurfaceWithFormatFrom(const_cast<std::uint8_t*>(frame.rgb.data()), frame.width,
                                         frame.height, 24, 3 * frame.width, SDL_PIXELFORMAT_RGB24);
  SDL_Surface* window = SDL_GetWindowSurface(sdl_->window);
  if (image && window) {
    SDL_BlitSurface(image, nullptr, window, nullptr);
    SDL_UpdateWindowSurface(sdl_->window);
  }
  SDL_FreeSurface(image);
}

void SdlWindow::pace() {
  simulated_ += 1.0 / options_.control_hz;
  if (options_.speed <= 0) return;
  const double due = wall_start_ + simulated_ / options_.speed, now = seconds_now();
  if (now > due + 0.5) {  // far behind (a stall): start again from now, no burst to catch up
    wall_start_ = now - simulated_ / options_.speed;
    return;
  }
  if (due > now) std::this_thread::sleep_for(std::chrono::duration<double>(due - now));
}

Hud SdlWindow::person_hud(const AttemptInfo& attempt, const Overlay& overlay,
                          std::optional<bool> success, const std::string& reason) const {
  Hud hud = make_hud(attempt, overlay, success);
  hud.numbered_from = 1;
  if (!target_.empty()) hud.target = target_ + (attempt.hypothesis ? " (the network is told)" : "");
  hud.reason = reason;
  hud.keys = options_.keys;
  return hud;
}

// A tick's time is from the end of the last one's pacing to this one's frame on screen:
// simulation, plugins and drawing. The HUD shows the last tick's.
void SdlWindow::on_control_tick(const TickView& view) {
  pump_events();
  if (view.world) {
    Overlay overlay = view.overlay;
    const double budget_ms = 1000 / options_.control_hz;
    overlay.gauges.push_back(
        {fmt::format("tick {:.0f} ms", last_ms_), std::min(1.0, last_ms_ / budget_ms),
         last_ms_ <= budget_ms ? Rgba{0.5f, 0.5f, 0.55f, 1} : Rgba{0.9f, 0.25f, 0.25f, 1}});
    overlay.badges.push_back({options_.speed > 0 ? fmt::format("{:g}x", options_.speed) : "max",
                              {0.75f, 0.75f, 0.75f, 1}});
    target_ = target_of(view.bus);
    eye_ = view.world->render(options_.eye);  // copied: the overview reuses the buffer
    compose_frame(view.world->render(options_.third_person), eye_, options_.eye, overlay,
                  person_hud(view.attempt, overlay), frame_);
    show(frame_);
  }
  last_ms_ = 1000 * (seconds_now() - tick_start_);
  if (started_) tick_ms_.push_back(last_ms_);  // the first includes setting the run up
  started_ = true;
  pace();
  tick_start_ = seconds_now();
}

void SdlWindow::on_attempt_end(const AttemptResult& result, SimWorld* world) {
  if (world) {
    eye_ = world->render(options_.eye);
    compose_frame(world->render(options_.third_person), eye_, options_.eye, result.overlay,
                  person_hud(result.attempt, result.overlay, result.success, result.reason),
                  frame_);
    show(frame_);
  }
  const double until = seconds_now() + (options_.speed > 0 ? options_.hold_s / options_.speed : 0);
  while (seconds_now() < until && !quit_) {
    pump_events();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  wall_start_ = seconds_now() - simulated_ / std::max(options_.speed, 1e-9);
  tick_start_ = seconds_now();
}

void SdlWindow::save_screenshot() {
  if (!options_.screenshot.empty() && !frame_.rgb.empty()) write_image(options_.screenshot, frame_);
}

}  // namespace
}  // namespace hebbsim

extern "C" __attribute__((visibility("default"))) hebbsim::LiveWindow* hebbsim_open_live_window(
    const hebbsim::LiveWindow::Options& options) {
  return new hebbsim::SdlWindow(options);
}
