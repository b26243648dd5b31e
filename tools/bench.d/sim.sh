#!/usr/bin/env bash
# Plant benchmark rows for the project's bench table:
#   name<TAB>value<TAB>unit<TAB>baseline_name<TAB>baseline_value
# Step cost (wall clock, us per 1 kHz physics step) and real-time factor of the DART plant
# in hover, cruise and resting on the ground (4 gear contacts), beside a bare DART free
# body stepped in the same run; step cost also in CPU time, which other load on a shared
# machine does not inflate. Then the closed loop over DDS in lockstep: vtol-plant as a
# process against a trivial commander (the benchmark answering each step with the hover
# trim), control steps per second and real-time factor beside the same control period of
# the plant core in-process, same run. Needs build/bin/vtol_sim_benchmark and vtol-plant
# (BUILD_DIR overrides).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
binary="$root/${BUILD_DIR:-build}/bin/vtol_sim_benchmark"
if [[ ! -x "$binary" ]]; then
  echo "sim.sh: $binary not built (cmake --build build --target vtol_sim_benchmark)" >&2
  exit 1
fi
json=$(mktemp)
trap 'rm -f "$json"' EXIT
VTOL_LOG_LEVEL=${VTOL_LOG_LEVEL:-warn} "$binary" --benchmark_format=json --benchmark_out="$json" --benchmark_out_format=json >/dev/null
# Standard library json only: any python3 will do.
python3 - "$json" <<'PY'
import json, sys
runs = {b["name"].split("/")[0]: b for b in json.load(open(sys.argv[1]))["benchmarks"]}
scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}
def step_us(name, clock="real_time"):
    b = runs[name]
    return b[clock] * scale[b["time_unit"]]
base = "BM_BareDartFreeBody"
rows = []
for case, label in (("BM_PlantStepHover", "hover"), ("BM_PlantStepCruise", "cruise"), ("BM_PlantStepOnGround", "on_ground")):
    rows.append((f"sim_plant_step_{label}", step_us(case), "us", "dart_free_body_step", step_us(base)))
    # CPU time too: on a shared machine it is what the plant itself costs.
    rows.append((f"sim_plant_step_cpu_{label}", step_us(case, "cpu_time"), "us", "dart_free_body_step_cpu", step_us(base, "cpu_time")))
    rows.append((f"sim_plant_real_time_factor_{label}", runs[case]["real_time_factor"], "x", "dart_free_body_real_time_factor",
                 runs[base]["real_time_factor"]))
rows.append(("sim_aerodynamic_wrench", step_us("BM_AerodynamicWrench"), "us", "dart_free_body_step", step_us(base)))
# One control period (4 physics steps) closed over DDS in lockstep vs in-process.
dds, local = "BM_PlantControlPeriodOverDdsLockstep", "BM_PlantControlPeriodInProcess"
rows.append(("sim_lockstep_dds_control_step", step_us(dds), "us", "plant_control_step_in_process", step_us(local)))
rows.append(("sim_lockstep_dds_steps_per_second", runs[dds]["steps_per_second"], "1/s", "plant_in_process_steps_per_second",
             runs[local]["steps_per_second"]))
rows.append(("sim_lockstep_dds_real_time_factor", runs[dds]["real_time_factor"], "x", "plant_in_process_real_time_factor",
             runs[local]["real_time_factor"]))
for name, value, unit, baseline, baseline_value in rows:
    print(f"{name}\t{value:.3f}\t{unit}\t{baseline}\t{baseline_value:.3f}")
PY
