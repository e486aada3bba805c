#!/usr/bin/env bash
# shapetf-view after a crash: a session killed with SIGKILL leaves its autosave and lock; the next
# start (with --recover, so no dialog is needed) restores it; a clean end leaves nothing behind.
set -u
app="$1"
out="$2"
rm -rf "$out"
mkdir -p "$out"
state="$out/state"
xvfb() { xvfb-run -a -s "-screen 0 1600x1000x24" "$@"; }

xvfb "$app" --autosave-dir "$state" > "$out/first.log" 2>&1 &
runner=$!
for _ in $(seq 1 300); do
  [ -s "$state/autosave.iv" ] && break
  sleep 0.2
done
if [ ! -s "$state/autosave.iv" ]; then
  echo "FAIL: the running session wrote no autosave"; kill "$runner"; cat "$out/first.log"; exit 1
fi
# The application itself dies as in a crash (xvfb-run then ends its X server).
pkill -9 -f "^$app --autosave-dir $state" || true
wait "$runner" 2> /dev/null
[ -f "$state/running.lock" ] || { echo "FAIL: no lock left by the crashed session"; exit 1; }
grep -q "SoTFParams1D" "$state/autosave.iv" || { echo "FAIL: the autosave holds no TF"; exit 1; }
grep -q "SoPCA" "$state/autosave.iv" || { echo "FAIL: the autosave holds no PCA set"; exit 1; }

xvfb "$app" --autosave-dir "$state" --recover --screenshot "$out/after.png" > "$out/second.log" 2>&1
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: the second start exited $rc"; cat "$out/second.log"; exit 1; }
grep -q "Restored the autosave" "$out/second.log" || { echo "FAIL: nothing was restored"; cat "$out/second.log"; exit 1; }
if [ -e "$state/autosave.iv" ] || [ -e "$state/running.lock" ]; then
  echo "FAIL: a clean end left files in $state"; exit 1
fi
echo "autosave recovery: passed"
