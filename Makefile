# The two commands of the README. Both install what is missing (Debian packages), then build.
#   make run    a mission (today: robot model, nodelet manager and an off-screen rviz screenshot)
#   make test   every gtest, package rostest and top-level test/*.test; ends `N passed, N failed`
.PHONY: all deps build test run bench fuzz clean

OUT ?= out/run

all: build

deps:
	@scripts/install-deps

build: deps
	@scripts/build

test: build
	@scripts/run-tests

run: build
	@scripts/run-main "$(OUT)"

# Benchmarks (not tests): each prints its ratio against a baseline measured in the same run.
bench: build
	@scripts/bench

fuzz: deps
	@bench/fuzz_cube_decoder.sh

clean:
	rm -rf build devel
