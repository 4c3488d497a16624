#include "render/video_recorder.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hebbsim {

std::set<int> parse_attempt_list(const std::string& text, int attempts) {
  std::set<int> out;
  if (text.empty() || text == "all") return out;
  std::stringstream ss(text);
  std::string part;
  auto number = [&](const std::string& s) {
    size_t used = 0;
    const int v = std::stoi(s, &used);
    if (used != s.size() || v < 0) throw std::invalid_argument(s);
    return v;
  };
  while (std::getline(ss, part, ',')) {
    int a = 0, b = 0;
    try {
      const size_t dash = part.find('-');
      a = number(part.substr(0, dash));
      b = dash == std::string::npos ? a : number(part.substr(dash + 1));
      if (b < a) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw std::invalid_argument(
          "expected 'all' or attempt numbers and ranges like 0,3,40-43, not '" + text + "'");
    }
    // A number past the run is a mistake, not a wish for no video.
    if (b >= attempts)
      throw std::invalid_argument("attempt " + std::to_string(b) + " is not in the run (its " +
                                  std::to_string(attempts) + " attempts are 0 to " +
                                  std::to_string(attempts - 1) + ")");
    for (int i = a; i <= b; ++i) out.insert(i);
  }
  return out;
}

VideoRecorder::VideoRecorder(VideoOptions options, double fps)
    : options_(std::move(options)), fps_(fps), writer_(options_.path, fps) {}

bool VideoRecorder::wanted(int attempt) const {
  return options_.attempts.empty() || options_.attempts.count(attempt) > 0;
}

const Image& VideoRecorder::frame(SimWorld& world, const AttemptInfo& attempt,
                                  const Overlay& overlay, std::optional<bool> success) {
  // The eye is copied before the overview reuses the renderer's buffer.
  eye_ = world.render(options_.eye);
  const Image& third = world.render(options_.third_person);
  compose_frame(third, eye_, options_.eye, overlay, make_hud(attempt, overlay, success), frame_);
  return frame_;
}

void VideoRecorder::on_control_tick(const TickView& view) {
  if (!view.world || !wanted(view.attempt.number)) return;
  writer_.write(frame(*view.world, view.attempt, view.overlay, std::nullopt));
}

void VideoRecorder::on_attempt_end(const AttemptResult& result, SimWorld* world) {
  if (!world || !wanted(result.attempt.number)) return;
  const Image& last = frame(*world, result.attempt, result.overlay, result.success);
  for (int i = 0; i < static_cast<int>(std::lround(options_.hold_s * fps_)); ++i)
    writer_.write(last);
}

}  // namespace hebbsim
