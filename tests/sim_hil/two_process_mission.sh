#!/usr/bin/env bash
# SIL as separate processes: `snbv_sil world` (scene, camera, dynamics, emulated autopilot
# on the emulated CAN bus, frames out over DDS) and the unchanged `snbv_onboard` started
# from its config file, in real time, on loopback DDS. Passes when the world's summary
# says every target was found and nothing collided.
#
# usage: two_process_mission.sh SNBV_SIL SNBV_ONBOARD SOURCE_DIR [MISSION] [DURATION_S]
# Exit 0 pass, 1 fail, 77 skipped (this snbv_onboard cannot fly a mission over DDS yet).
set -u
sil=${1:?snbv_sil}; onboard=${2:?snbv_onboard}; src=${3:?source dir}
mission=${4:-collapsed_room}; duration=${5:-150}

# Until the threaded service lands, snbv_onboard validates its config and exits, and its
# configuration has no `dds` section: skip.
if ! "$onboard" --describe-config | grep -q '^| `dds\.'; then
  echo "two_process_mission: SKIP: snbv_onboard has no 'dds' configuration section yet (no DDS ingest)"
  exit 77
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/snbv_2proc.XXXXXX")
world_pid=""; onboard_pid=""
cleanup() {
  [ -n "$onboard_pid" ] && kill -TERM "$onboard_pid" 2>/dev/null
  [ -n "$world_pid" ] && kill -TERM "$world_pid" 2>/dev/null
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

# Loopback-only Cyclone, a domain of our own (parallel CI jobs do not cross-talk).
export CYCLONEDDS_URI='<CycloneDDS><Domain Id="any"><General><Interfaces><NetworkInterface name="lo"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30</MaxAutoParticipantIndex><Peers><Peer Address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>'
domain=$((100 + $$ % 120))

# The mission layout with an onboard config of our own: unique bus path, our DDS domain,
# state directory in the work folder.
mkdir -p "$work/missions" "$work/state"
ln -s "$src/config/scenes" "$work/scenes"
ln -s "$src/config/planner" "$work/planner"  # beside the onboard file, as in config/
sed -e "s|^onboard_config:.*|onboard_config: ../onboard.yaml|" "$src/config/missions/$mission.yaml" \
  > "$work/missions/$mission.yaml"
sed -e "s|emulated_bus:.*|emulated_bus: $work/bus|" -e "s|state_dir:.*|state_dir: $work/state|" \
  "$src/config/sil_onboard.yaml" > "$work/onboard.yaml"
# The camera domain (local only, as snbv_onboard's default): the world publishes there as a
# camera driver on the companion would, read from this same file.
printf '\ndds:\n  domain_id: %d\n  topic_prefix: snbv\n  camera_input:\n    domain_id: %d\n' \
  "$domain" "$(( $$ % 100 ))" >> "$work/onboard.yaml"
# The mission's flight volume, as the lockstep runner gives it (`snbv_sil mission --check`
# prints it); without it the onboard flies its default volume, a quarter of this room.
bounds=$("$sil" mission --mission "$work/missions/$mission.yaml" --check | sed -n 's/^  flight    planning.bounds //p')
[ -n "$bounds" ] || { echo "two_process_mission: no flight volume from snbv_sil mission --check"; exit 1; }
min=$(echo "$bounds" | sed -e 's/.*min_m \(\[[^]]*\]\).*/\1/')
max=$(echo "$bounds" | sed -e 's/.*max_m \(\[[^]]*\]\).*/\1/')
printf 'planning:\n  bounds:\n    min_m: %s\n    max_m: %s\n' "$min" "$max" >> "$work/onboard.yaml"
"$onboard" --config "$work/onboard.yaml" --check || { echo "two_process_mission: onboard config refused"; exit 1; }

"$sil" world --mission "$work/missions/$mission.yaml" --duration "$duration" --dds-domain "$domain" \
  --topic-prefix snbv --wait-onboard 60 --out "$work/out" &
world_pid=$!
# The world's CAN hub must exist before the onboard's link connects (the onboard refuses
# to start without one): wait for it, up to 60 s on a loaded machine (a fixed 1 s sleep
# was too short with two builds running beside this test).
for _ in $(seq 600); do
  [ -e "$work/bus" ] && break
  kill -0 "$world_pid" 2>/dev/null || { echo "two_process_mission: the world exited before its hub existed"; exit 1; }
  sleep 0.1
done
[ -e "$work/bus" ] || { echo "two_process_mission: no CAN hub at $work/bus after 60 s"; exit 1; }
"$onboard" --config "$work/onboard.yaml" --planner "$src/config/planner/snbv.yaml" &
onboard_pid=$!

wait "$world_pid"; world_status=$?; world_pid=""
kill -TERM "$onboard_pid" 2>/dev/null; wait "$onboard_pid"; onboard_status=$?; onboard_pid=""
echo "two_process_mission: world exit $world_status, onboard exit $onboard_status"
cat "$work/out/summary.json" 2>/dev/null || { echo "two_process_mission: no summary"; exit 1; }
[ "$world_status" -eq 0 ] || exit 1
[ "$onboard_status" -eq 0 ] || { echo "two_process_mission: onboard did not stop cleanly"; exit 1; }
exit 0
