# ShadeKit: the two commands. `make demo` and `make test` install what is missing (Debian
# packages, as root), configure and build in build/, then run the gallery or the test suite.
BUILD_DIR ?= build
# The readers alone, built with clang for libFuzzer with ASan and UBSan (make test's fuzzing stage).
FUZZ_DIR ?= build-fuzz
# Everything built with ASan and UBSan (make test-sanitize; CI runs it after make test).
SANITIZE_DIR ?= build-sanitize
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
FUZZ_SECONDS ?= 300
SETUP := scripts/setup-debian.sh

.PHONY: all setup configure build demo test test-sanitize fuzz fuzz-build bench clean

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

# The format check (scripts/check-format.sh), the whole suite, headless (DISPLAY unset: the EGL
# window); then the fuzzing stage: the unit tests of the readers under ASan and UBSan, every fuzz
# target over its corpus and for 10 s.
test: build fuzz-build
	bash scripts/check-format.sh
	cd $(BUILD_DIR) && env -u DISPLAY ctest --output-on-failure -j $(JOBS)
	cd $(FUZZ_DIR) && env -u DISPLAY ctest --output-on-failure -j $(JOBS)

$(FUZZ_DIR)/build.ninja:
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHADEKIT_FUZZ=ON

fuzz-build: setup $(FUZZ_DIR)/build.ninja
	cmake --build $(FUZZ_DIR) -j $(JOBS)

# Each fuzz target for FUZZ_SECONDS (make fuzz FUZZ_SECONDS=3600), with a table of what ran.
fuzz: fuzz-build
	bash scripts/fuzz.sh $(FUZZ_DIR) $(FUZZ_SECONDS)

# The whole suite again, built with AddressSanitizer and UndefinedBehaviorSanitizer.
# -O1 -g1 (line tables, enough for the sanitizers' stack traces) halves the time to build CGAL's
# templates against -O2 -g.
SANITIZE_FLAGS := -O1 -g1 -DNDEBUG
$(SANITIZE_DIR)/build.ninja:
	cmake -S . -B $(SANITIZE_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHADEKIT_SANITIZE=ON \
	  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=$(SANITIZE_FLAGS)" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=$(SANITIZE_FLAGS)" \
	  -DSHADEKIT_BENCHMARKS=OFF $(CMAKE_FLAGS)

test-sanitize: setup $(SANITIZE_DIR)/build.ninja
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && env -u DISPLAY ctest --output-on-failure -j $(JOBS)

# Benchmarks are not tests: EGL window against VTK's X window under Xvfb.
bench: build
	bash scripts/bench.sh $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR) $(FUZZ_DIR) $(SANITIZE_DIR) out
