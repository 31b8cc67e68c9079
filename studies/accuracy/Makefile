# The accuracy-vs-cost study (issue 8): make -C studies/accuracy [-j2] (or `make accuracy-study` at the top).
# Stage 1: LAMMPS runs of runs.tsv (~3100 core-seconds). Stage 2: our tools over them, each knob's table.
OUT   ?= ../../results/accuracy
BUILD ?= ../../build
RUNS  := $(shell awk -F'\t' '!/^\#/ && $$1 != "id" {print $$1}' runs.tsv)

.PHONY: all runs
all: $(OUT)/README.md
runs: $(foreach r,$(RUNS),$(OUT)/runs/$(r)/.done)

# order-only: editing the run table must not silently redo an hour of LAMMPS (rm the stamp to rerun)
$(OUT)/runs/%/.done: | runs.tsv study-run.sh
	@echo "lammps: $*"
	@BUILD=$(abspath $(BUILD)) ./study-run.sh $* $(OUT)/runs/$* || { echo "lammps: $* failed, log in $(OUT)/runs/$*.tmp/log.lammps" >&2; exit 1; }
	@touch $@

# stage 2: our tools over the runs; reruns whenever the runs, the tools or the scripts change
$(OUT)/README.md: runs analyse.sh accuracy-cost.gp $(wildcard $(BUILD)/ngf-*)
	./analyse.sh $(OUT) $(BUILD)
