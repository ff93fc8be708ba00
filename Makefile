# ShadeKit: the two commands. `make demo` and `make test` install what is missing (Debian
# packages, as root), configure and build in build/, then run the gallery or the test suite.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
SETUP := scripts/setup-debian.sh

.PHONY: all setup configure build demo test bench clean

all: build

setup:
	bash $(SETUP)

$(BUILD_DIR)/build.ninja:
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: setup $(BUILD_DIR)/build.ninja

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# Renders every scene of Data/Scenes into out/gallery/ and lists what it wrote.
demo: build
	env -u DISPLAY bash scripts/render-gallery.sh $(BUILD_DIR)/bin/shadekit Data/Scenes out/gallery
	env -u DISPLAY $(BUILD_DIR)/bin/shadekit bench --quick --out out/bench | tail -4
	python3 scripts/summarize-study.py out/bench/results.csv

# The whole suite, headless (DISPLAY unset: the EGL window).
test: build
	cd $(BUILD_DIR) && env -u DISPLAY ctest --output-on-failure -j $(JOBS)

# Benchmarks are not tests: EGL window against VTK's X window under Xvfb.
bench: build
	bash scripts/bench.sh $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR) out
