# ngf-tools: one entry point. `make demo` and `make test` install what is missing, build, and run.
BUILD   ?= build
JOBS    ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
DEMO    := results/demo
SAMPLES := planar-V1 gravity-P1-V1 chute-fv-60

.PHONY: all deps build demo test bench install clean samples

all: build

deps:
	@scripts/install-deps

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# The main job on the bundled samples: dumps -> layer data -> steady profiles with equilibrium checks.
# (The ci samples are short: strain ~4 over the window, hence --min-strain 1.)
demo: build
	@mkdir -p $(DEMO)
	@for f in $(SAMPLES); do \
	  $(BUILD)/ngf-bin --quiet --meta data-samples/$$f/meta.$$f.txt data-samples/$$f/dump.$$f.txt.zst \
	    -o $(DEMO)/$$f.bins.h5 && \
	  $(BUILD)/ngf-average --check-equilibrium --min-strain 1 $(DEMO)/$$f.bins.h5 -o $(DEMO)/$$f.profile.tsv \
	    && echo "demo: $(DEMO)/$$f.profile.tsv" || exit 1; \
	done

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/tests/bench/ngf_bench_reader
	tests/bench/bench-ngf-bin.sh $(BUILD)

install: build
	cmake --install $(BUILD)

# Regenerates data-samples/ from the decks (ci scale, ~10 s per flow).
samples: build
	@for f in $(SAMPLES); do \
	  rm -rf results/samples/$$f && lammps-inputs/run-flow.sh $$f ci results/samples/$$f && \
	  mkdir -p data-samples/$$f && cp results/samples/$$f/dump.$$f.txt.zst results/samples/$$f/meta.$$f.txt \
	     results/samples/$$f/log.lammps data-samples/$$f/ || exit 1; \
	done

clean:
	rm -rf $(BUILD) results
