# ngf-tools: one entry point. `make demo` and `make test` install what is missing, build, and run.
BUILD   ?= build
JOBS    ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
DEMO    := results/demo
SAMPLES := planar-V1 gravity-P1-V1 chute-fv-60

.PHONY: bench-gate cell-study bundle-cell-study systematics bundle-systematics bundle-figures long-status ledger all deps build demo test test-asan fuzz bench bench-tools bench-memory bench-lammps install clean samples reproduce profiles bundle-profiles accuracy-study bundle-accuracy annulus-study
# the chain's intermediate files (LAMMPS stamps, layer data) are results, not temporaries: keep them
.SECONDARY:

all: build

deps:
	@scripts/install-deps

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# The main job on the bundled data: the ci dumps -> layer data -> steady profiles with equilibrium checks
# (short runs: strain ~4 over the window, hence --min-strain 1); then the 20 bundled profiles -> mu(I)
# and F(Phi) fits -> PDE solutions -> the comparison report and figures.
# the bundled profiles: the long scale's once all 20 are there (make bundle-profiles SCALE=long), else
# the small scale's (PROFILES=data-samples/profiles-small to choose)
PROFILES ?= $(if $(wildcard data-samples/profiles-long/*.profile.tsv),data-samples/profiles-long,data-samples/profiles-small)
PROFILES_DEMO := $(sort $(wildcard $(PROFILES)/*.profile.tsv))
demo: build
	@mkdir -p $(DEMO)/pde
	@for f in $(SAMPLES); do \
	  $(BUILD)/ngf-bin --quiet --meta data-samples/$$f/meta.$$f.txt data-samples/$$f/dump.$$f.txt.zst \
	    -o $(DEMO)/$$f.bins.h5 && \
	  $(BUILD)/ngf-average --check-equilibrium --min-strain 1 $(DEMO)/$$f.bins.h5 -o $(DEMO)/$$f.profile.tsv \
	    && echo "demo: $(DEMO)/$$f.profile.tsv" || exit 1; \
	done
	$(BUILD)/ngf-fit -q $(PROFILES_DEMO) -o $(DEMO)/parameters.tsv --report $(DEMO)/fit-report.md \
	  --collapse-data $(DEMO)/collapse.tsv
	@for p in $(PROFILES_DEMO); do f=$$(basename $$p .profile.tsv); \
	  $(BUILD)/ngf-pde-solve -q --params $(DEMO)/parameters.tsv $$p -o $(DEMO)/pde/$$f.pde.tsv 2> $(DEMO)/pde/$$f.log \
	    || grep -q "fewer than 3 layers" $(DEMO)/pde/$$f.log || { cat $(DEMO)/pde/$$f.log; exit 1; }; \
	done
	$(BUILD)/ngf-compare -q --params $(DEMO)/parameters.tsv $$(for p in $(DEMO)/pde/*.pde.tsv; do printf -- '--pde %s ' $$p; done) \
	  $(PROFILES_DEMO) \
	  -o $(DEMO)/summary.tsv --report $(DEMO)/report.md --figures $(DEMO)/figures --headline $(DEMO)/headline.tsv
	@# the incline study: the stopping brackets measured so far against NGF's h_stop from this fit and A, and
	@# the bundled steady inclines' profiles against the PDE with the same A and the local rheology; A's
	@# systematic spread from the bundled systematics table (the same baseline analysis as this fit); the
	@# brackets redone under another protocol (a larger cell, a stricter criterion), each against its angle's
	@# baseline bracket
	@m=$$(grep -l '^#h_stop' studies/incline/data/hstop-*.tsv 2> /dev/null); if [ -n "$$m" ]; then \
	  $(BUILD)/ngf-hstop --params $(DEMO)/parameters.tsv --headline $(DEMO)/headline.tsv --measured $$m \
	    $$([ -f data-samples/systematics/analysis.tsv ] && echo --systematics data-samples/systematics/analysis.tsv) \
	    $$(for p in $(wildcard data-samples/incline/*.profile.tsv); do printf -- '--steady %s ' $$p; done) \
	    $$(v=$$(grep -l '^#h_stop' studies/incline/data/variants/*.tsv 2> /dev/null); [ -z "$$v" ] || echo --variant $$v) \
	    -o $(DEMO)/hstop.tsv --report $(DEMO)/hstop-report.md --figures $(DEMO)/hstop && \
	  echo "demo: $(DEMO)/hstop-report.md, $(DEMO)/hstop/hstop.png (h_stop: DEM against NGF and the local rheology)"; fi
	@# the annulus (issue 45): the bundled annular flows' profiles against NGF in r (this fit and A) and the local rheology
	@a=$$(ls data-samples/annulus/*.profile.tsv 2> /dev/null); set -f; if [ -n "$$a" ]; then \
	  $(BUILD)/ngf-annulus --params $(DEMO)/parameters.tsv --headline $(DEMO)/headline.tsv $$a \
	    $$(for p in $$a; do printf -- "--wall-torques %s/parts/torque.part-*.txt " $${p%.profile.tsv}; done) --report $(DEMO)/annulus.md \
	    --figures $(DEMO)/annulus -o $(DEMO)/annulus.tsv && \
	  echo "demo: $(DEMO)/annulus.md, $(DEMO)/annulus/annulus_omega.png (annular shear: DEM against NGF and the local rheology)"; fi
	@if [ -f data-samples/systematics/cost.tsv ]; then \
	  gnuplot -e "data='data-samples/systematics/cost.tsv'; out='$(DEMO)/figures/cost.png'" studies/systematics/cost.gp && \
	  echo "demo: $(DEMO)/figures/cost.png (the headline numbers against CPU hours, data-samples/systematics/cost.tsv)"; fi
	@echo "demo: $(DEMO)/report.md, $(DEMO)/fit-report.md, figures in $(DEMO)/figures/"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# the whole ctest suite under AddressSanitizer + UndefinedBehaviorSanitizer; a sanitizer report exits 99,
# which no test expects; CI runs it after make test. Excluded: the LAMMPS tests (they test lmp, not our
# code) and the systematics reproduction (the bundled numbers to 1e-8, which a sanitizer build's other
# optimisation need not meet, and ~15 min there; its code runs in the other tests), the cell study's
# verdicts (a script over the same tools, ~2 min here and many times that there) and the RSS gate (a
# sanitizer's shadow memory is not ngf-bin's)
test-asan: deps
	cmake --preset asan
	cmake --build build-asan -j $(JOBS)
	cd build-asan && ASAN_OPTIONS=detect_leaks=1:exitcode=99 UBSAN_OPTIONS=halt_on_error=1:exitcode=99:print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -E "lammps|^systematics$$|^cell-study$$|^bench-gate-rss$$"

# libFuzzer on the dump and table readers (clang, ASan + UBSan); not part of CI
FUZZ_SECONDS ?= 600
fuzz: build
	tests/fuzz/run.sh $(FUZZ_SECONDS)

# every benchmark (~40 min; run it on an idle machine): our tools, then LAMMPS
bench: bench-tools bench-lammps

# ngf-bin against the parse floor on two dump shapes, interleaved; fails on a slowdown, a lost second
# thread or memory that grows with the file (issue 28; on an idle machine)
bench-gate: build
	tests/bench/bench-gate.sh $(BUILD)

# the reader microbenchmark, the PDE solver (Newton against time stepping), ngf-bin's throughput on
# text/gz/zst/binary beside cat, a bare parsing loop, numpy and MDAnalysis (~5 min)
bench-tools: build bench-gate
	$(BUILD)/tests/bench/ngf_bench_reader
	tests/bench/bench-pde.sh $(BUILD)
	tests/bench/bench-ngf-bin.sh $(BUILD)

# peak RSS of ngf-bin on 1x, 4x, 16x frames of a synthetic dump streamed through a pipe (~1.4 GB)
bench-memory: build
	tests/bench/bench-memory.sh $(BUILD)

# LAMMPS cost per atom-step: the decks with each unneeded effect on, each family at each scale, and an
# in.chute stand-in (~35 min: 15 for the effects, 18 for the scales)
bench-lammps: deps
	tests/bench/bench-lammps.sh

# The accuracy-vs-cost study (issue 8): 14 LAMMPS runs (4187 CPU s on 2026-12-22), then our
# tools over them and ngf-study accuracy; tables, plot and report in results/accuracy/README.md. Finished runs are kept.
accuracy-study: build
	$(MAKE) -C studies/accuracy -j $(JOBS) OUT=$(abspath results/accuracy) BUILD=$(abspath $(BUILD))

# every headline number with its systematic error, the window's halves and the cost curve (issue 30;
# studies/systematics/run.sh: the 20 long chains' committed parts through the tools over each analysis
# variant, ~3.5 min here, no LAMMPS); bundle-systematics keeps its tables in data-samples/systematics
systematics: build
	studies/systematics/run.sh $(BUILD) results/systematics
# the annulus study (issue 45; studies/annulus/README.md): each chain's committed parts as a profile, bundled in
# data-samples/annulus, and their comparison with NGF and the local rheology under the demo's fit and A (no LAMMPS)
annulus-study: demo
	studies/annulus/analyse.sh $(BUILD) $(DEMO)/parameters.tsv $(DEMO)/headline.tsv results/annulus
# the cell study's tables from its committed chains (studies/cell/README.md; no LAMMPS; ~25 min of one core
# the first time, for the spread over the analysis variants, then a few minutes per new part)
cell-study: build
	studies/cell/analyse.sh $(BUILD) results/cell-study
# the cell study's runs as profiles (each run's parts so far; the cuts of the bases are rebuilt by
# cell-study) and its tables, kept in data-samples/profiles-cell
bundle-cell-study: cell-study
	@mkdir -p data-samples/profiles-cell
	@for id in $$(awk -F'\t' '!/^#/ && $$1 != "id" {print $$1}' studies/cell/runs.tsv); do \
	  [ ! -f results/cell-study/$$id.profile.tsv ] || cp results/cell-study/$$id.profile.tsv data-samples/profiles-cell/; done
	@cp results/cell-study/flow.md results/cell-study/planar.md results/cell-study/core.md results/cell-study/verdicts.md results/cell-study/summary.md data-samples/profiles-cell/
	@echo "bundle-cell-study: data-samples/profiles-cell/"
SYSTEMATICS_FILES := analysis.tsv analysis.md windows.tsv windows.md cost.tsv cost-notes.md
bundle-systematics: systematics
	@mkdir -p data-samples/systematics
	@for f in $(SYSTEMATICS_FILES); do cp results/systematics/$$f data-samples/systematics/$$f; done
	@echo "bundle-systematics: data-samples/systematics/"

# the last study's report and plot, kept in the repository (results/ is not)
bundle-accuracy: results/accuracy/README.md
	sed 's|(accuracy-cost.png)|(figures/accuracy-cost.png)|' results/accuracy/README.md > docs/accuracy-study.md
	cp results/accuracy/accuracy-cost.png docs/figures/accuracy-cost.png

install: build
	cmake --install $(BUILD) $(if $(PREFIX),--prefix $(PREFIX))

# Regenerates data-samples/ from the decks (ci scale, ~10 s per flow).
samples: build
	@for f in $(SAMPLES); do \
	  rm -rf results/samples/$$f && lammps-inputs/run-flow.sh $$f ci results/samples/$$f && \
	  mkdir -p data-samples/$$f && cp results/samples/$$f/dump.$$f.txt.zst results/samples/$$f/meta.$$f.txt \
	     results/samples/$$f/log.lammps data-samples/$$f/ || exit 1; \
	done

# ---- reproduction: LAMMPS runs of the 20 flows, then the chain, one directory per flow.
#   make reproduce SCALE=ci|small|long|paper [NP=2]; incremental (finished steps are not redone), -j safe.
#   The LAMMPS runs are chains (lammps-inputs/run-flow.sh): a stopped make resumes them. The long
#   scale's runs live in data-samples/long (kept in the repository: checkpoints, layer data, ledgers);
#   the others in results/SCALE.
SCALE ?= small
NP    ?= 1
RUN   ?= results/$(SCALE)
LRUN_long := data-samples/long
LRUN  := $(or $(LRUN_$(SCALE)),$(RUN))
FLOWS := $(shell awk -F'\t' '!/^\#/ && $$1 != "name" {print $$1}' lammps-inputs/flows.tsv)
# the ci runs are short (strain ~4 over the window): their layers are not held to the paper's 25
MIN_STRAIN_ci    := 1
MIN_STRAIN_small := 25
MIN_STRAIN_long  := 25
MIN_STRAIN_paper := 25
MIN_STRAIN ?= $(MIN_STRAIN_$(SCALE))

# the long scale's parts become layer data as they finish (the tools must be built first)
$(LRUN)/%/.done: | $(if $(filter long,$(SCALE)),build)
	$(MAKE) -C lammps-inputs SCALE=$(SCALE) NP=$(NP) FLOW=$* OUT=$(abspath $(LRUN))

# a flow that takes its wall pressure from another waits for it here too (else make -j would start
# the source flow twice: once here, once inside the sub-make)
FROM := $(shell awk -F'\t' '$$4 ~ /^from:/ {sub("from:", "", $$4); print $$1 ":" $$4}' lammps-inputs/flows.tsv)
$(foreach p,$(FROM),$(eval $(LRUN)/$(word 1,$(subst :, ,$(p)))/.done: $(LRUN)/$(word 2,$(subst :, ,$(p)))/.done))

# layer data: the run's parts (chains with NGF_BIN: parts/part-*.bins.h5), else one file from its dump
$(RUN)/%/bins.list: $(LRUN)/%/.done | build
	@mkdir -p $(RUN)/$*
	@if ls $(LRUN)/$*/parts/part-*.bins.h5 > /dev/null 2>&1; then ls $(LRUN)/$*/parts/part-*.bins.h5 > $@; \
	else $(BUILD)/ngf-bin --quiet --meta $(LRUN)/$*/meta.$*.txt $(LRUN)/$*/dump.$*.txt.zst -o $(RUN)/$*/bins.h5 && \
	  echo $(RUN)/$*/bins.h5 > $@; fi

# the equilibrium report goes next to the profile; a failed check (exit 3) does not stop the chain
$(RUN)/%/profile.tsv: $(RUN)/%/bins.list
	@{ $(BUILD)/ngf-average --check-equilibrium --min-strain $(MIN_STRAIN) $$(cat $<) -o $@ 2> $(RUN)/$*/equilibrium.txt \
	   || [ $$? -eq 3 ]; } || { cat $(RUN)/$*/equilibrium.txt; exit 1; }
	@head -1 $(RUN)/$*/equilibrium.txt

profiles: $(foreach f,$(FLOWS),$(RUN)/$(f)/profile.tsv)

$(RUN)/fit/parameters.tsv: $(foreach f,$(FLOWS),$(RUN)/$(f)/profile.tsv) | build
	@mkdir -p $(RUN)/fit
	$(BUILD)/ngf-fit -q $(foreach f,$(FLOWS),$(RUN)/$(f)/profile.tsv) --report $(RUN)/fit/report.md \
	  --collapse-data $(RUN)/fit/collapse.tsv -o $@

# a flow with fewer than 3 unflagged layers has no PDE interval: its stamp records that
$(RUN)/%/pde.done: $(RUN)/%/profile.tsv $(RUN)/fit/parameters.tsv
	@rm -f $(RUN)/$*/pde.tsv
	@$(BUILD)/ngf-pde-solve --params $(RUN)/fit/parameters.tsv $< -o $(RUN)/$*/pde.tsv 2> $(RUN)/$*/pde.log \
	  || grep -q "fewer than 3 layers" $(RUN)/$*/pde.log || { cat $(RUN)/$*/pde.log; exit 1; }
	@cat $(RUN)/$*/pde.log; touch $@

$(RUN)/compare/summary.tsv: $(foreach f,$(FLOWS),$(RUN)/$(f)/pde.done)
	@mkdir -p $(RUN)/compare
	$(BUILD)/ngf-compare -q --params $(RUN)/fit/parameters.tsv $$(for p in $(RUN)/*/pde.tsv; do printf -- '--pde %s ' $$p; done) \
	  $(foreach f,$(FLOWS),$(RUN)/$(f)/profile.tsv) -o $@ --report $(RUN)/compare/report.md --figures $(RUN)/compare

reproduce: $(RUN)/compare/summary.tsv
	@echo "reproduce: $(RUN)/compare/report.md, $(RUN)/fit/report.md"

# the bundled profiles (data-samples/profiles-SCALE) from a finished reproduction (small, long)
bundle-profiles: $(foreach f,$(FLOWS),$(RUN)/$(f)/profile.tsv)
	@mkdir -p data-samples/profiles-$(SCALE)
	@for f in $(FLOWS); do cp $(RUN)/$$f/profile.tsv data-samples/profiles-$(SCALE)/$$f.profile.tsv; done

# the demo's figures for the README: docs/figures/long-*.png when the demo ran on the long profiles,
# small-*.png otherwise
FIGURES_TAG = $(if $(findstring profiles-long,$(PROFILES)),long,small)
bundle-figures: demo
	@for f in $(DEMO)/figures/*.png; do cp $$f docs/figures/$(FIGURES_TAG)-$$(basename $$f); done
	@for f in $(wildcard $(DEMO)/hstop/*.png); do cp $$f docs/figures/incline-$$(basename $$f); done
	@echo "bundle-figures: docs/figures/$(FIGURES_TAG)-*.png, docs/figures/incline-*.png"

# where the long runs stand against issue 14's targets: the finished chains' profiles (the others'
# small-scale ones), ngf-fit on the 20, a per-flow table and the targets (results/long-status/README.md, and
# into data-samples/README.md between its long-status markers)
long-status: build
	@mkdir -p results/long-status
	@scripts/long-status.sh $(BUILD) results/long-status > results/long-status/README.md.tmp 2>&1 || { cat results/long-status/README.md.tmp; exit 1; }
	@mv results/long-status/README.md.tmp results/long-status/README.md && cat results/long-status/README.md
	@scripts/splice.sh long-status data-samples/README.md < results/long-status/README.md

# the long chains' CPU ledger into data-samples/README.md (between the ledger markers)
# (each table whole before it is spliced in: a ledger that fails changes nothing)
ledger: build
	@scripts/ledger.sh data-samples/long > data-samples/.ledger.md && scripts/splice.sh ledger data-samples/README.md < data-samples/.ledger.md
	@if [ -d data-samples/cell-study ]; then scripts/ledger.sh data-samples/cell-study > data-samples/.ledger.md && \
	  scripts/splice.sh cell-ledger data-samples/README.md < data-samples/.ledger.md; fi
	@studies/incline/ledger.sh > data-samples/.ledger.md && scripts/splice.sh incline-ledger studies/incline/README.md < data-samples/.ledger.md
	@if [ -d data-samples/annulus ]; then scripts/ledger.sh data-samples/annulus > data-samples/.ledger.md && \
	  scripts/splice.sh annulus-ledger studies/annulus/README.md < data-samples/.ledger.md; fi
	@rm -f data-samples/.ledger.md

clean:
	rm -rf $(BUILD) results
