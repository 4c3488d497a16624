#!/usr/bin/env bash
# A person at the keyboard, under Xvfb: `hebbsim teach` opens its window, the up arrow moves
# the palm forward (measured in trajectories.csv), the space bar hands control to the robot
# and back; a screenshot of the screen shows the window; Esc ends the session in its second
# attempt (or in the pause before it). Then `hebbsim replay` of the recorded trace alone
# reproduces the session bit for bit. Exit 77 (skipped) where Xvfb or xdotool is missing.
#   teach_keyboard.sh SOURCE_DIR BUILD_DIR [SCREENSHOT.png]
set -euo pipefail
src=$1 build=$2 shot=${3:-}
for tool in Xvfb xdotool; do
  command -v $tool >/dev/null || { echo "skipped: $tool is not installed (scripts/setup.sh installs it)"; exit 77; }
done
work=$(mktemp -d)
display=:$((90 + RANDOM % 100))
Xvfb "$display" -screen 0 1400x700x24 >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
export DISPLAY=$display
for _ in $(seq 50); do xdotool getmouselocation >/dev/null 2>&1 && break; sleep 0.1; done
fail() { echo "teach_keyboard: $*" >&2; exit 1; }

cd "$src"
# Two training attempts of 9 s: the first ends by its time limit, Esc ends the second.
args=(configs/condition1.yaml --quiet --no-report --set phases.train.attempts=2
      --set phases.train.time_limit_s=9 --set phases.test.attempts=0)
"$build/bin/hebbsim" teach "${args[@]}" --out "$work/live" --screenshot "$work/window.png" \
  >"$work/live.log" 2>&1 &
teach=$!
window=$(xdotool search --sync --name "hebbsim teach" | head -1)
xdotool windowfocus "$window" 2>/dev/null || true
sleep 0.5
xdotool keydown Up; sleep 2; xdotool keyup Up
sleep 0.5
xdotool key space; sleep 1.5
# A screenshot of the window itself, as the screen shows it.
eval "$(xdotool getwindowgeometry --shell "$window")"
ffmpeg -loglevel error -y -f x11grab -video_size "${WIDTH}x${HEIGHT}" -i "$display+$X,$Y" \
  -frames:v 1 "$work/screen.png" || true
xdotool key space
# Esc once the first attempt is logged: in the pause that shows its outcome, or in the second.
for _ in $(seq 600); do
  [ "$(wc -l <"$work/live/attempts.csv" 2>/dev/null || echo 0)" -ge 2 ] && break
  sleep 0.1
done
sleep 1.5
xdotool key Escape
wait $teach || fail "hebbsim teach failed: $(cat "$work/live.log")"
grep -q '"stopped_early": "ended by the user in attempt 1"' "$work/live/summary.json" ||
  fail "Esc did not end the session in its second attempt: $(cat "$work/live/summary.json")"

traj=$work/live/trajectories.csv
# The palm moved forward (-x) while the up arrow was held.
moved=$(awk -F, 'NR==1{for(i=1;i<=NF;i++) if($i=="hand_x") c=i; next} NR==2{x0=$c} {x=$c} END{print (x0-x > 0.03)}' "$traj")
[ "$moved" = 1 ] || fail "the palm did not move forward"
# Control went to the robot and came back.
actors=$(awk -F, 'NR>1{print $4}' "$traj" | uniq | tr '\n' ' ')
[[ "$actors" == *"teacher robot teacher"* ]] || fail "control did not go to the robot and back: $actors"
grep -q ',1$' "$work/live/device_trace.csv" || fail "no button press in the trace"
[ -s "$work/window.png" ] || fail "no --screenshot written"

# The trace alone reproduces the session bit for bit, ended where Esc ended it.
"$build/bin/hebbsim" replay "$work/live/device_trace.csv" --quiet --out "$work/replayed" \
  >"$work/replayed.log" 2>&1 || fail "hebbsim replay failed: $(cat "$work/replayed.log")"
for f in attempts.csv trajectories.csv summary.json weights_train.npy device_trace.csv; do
  cmp -s "$work/live/$f" "$work/replayed/$f" || fail "$f differs when the trace is replayed"
done
[ -z "$shot" ] || cp "$work/screen.png" "$shot"
echo "teach_keyboard: the keys moved the palm, space handed control over and back, Esc ended it, the trace replays it"
