# slamsph top-level commands. The README's contract: `make demo` and `make test`.
BUILD ?= build
JOBS ?= $(shell nproc)
CASE ?= cases/dambreak_small.toml
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: deps configure build demo test bench validate format clean

deps:
	@bash scripts/install-deps

configure: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@bash scripts/demo

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 1500

bench: build
	@BASE="$(BASE)" SET="$(SET)" bash scripts/bench

validate: build
	@bash scripts/validate

format:
	@clang-format-14 -i $$(git ls-files '*.hpp' '*.cpp')

clean:
	rm -rf $(BUILD)
