# Every table of the catalogs: for each tractor x soil x preset, the duty cycle (lock to lock and
# back at 1 kHz), its look-up table as tsv (+ provenance sidecar) and tdms, and the table's plot;
# plus the paper's Fig. 5.1 and Fig. 5.2, the flexible tyre across the inflation pressure, and the
# library of axles (the T6.180's three layouts, each trapezoid in plan view), and the transient
# contact's steering while driving.
#
#   make -C share/tables -j2                      # with the tools of build/apps
#   make -C share/tables BIN=/usr/local/bin       # with installed tools
#   make -C share/tables OUT=/tmp/tables          # somewhere else
#
# Incremental: each output depends on exactly the catalogs and tools it is made from, so a
# changed soil rebuilds only its tables. Safe under make -j: every rule writes its own files,
# atomically (the tools' -o; gnuplot through a temporary file). Deterministic: no clocks.

ROOT     := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../..)
BIN      ?= $(ROOT)/build/apps
CATALOG  ?= $(ROOT)
OUT      ?= $(ROOT)/build/tables
GNUPLOT  ?= gnuplot
PLOTS    := $(ROOT)/share/plots
BENCH    := $(CATALOG)/share/bench/paper-platform.json
# A tractor whose steering system has a differential cylinder is tested on a bench that
# describes it (share/doc/model.md section 13); every other tractor on the paper's platform.
BENCH_t6-180-trapezoid := $(CATALOG)/share/bench/differential-platform.json
bench_of = $(or $(BENCH_$(1)),$(BENCH))
# Lock to lock at 180 deg/s of steering wheel sweeps the paper's axle (3.78 turns) in 7.6 s. The
# trapezoids need about 8 turns: at 360 deg/s their sweep takes about as long (and the tables,
# which depend on the direction of motion, not its speed, come out the same at half the samples).
RATE_t6-180-trapezoid     := 360
RATE_t6-180-twin-cylinder := 360
rate_of = $(or $(RATE_$(1)),180)
TRACTORS := $(sort $(basename $(notdir $(wildcard $(CATALOG)/tractors/*.json))))
SOILS    := $(sort $(basename $(notdir $(wildcard $(CATALOG)/soils/*.json))))
PRESETS  := paper extended
# The paper's two tractors, which Fig. 5.2 and the inflation figure show (the axle variants of
# the T6.180 carry its load and tyre, so their sweeps would be the T6.180's).
PAPER_TRACTORS := t4-75-4rm t6-180

SOIL_SINKAGE  := $(BIN)/soil-sinkage
DUTYCYCLE_GEN := $(BIN)/dutycycle-gen
LUT_EXPORT    := $(BIN)/lut-export
AXLE_KIN      := $(BIN)/axle-kin

# Tractors with a steering trapezoid get a plan view of their linkage (share/doc/axles.md).
TRAPEZOIDS := $(sort $(basename $(notdir $(shell grep -lE '"type": *"(single|twin)-cylinder"' $(CATALOG)/tractors/*.json))))
# The library of axles compared on one soil (the T6.180 with each layout).
AXLES_SOIL := fertile-loam
AXLES      := t6-180 t6-180-trapezoid t6-180-twin-cylinder

CASES := $(foreach t,$(TRACTORS),$(foreach s,$(SOILS),$(foreach p,$(PRESETS),$(t)_$(s)_$(p))))

.PHONY: all tables figures clean
.DELETE_ON_ERROR:

all: tables figures
tables: $(foreach c,$(CASES),$(OUT)/$(c).tsv $(OUT)/$(c).tdms $(OUT)/$(c).svg)
figures: $(OUT)/fig5.1.svg $(OUT)/fig5.2.svg $(OUT)/inflation.svg $(OUT)/axles.svg \
  $(foreach t,$(TRAPEZOIDS),$(OUT)/plan-$(t).svg) $(OUT)/transient.svg

$(OUT):
	mkdir -p $@

# case tractor soil preset
define CASE
$(OUT)/$(1)_$(2)_$(3).dc.csv: $(CATALOG)/tractors/$(1).json $(CATALOG)/soils/$(2).json $(call bench_of,$(1)) $(DUTYCYCLE_GEN) | $(OUT)
	$(DUTYCYCLE_GEN) --soil $(CATALOG)/soils/$(2).json --tractor $(CATALOG)/tractors/$(1).json \
	  --bench $(call bench_of,$(1)) --model $(3) --maneuver lock-to-lock --return \
	  --wheel-rate-deg-per-s $(call rate_of,$(1)) -o $$@
$(OUT)/$(1)_$(2)_$(3).tsv: $(OUT)/$(1)_$(2)_$(3).dc.csv $(call bench_of,$(1)) $(LUT_EXPORT)
	$(LUT_EXPORT) --input $$< --bench $(call bench_of,$(1)) --format tsv -o $$@ 2> $$@.summary.txt
$(OUT)/$(1)_$(2)_$(3).tdms: $(OUT)/$(1)_$(2)_$(3).dc.csv $(call bench_of,$(1)) $(LUT_EXPORT)
	$(LUT_EXPORT) --input $$< --bench $(call bench_of,$(1)) --format tdms -o $$@ 2> /dev/null
$(OUT)/$(1)_$(2)_$(3).svg: $(OUT)/$(1)_$(2)_$(3).tsv $(PLOTS)/table.gp
	area=$$$$(sed -n 's/.*"load_cylinder_area_m2": *\([0-9.eE+-]*\).*/\1/p' $$<.json); \
	if [ -n "$$$$area" ]; then areas="area=$$$$area"; else \
	  set -- $$$$(sed -n 's/.*"area_m2": *\([0-9.eE+-]*\).*/\1/p' $$<.json) \
	    $$$$(sed -n 's/.*"chamber": *"\([a-z]*\)".*/\1/p' $$<.json); \
	  areas="areaA=$$$$1; areaB=$$$$2; chamberA='$$$$3'; chamberB='$$$$4'"; fi; \
	$(GNUPLOT) -e "table='$$<'; $$$$areas; output='$$@.tmp'; name='$(1) on $(2), $(3) preset'" $(PLOTS)/table.gp
	mv $$@.tmp $$@
endef
$(foreach t,$(TRACTORS),$(foreach s,$(SOILS),$(foreach p,$(PRESETS),$(eval $(call CASE,$(t),$(s),$(p))))))

# Fig. 5.1: the closed form's duty cycle, and the multibody model through the same samples.
FIG51 := $(OUT)/t4-75-4rm_fertile-loam_paper.dc.csv
$(OUT)/fig5.1.multibody.csv: $(FIG51) $(CATALOG)/tractors/t4-75-4rm.json $(BENCH) $(AXLE_KIN)
	$(AXLE_KIN) --solver multibody --from u_m --tractor $(CATALOG)/tractors/t4-75-4rm.json --bench $(BENCH) \
	  -o $@ < $(FIG51)
$(OUT)/fig5.1.svg: $(FIG51) $(OUT)/fig5.1.multibody.csv $(PLOTS)/fig51.gp
	$(GNUPLOT) -e "dutycycle='$(FIG51)'; multibody='$(OUT)/fig5.1.multibody.csv'; dt=0.001; output='$@.tmp'" $(PLOTS)/fig51.gp
	mv $@.tmp $@

$(OUT)/fig5.2.svg: $(foreach t,$(PAPER_TRACTORS),$(foreach s,$(SOILS),$(OUT)/$(t)_$(s)_paper.dc.csv)) $(PLOTS)/fig52.gp
	$(GNUPLOT) -e "dir='$(OUT)'; output='$@.tmp'" $(PLOTS)/fig52.gp
	mv $@.tmp $@

# The library of axles: the T6.180's three layouts on one soil, and each trapezoid in plan view.
$(OUT)/axles.svg: $(foreach t,$(AXLES),$(OUT)/$(t)_$(AXLES_SOIL)_paper.dc.csv) $(PLOTS)/axles.gp
	$(GNUPLOT) -e "dir='$(OUT)'; soil='$(AXLES_SOIL)'; output='$@.tmp'" $(PLOTS)/axles.gp
	mv $@.tmp $@
$(OUT)/plan-%.csv: $(CATALOG)/tractors/%.json $(AXLE_KIN) | $(OUT)
	$(AXLE_KIN) --tractor $< --plan-view -o $@
$(OUT)/plan-%.svg: $(OUT)/plan-%.csv $(PLOTS)/plan_view.gp
	$(GNUPLOT) -e "segments='$<'; output='$@.tmp'; name='$*'" $(PLOTS)/plan_view.gp
	mv $@.tmp $@

# The flexible tyre across the inflation pressure (share/doc/model.md section 11): each tractor x
# soil x preset swept from 0.8 to 2.4 bar through soil-sinkage's filter mode (the input column
# pasted in front of the result), and one figure of torque and sinkage with the mode switch. The
# paper's two tractors only.
INFLATION_IN := $(OUT)/inflation.in.csv
$(INFLATION_IN): | $(OUT)
	awk 'BEGIN { print "inflation_pressure_Pa"; for (i = 0; i <= 80; i++) print 80000 + 2000 * i }' > $@.tmp
	mv $@.tmp $@
define INFLATION
$(OUT)/inflation_$(1)_$(2)_$(3).csv: $(INFLATION_IN) $(CATALOG)/tractors/$(1).json $(CATALOG)/soils/$(2).json $(SOIL_SINKAGE)
	$(SOIL_SINKAGE) --soil $(CATALOG)/soils/$(2).json --tractor $(CATALOG)/tractors/$(1).json --model $(3) \
	  --from $$< -o $$@.out.tmp
	paste -d, $$< $$@.out.tmp > $$@.tmp
	rm $$@.out.tmp
	mv $$@.tmp $$@
endef
$(foreach t,$(PAPER_TRACTORS),$(foreach s,$(SOILS),$(foreach p,$(PRESETS),$(eval $(call INFLATION,$(t),$(s),$(p))))))
$(OUT)/inflation.svg: $(foreach t,$(PAPER_TRACTORS),$(foreach s,$(SOILS),$(foreach p,$(PRESETS),$(OUT)/inflation_$(t)_$(s)_$(p).csv))) $(PLOTS)/inflation.gp
	$(GNUPLOT) -e "dir='$(OUT)'; output='$@.tmp'" $(PLOTS)/inflation.gp
	mv $@.tmp $@

# Steering while driving (share/doc/model.md section 10): the T4.75.4RM's headland turn (steer
# from straight ahead to the right stop at 180 deg/s of steering wheel, straight back) on each
# soil at each speed, transient preset, and at rest with the extended preset for comparison; 100 Hz
# resolves the hub angle to 0.08 deg. One figure: torque against hub angle standing (a pivot),
# and the torque at the end of the steer-in against the speed.
TRANSIENT_SPEEDS := 0 0.25 0.5 1 1.5 2 2.5 3
TRANSIENT_TRACTOR := $(CATALOG)/tractors/t4-75-4rm.json
TRANSIENT_RUN = --tractor $(TRANSIENT_TRACTOR) --bench $(BENCH) --maneuver headland --hold-s 0 --sample-rate-hz 100
define TRANSIENT
$(OUT)/transient_$(1)_$(2).dc.csv: $(TRANSIENT_TRACTOR) $(CATALOG)/soils/$(1).json $(BENCH) $(DUTYCYCLE_GEN) | $(OUT)
	$(DUTYCYCLE_GEN) --soil $(CATALOG)/soils/$(1).json $(TRANSIENT_RUN) --model transient --speed-m-per-s $(2) -o $$@
endef
$(foreach s,$(SOILS),$(foreach v,$(TRANSIENT_SPEEDS),$(eval $(call TRANSIENT,$(s),$(v)))))
$(OUT)/transient_%_extended.dc.csv: $(TRANSIENT_TRACTOR) $(CATALOG)/soils/%.json $(BENCH) $(DUTYCYCLE_GEN) | $(OUT)
	$(DUTYCYCLE_GEN) --soil $(CATALOG)/soils/$*.json $(TRANSIENT_RUN) --model extended -o $@
TRANSIENT_DATA := $(foreach s,$(SOILS),$(OUT)/transient_$(s)_extended.dc.csv $(foreach v,$(TRANSIENT_SPEEDS),$(OUT)/transient_$(s)_$(v).dc.csv))
# gnuplot runs in $(OUT): anything a script writes by a relative name lands there, never in the
# source tree (an earlier transient.gp's `set print` left four files named $$speed1..4 here).
$(OUT)/transient.svg: $(TRANSIENT_DATA) $(PLOTS)/transient.gp
	cd $(OUT) && $(GNUPLOT) -e "dir='$(abspath $(OUT))'; speeds='$(TRANSIENT_SPEEDS)'; output='$(abspath $@).tmp'" $(PLOTS)/transient.gp
	mv $@.tmp $@

clean:
	rm -rf $(OUT)
