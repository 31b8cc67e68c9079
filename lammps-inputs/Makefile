# LAMMPS runs of the 20 flows in flows.tsv, each a chain that survives any stop (run-flow.sh).
#   make -C lammps-inputs SCALE=ci                  all 20 flows
#   make -C lammps-inputs SCALE=small FLOW=planar-V1 one flow
#   make -C lammps-inputs SCALE=long                the long runs (in data-samples/long: they are kept)
#   NP=2 runs LAMMPS under mpirun; safe with -j. A stopped run (Ctrl-C, a kill, a lost machine) is
#   resumed from its latest checkpoint by the next make; a finished run (a .done stamp) is not rerun,
#   even when a deck changes (the run keeps the deck it ran in OUTDIR/deck): remove its directory to redo.
#   The long scale needs the tools built (NGF_BIN: each sampled part becomes layer data at once); a
#   finished long run drops its checkpoints (its files are committed: ~0.5 MB each, and nothing goes on
#   from them).
SCALE ?= ci
NP    ?= 1
OUT_long := ../data-samples/long
OUT   ?= $(or $(OUT_$(SCALE)),../results/$(SCALE))
FLOWS := $(shell awk -F'\t' '!/^\#/ && $$1 != "name" {print $$1}' flows.tsv)
FLOW  ?= $(FLOWS)
NGF_BIN_long := $(abspath ../build/ngf-bin)
export NGF_BIN ?= $(NGF_BIN_$(SCALE))
# keep the part dumps too (NGF_KEEP_DUMPS=1: in OUTDIR/parts/kept/, never committed)
export NGF_KEEP_DUMPS

.PHONY: all list slurm
all: $(foreach f,$(FLOW),$(OUT)/$(f)/.done)

list:
	@echo $(FLOWS)

# the batch-cluster route: per flow a chain of wall-time-limited legs and a finishing job (slurm-chain.sh)
#   make -C lammps-inputs slurm SCALE=paper [FLOW=...] [NP=16] [WALLTIME=120] [LEGS=8] [SBATCH="--partition=x"]
WALLTIME ?= 120
LEGS     ?= 8
SBATCH   ?=
slurm:
	./slurm-chain.sh --np $(NP) --walltime $(WALLTIME) --legs $(LEGS) --sbatch "$(SBATCH)" $(SCALE) $(OUT) $(FLOW)


# flows whose P_wall comes from another flow's measured wall pressure wait for it (pairs FLOW:SOURCE)
FROM := $(shell awk -F'\t' '$$4 ~ /^from:/ {sub("from:", "", $$4); print $$1 ":" $$4}' flows.tsv)
$(foreach p,$(FROM),$(eval $(OUT)/$(word 1,$(subst :, ,$(p)))/.done: $(OUT)/$(word 2,$(subst :, ,$(p)))/.done))

$(OUT)/%/.done: | flows.tsv
	@mkdir -p $(OUT)
	@echo "lammps: $* ($(SCALE), np $(NP))"
	@rc=0; ./run-flow.sh $* $(SCALE) $(OUT)/$* $(NP) || rc=$$?; \
	  if [ $$rc -eq 75 ]; then echo "lammps: $* stopped before the end: make again to resume" >&2; exit 1; fi; \
	  [ $$rc -eq 0 ] || { echo "lammps: $* failed, logs in $(OUT)/$*/" >&2; exit 1; }
	$(if $(filter long,$(SCALE)),@rm -f $(OUT)/$*/chain/ckpt_*)
	@touch $@
