# LAMMPS runs of the 20 flows in flows.tsv.
#   make -C lammps-inputs SCALE=ci                  all 20 flows
#   make -C lammps-inputs SCALE=small FLOW=planar-V1 one flow
#   NP=2 runs LAMMPS under mpirun; finished runs (a .done stamp) are not rerun; safe with -j.
SCALE ?= ci
NP    ?= 1
OUT   ?= ../results/$(SCALE)
FLOWS := $(shell awk -F'\t' '!/^\#/ && $$1 != "name" {print $$1}' flows.tsv)
FLOW  ?= $(FLOWS)
DECK  := in.flow material.lmp fixed-volume.lmp scale-$(SCALE).lmp run-flow.sh

.PHONY: all list
all: $(foreach f,$(FLOW),$(OUT)/$(f)/.done)

list:
	@echo $(FLOWS)

# flows whose P_wall comes from another flow's measured wall pressure wait for it (pairs FLOW:SOURCE)
FROM := $(shell awk -F'\t' '$$4 ~ /^from:/ {sub("from:", "", $$4); print $$1 ":" $$4}' flows.tsv)
$(foreach p,$(FROM),$(eval $(OUT)/$(word 1,$(subst :, ,$(p)))/.done: $(OUT)/$(word 2,$(subst :, ,$(p)))/.done))

$(OUT)/%/.done: $(DECK) flows.tsv
	@rm -rf $(OUT)/$*.tmp && mkdir -p $(OUT)
	@echo "lammps: $* ($(SCALE), np $(NP))"
	@/usr/bin/time -f "%e s wall, %U s user" -o $(OUT)/$*.tmp.time ./run-flow.sh $* $(SCALE) $(OUT)/$*.tmp $(NP) \
	  || { echo "lammps: $* failed, log in $(OUT)/$*.tmp/log.lammps" >&2; exit 1; }
	@mv $(OUT)/$*.tmp.time $(OUT)/$*.tmp/time.txt
	@rm -rf $(OUT)/$* && mv $(OUT)/$*.tmp $(OUT)/$* && touch $@
