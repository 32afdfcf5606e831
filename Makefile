# The two commands of the README: `make run` and `make test`. Everything else is for developers.
# Keep the build log readable: the nested makes under cmake --build need not announce their directories.
MAKEFLAGS += --no-print-directory
JOBS  ?= $(shell nproc)
BUILD ?= build/release
WERROR ?= $(if $(CI),ON,OFF)
EXPERIMENT ?= experiments/peg_ring_paper.json
RUN_OUT ?= out/peg_ring
# The interpreter whose Debian packages (NumPy, scikit-learn, PyTorch) scripts/install-deps installs.
PYTHON ?= $(if $(wildcard /usr/bin/python3),/usr/bin/python3,python3)

.PHONY: deps configure build run test bench sanitize fuzz format clean

deps:
	@scripts/install-deps

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DSKILL_WERROR=$(WERROR) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

run: build
	@scripts/run-default $(BUILD)/harness/harness $(EXPERIMENT) $(RUN_OUT)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: configure
	@cmake --build $(BUILD) -j $(JOBS) --target benchmarks skill_harness_core
	@for b in $(BUILD)/tests/bench/bench_*; do echo "== $$b"; $$b; done
	@echo "== python/bench/bench_overhead.py"; PYTHONPATH=$(BUILD)/python $(PYTHON) python/bench/bench_overhead.py

# Without precompiled headers or unity batches: besides the sanitizers, this tree checks that every file includes
# what it uses (the PCH force-includes nlohmann/json, Eigen and Catch2 everywhere else).
# Line tables only (-g1): sanitizer reports keep file:line, and the tree compiles without full debug info.
sanitize: deps
	@cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
	  -DSKILL_SANITIZE=ON -DSKILL_BUILD_BENCH=OFF -DSKILL_PCH=OFF -DSKILL_UNITY_TESTS=OFF \
	  -DSKILL_WERROR=$(WERROR) >/dev/null
	@cmake --build build/asan -j $(JOBS)
	@cd build/asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS)

# The libFuzzer targets (tests/fuzz; clang, ASan + UBSan, tree build/fuzz), FUZZ_SECONDS each (default 60).
fuzz: deps
	@scripts/fuzz $(FUZZ_SECONDS)

format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	@rm -rf build
