# What a new user types: `make demo` and `make test`. Each does the whole set-up on a fresh
# Debian 12 machine (dependencies, a Release configure in build/, the build) first.
BUILD_DIR ?= build
# The sanitized tree (CMakePresets.json "asan": clang, ASan + UBSan, libFuzzer's binaries).
ASAN_DIR ?= build-asan
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?=
JOBS ?= $(shell nproc)
CTEST_FLAGS ?= --output-on-failure -j $(JOBS)

.PHONY: all deps configure build fuzz-build test test-long test-asan fuzz demo bench python-install clean

all: build

deps:
	./scripts/install-deps

$(BUILD_DIR)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release

configure: $(BUILD_DIR)/CMakeCache.txt

build: deps configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

$(ASAN_DIR)/CMakeCache.txt: | deps
	cmake --preset asan

# The libFuzzer binaries (fuzz/), in the sanitized tree.
fuzz-build: deps $(ASAN_DIR)/CMakeCache.txt
	cmake --build $(ASAN_DIR) -j $(JOBS) --target fuzz_targets

# The default suite: everything but the long evaluations, then a bounded run of each fuzz
# target (ctest label fuzz: STEREOTRACK_FUZZ_RUNS inputs each).
test: build fuzz-build
	cd $(BUILD_DIR) && ctest $(CTEST_FLAGS) -LE long
	cd $(ASAN_DIR) && ctest $(CTEST_FLAGS) -L fuzz

# The sanitized suite (ctest label asan), built with AddressSanitizer and UBSan: the shared
# layers' unit tests, the fuzz regression replay and the binary's I/O tests (bad input, live
# streams, sockets, serial). The applications' accuracy tests run 10-100x slower under the
# sanitizers and are left out (README "Reliability").
test-asan: deps $(ASAN_DIR)/CMakeCache.txt
	cmake --build $(ASAN_DIR) -j $(JOBS)
	cd $(ASAN_DIR) && ctest $(CTEST_FLAGS) -L asan

# Longer fuzzing: FUZZ_SECONDS per target (all of them, or FUZZ_TARGETS="csv pen ...").
fuzz: fuzz-build
	./scripts/fuzz --build $(ASAN_DIR) --seconds $(FUZZ_SECONDS) $(FUZZ_TARGETS)

# The long evaluations only (ctest label `long`).
test-long: build
	cd $(BUILD_DIR) && ctest $(CTEST_FLAGS) -L long

demo: build
	./$(BUILD_DIR)/stereotrack demo

bench: build
	./$(BUILD_DIR)/bench/camera_bench
	./$(BUILD_DIR)/bench/render_bench
	./$(BUILD_DIR)/bench/pen_bench
	./$(BUILD_DIR)/bench/ball_bench
	PYTHONPATH=$(BUILD_DIR)/python /usr/bin/python3 bench/python_pen_bench.py
	PYTHONPATH=$(BUILD_DIR)/python /usr/bin/python3 bench/python_timing_bench.py

# The Python module into the active venv (or PYTHON=...): README "Python".
python-install: build
	./scripts/install-python $(BUILD_DIR)/python $(PYTHON)

clean:
	rm -rf $(BUILD_DIR) $(ASAN_DIR)
