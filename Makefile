# Quick start: `make demo` runs the default experiment, `make test` runs the tests.
# Both install what is missing (Debian packages) and build first.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: all setup configure build demo test bench format clean

all: build

setup:
	@bash scripts/setup.sh

configure: setup
	@[ -f $(BUILD)/build.ninja ] || cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@bash scripts/demo.sh $(BUILD)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	@$(BUILD)/bin/hebbsim bench

format:
	@find core plugins tests bench examples -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

clean:
	@rm -rf $(BUILD)
