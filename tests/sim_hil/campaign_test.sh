#!/usr/bin/env bash
# A campaign through GNU parallel gives the same report as `snbv_sil compare` for the same
# runs (issue 19): the same grid flown once by compare's own loop (A) and once as the job
# list of `compare --write-jobs` run by `parallel` and gathered by `compare --collect` (B).
# The missions charge no compute time to simulated time (compute_time_scale 0), so each run
# is the same run both ways; the reports must then agree line for line except the lines that
# say how they were made (command, date, wall times). A run missing from the campaign's
# folder is reported failed, not dropped.
#   campaign_test.sh SNBV_SIL SOURCE_DIR WORK_DIR
set -euo pipefail
sil=$1 src=$2 work=$3
command -v parallel >/dev/null || { echo "FAILED: GNU parallel is not installed (apt-get install parallel)"; exit 1; }
rm -rf "$work" && mkdir -p "$work/missions" && cd "$work"
sed -e "s|^scene: .*|scene: $src/config/scenes/collapsed_room|" \
    -e "s|^onboard_config: .*|onboard_config: $src/config/sil_onboard.yaml|" \
    "$src/config/missions/collapsed_room.yaml" > missions/collapsed_room.yaml
echo "compute_time_scale: 0" >> missions/collapsed_room.yaml
grid=(--missions collapsed_room --planners snbv,rhnbv --seeds 2 --duration 12 --missions-dir missions --no-plots)

"$sil" compare "${grid[@]}" --jobs 2 --out A > A.log
"$sil" compare "${grid[@]}" --out B --write-jobs jobs.txt
[[ $(wc -l < jobs.txt) -eq 4 ]] || { echo "FAILED: expected 4 job lines"; cat jobs.txt; exit 1; }
parallel -j 2 --halt never --joblog joblog < jobs.txt
"$sil" compare "${grid[@]}" --out B --collect > B.log

# What says how a report was made: the command, the date and wall line, the runs' wall column.
strip() { grep -v -E '^snbv_sil compare |min wall|collected from a campaign' "$1" |
          sed -E 's/^(\| collapsed_room \| [^|]+ \| [0-9]+ \| [^|]+ \| )[0-9]+( \|)/\1W\2/'; }
diff <(strip A/report.md) <(strip B/report.md) || { echo "FAILED: the reports differ"; exit 1; }
cut -d, -f1-5,7- A/runs.csv > a.csv && cut -d, -f1-5,7- B/runs.csv > b.csv
diff a.csv b.csv || { echo "FAILED: runs.csv differs"; exit 1; }
grep -q '4 runs (1 missions × 2 planners × seeds 1..2, the same seeds for every planner), 0 failed' B/report.md ||
  { echo "FAILED: the collected report does not count 4 runs, 0 failed"; exit 1; }

# A run the campaign did not finish: reported failed, exit 1, the rest still reported.
rm B/collapsed_room/rhnbv/seed2/exit_status
if "$sil" compare "${grid[@]}" --out B --collect > C.log; then echo "FAILED: a missing run was not a failure"; exit 1; fi
grep -q 'no exit_status in .*rhnbv/seed2: not run or not finished' B/report.md ||
  { echo "FAILED: the missing run is not named in the report"; exit 1; }
grep -q '4 runs, 1 failed' C.log || { echo "FAILED: expected 4 runs, 1 failed"; cat C.log; exit 1; }
echo "campaign ok: the same report from compare and from GNU parallel's jobs, 4 runs"
