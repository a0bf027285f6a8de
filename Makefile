# What a new user types: `make demo` and `make test`. Each does the whole set-up on a fresh
# Debian 12 machine (dependencies, a Release configure in build/, the build) first.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CTEST_FLAGS ?= --output-on-failure -j $(JOBS)

.PHONY: all deps configure build test test-long demo bench python-install clean

all: build

deps:
	./scripts/install-deps

$(BUILD_DIR)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release

configure: $(BUILD_DIR)/CMakeCache.txt

build: deps configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The default suite: everything but the long evaluations.
test: build
	cd $(BUILD_DIR) && ctest $(CTEST_FLAGS) -LE long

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
	rm -rf $(BUILD_DIR)
