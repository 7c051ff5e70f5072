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
