#!/usr/bin/env bash
# The SDK is the only door: install hebbsim into a temporary prefix, build all of plugins/
# and examples/third_party_plugin out of tree against it, and run with those builds.
#   sdk_out_of_tree.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "sdk_out_of_tree: $*" >&2; exit 1; }

# No plugin reaches into the core: no core-internal include, nothing outside its folder.
if grep -rnE 'core/src|\.\./\.\./' "$src/plugins"; then fail "plugins/ uses core-internal paths"; fi

cmake --install "$build" --prefix "$prefix" >/dev/null
hebbsim=$prefix/bin/hebbsim

# The installed hebbsim searches its installed plugins, not the build tree's.
installed=$("$hebbsim" plugins 2>/dev/null)
grep -q "$prefix/lib/hebbsim/plugins" <<<"$installed" || fail "installed plugins not searched"
! grep -q "$build/plugins" <<<"$installed" || fail "the installed hebbsim searches the build tree"
# Installed plugins find the installed libhebbsim by their RUNPATH alone.
libs=$(ldd "$prefix/lib/hebbsim/plugins/libhebbsim_networks.so")
grep -q "libhebbsim.so.* => $prefix/lib/" <<<"$libs" ||
  fail "an installed plugin does not find the installed libhebbsim: $(ldd "$prefix/lib/hebbsim/plugins/libhebbsim_networks.so" | grep hebbsim)"

# Out-of-tree builds use the tree's compiler: a sanitizer build's libhebbsim needs that
# compiler's sanitizer runtime (`make test-sanitize` builds with clang).
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
# All of plugins/ as a project of its own against the install.
cmake -S "$src/plugins" -B "$work/plugins" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/plugins" >/dev/null
oot=$work/plugins/plugins
listing=$("$hebbsim" plugins --plugin-path "$oot" --json 2>/dev/null)
for p in gaze color_gaze joint_velocity takeover predictive_hebbian hebbian device joint_encoders \
         pixel_counters object_pushing cup_moving random_sphere two_button manual scripted; do
  grep -A3 "\"name\": \"$p\"" <<<"$listing" | grep -q "\"library\": \"$oot/" || fail "$p not loaded from $oot"
done

# A short condition 1 with the out-of-tree builds gives the bytes of the in-tree ones.
cd "$src"
args=(configs/condition1.yaml --quiet --seed 5 --set phases.train.attempts=3 --set phases.test.attempts=2)
"$hebbsim" run "${args[@]}" --plugin-path "$oot" --out "$work/oot" 2>/dev/null
"$build/bin/hebbsim" run "${args[@]}" --out "$work/tree"
for f in attempts.csv trajectories.csv summary.json prediction_rmse.csv weights_test.npy; do
  cmp -s "$work/oot/$f" "$work/tree/$f" || fail "$f differs between the out-of-tree and in-tree plugins"
done
# config.resolved.yaml loads again from anywhere.
(cd "$work" && "$hebbsim" validate "$work/oot/config.resolved.yaml" >/dev/null) || fail "config.resolved.yaml does not load again"

# The package's version is the plugin API: a project asking for another API is refused by
# find_package, and HEBBSIM_API_VERSION is there for #if.
api=$(sed -n 's/^#define HEBBSIM_API_VERSION //p' "$prefix/include/hebbsim/edge.hpp")
mkdir -p "$work/wants"
for want in $((api - 1)) $api; do
  printf 'cmake_minimum_required(VERSION 3.20)\nproject(wants LANGUAGES CXX)\nfind_package(hebbsim %s REQUIRED)\n' \
    "$want" > "$work/wants/CMakeLists.txt"
  if cmake -S "$work/wants" -B "$work/wants/b$want" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null 2>&1; then
    [ "$want" = "$api" ] || fail "find_package(hebbsim $want) accepted the API $api SDK"
  else
    [ "$want" != "$api" ] || fail "find_package(hebbsim $api) refused the API $api SDK"
  fi
done

# The example plugins: built against the install, unit-tested with hebbsim/testing.hpp, run.
cmake -S "$src/examples/third_party_plugin" -B "$work/example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/example" >/dev/null
ctest --test-dir "$work/example" --output-on-failure >/dev/null || fail "the example's unit test failed"
"$hebbsim" run examples/third_party_plugin/experiment.yaml --quiet --plugin-path "$work/example" \
  --out "$work/wave"
rows=$(wc -l < "$work/wave/sine_sensor.csv")
[ "$rows" -eq 41 ] || fail "expected 41 lines in sine_sensor.csv (2 attempts x 1 s x 20 Hz + header), got $rows"
"$hebbsim" run examples/third_party_plugin/left_target.yaml --quiet --plugin-path "$work/example" \
  --set phases.train.attempts=2 --set phases.test.attempts=0 --out "$work/left" 2>/dev/null
grep -q '"attempts": 2' "$work/left/summary.json" || fail "left_target_only did not run"
echo "sdk_out_of_tree: plugins/ and the example built against the install, loaded and run"
