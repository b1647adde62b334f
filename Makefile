# The two commands of the README. Both install what is missing (Debian packages), then build.
#   make run    a timed autonomous mission and its scorecard:
#               make run [WORLD=file.world] [OUT=dir] [MINUTES=10] [START="x y yaw"] [SPEED=2]
#                        [ROBOTS=2 [START2="x y yaw"]] [SEARCH=0]
#   make test   every gtest, package rostest and top-level test/*.test; ends `N passed, N failed`
.PHONY: all deps build test run bench suite fuzz clean

OUT ?= out/mission
WORLD ?= worlds/yellow_arena.world
MINUTES ?= 10

all: build

deps:
	@scripts/install-deps

build: deps
	@scripts/build

test: build
	@scripts/run-tests

run: build
	@WORLD="$(WORLD)" OUT="$(OUT)" MINUTES="$(MINUTES)" START="$(START)" SPEED="$(SPEED)" ROBOTS="$(ROBOTS)" START2="$(START2)" SEARCH="$(SEARCH)" scripts/run-main

# Benchmarks (not tests): each prints its ratio against a baseline measured in the same run.
bench: build
	@scripts/bench

# The mission suite (a benchmark too): N random arenas from FIRST_SEED (2000 on: report seeds).
#   make suite [N=20] [FIRST_SEED=2000] [OUT=out/suite] [MINUTES=10]
suite: build
	@OUT="$(if $(filter out/mission,$(OUT)),out/suite,$(OUT))" MINUTES="$(MINUTES)" scripts/mission-suite $(or $(N),20) $(or $(FIRST_SEED),2000)

fuzz: deps
	@bench/fuzz_cube_decoder.sh

clean:
	rm -rf build devel
