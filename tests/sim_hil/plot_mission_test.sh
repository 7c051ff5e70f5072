#!/usr/bin/env bash
# tools/plot_mission.py on a tiny mission's output: every PNG exists, is a PNG of a sensible
# size and is not blank. Exit 77 (CTest: skipped) when there is no python3 with matplotlib.
#   plot_mission_test.sh SNBV_SIL PYTHON SOURCE_DIR OUT_DIR
set -euo pipefail
sil=$1 python=$2 src=$3 out=$4
if [[ -z "$python" ]] || ! "$python" -c "import matplotlib" 2>/dev/null; then
  echo "SKIPPED: no python3 with matplotlib (apt-get install python3-matplotlib, then re-run cmake)"
  exit 77
fi
rm -rf "$out"
"$sil" mission --mission "$src/config/missions/collapsed_room.yaml" --duration 6 --no-plots --out "$out" >/dev/null
"$python" "$src/tools/plot_mission.py" "$out"
"$python" - "$out" <<'PY'
import sys, os
import matplotlib.image as mpimg
out = sys.argv[1]
for name in ("mission.png", "roi.png", "directivity.png", "trajectory.png"):
    path = os.path.join(out, name)
    if not os.path.exists(path):
        sys.exit("missing %s" % path)
    with open(path, "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            sys.exit("%s is not a PNG" % path)
    img = mpimg.imread(path)
    h, w = img.shape[:2]
    distinct = len({tuple(p) for p in img[::7, ::7].reshape(-1, img.shape[2]).tolist()})
    print("%s: %dx%d px, %d bytes, %d distinct colours (sampled)" % (name, w, h, os.path.getsize(path), distinct))
    if w < 600 or h < 400:
        sys.exit("%s too small" % path)
    if distinct < 20:
        sys.exit("%s looks blank" % path)
print("plots ok")
PY

# A collision in summary.json is marked on trajectory.png (its colour, #ff00cc, is used for
# nothing else): none before, some after adding one at the room's centre.
"$python" - "$out" "$src/tools/plot_mission.py" <<'PY'
import json, os, subprocess, sys
import matplotlib.image as mpimg
out, tool = sys.argv[1], sys.argv[2]
def marked():
    img = mpimg.imread(os.path.join(out, "trajectory.png"))
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    return int(((abs(r - 1.0) < 0.08) & (g < 0.08) & (abs(b - 0.8) < 0.08)).sum())
before = marked()
path = os.path.join(out, "summary.json")
s = json.load(open(path))
s["collisions"] = 1
s["collision_events"] = [{"t_s": 3.0, "p_W": [2.0, 2.0, 1.2], "v_W": [0.3, 0.0, 0.0], "speed_mps": 0.3,
                          "object": "chair_1", "object_class": "chair", "part": 0, "penetration_m": 0.01, "plan": 2,
                          "plan_t_s": 1.0, "segment": 0, "segment_from_W": [1.0, 2.0, 1.2], "segment_to_W": [3.0, 2.0, 1.2]}]
json.dump(s, open(path, "w"))
subprocess.check_call([sys.executable, tool, out])
after = marked()
print("collision marks: %d px before, %d px after" % (before, after))
if before != 0 or after < 50:
    sys.exit("trajectory.png does not mark the collision")
print("collision marked")
PY
