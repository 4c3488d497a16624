# Quick start: `make demo` runs the default experiment, `make test` runs the tests.
# Both install what is missing (Debian packages) and build first.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: all setup configure build demo test test-release test-sanitize fuzz-smoke bench format clean

all: build

setup:
	@bash scripts/setup.sh

configure: setup
	@[ -f $(BUILD)/build.ninja ] || cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@bash scripts/demo.sh $(BUILD)

# What CI runs (.ci/run): the tests of the Release build, the same tests under ASan + UBSan,
# and a few seconds of each fuzzing harness.
test: test-release test-sanitize fuzz-smoke

test-release: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The whole ctest under ASan + UBSan, in a tree of its own (clang, no benchmarks, -O1 and
# line tables only: about half the compile time of gcc's ASan + UBSan, docs/reliability.md).
# intercept_tls_get_addr=0: clang 14's ASan records a bogus dynamic-TLS range for a library
# loaded at run time (seen as "DTLS 37 at 0x43fb-0x18000054fd" with LSAN_OPTIONS=verbosity=1),
# and LeakSanitizer's exit scan then crashes in its tracer ("Tracer caught signal 11"),
# depending on the heap's layout (the paths' lengths were enough); static TLS is still
# scanned. LP_NUM_THREADS=0: llvmpipe (OSMesa) renders on the calling thread (fewer threads
# to scan; the pictures are the same).
SANITIZE_ENV = LP_NUM_THREADS=0 \
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:intercept_tls_get_addr=0 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	OMPI_MCA_mca_base_component_disable_dlclose=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan.supp:print_suppressions=0
test-sanitize: setup
	@[ -f $(BUILD)-asan/build.ninja ] || CXX=clang++ cmake -S . -B $(BUILD)-asan -G Ninja \
		-DHEBBSIM_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
		-DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG"
	@cmake --build $(BUILD)-asan -j $(JOBS)
	@cd $(BUILD)-asan && $(SANITIZE_ENV) ctest --output-on-failure -j $(JOBS) \
		-E '^(sdk_out_of_tree|teacher_profile|slurm_scripts|MpiSweep\.(WithRecovery|AKilledRank).*)$$'
# Left to test-release, to keep CI under 30 minutes: teacher_profile checks behaviour (two
# short runs and a script), not memory; slurm_scripts checks the Slurm scripts against a
# stand-in sbatch (over 120 s under ASan, 32 s in Release: each hebbsim start trial-loads
# every plugin library in a child); sdk_out_of_tree builds its own,
# uninstrumented plugins against an install (it tests the SDK's packaging); the two MPI
# recovery tests kill and replace mpirun ranks, where leak checking is off anyway
# (docs/reliability.md), and take 2.5 min each under ASan.

fuzz-smoke: setup
	@bash scripts/fuzz.sh smoke

bench: build
	@$(BUILD)/bin/hebbsim bench

format:
	@find core plugins tests bench examples -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

clean:
	@rm -rf $(BUILD) $(BUILD)-asan build-fuzz
