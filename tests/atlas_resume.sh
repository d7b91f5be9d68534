#!/usr/bin/env bash
# Kill and resume (issue 14): `qwell atlas` killed with SIGKILL after some
# chunks are committed, then run again with --resume, must end with a folder
# byte-identical to an uninterrupted run's, recomputing none of the chunks that
# were finished. Usage: atlas_resume.sh QWELL
set -euo pipefail
qwell=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(atlas --quiet --Omega 1.1:1.2:5 --f 0.2:0.25:2 --T 30,60 --ensemble 2 --ensemble-T 30 --lines 1.15 --line-f 0.2:0.25 --line-levels 2 --line-T 30)
total=$((5 + 10 + 3))

"$qwell" "${args[@]}" --threads 2 --out "$work/whole"

"$qwell" "${args[@]}" --threads 1 --out "$work/killed" &
pid=$!
for _ in $(seq 1 3000); do
  n=$( (find "$work/killed/chunks" -name '*.csv' 2>/dev/null || true) | wc -l)
  [ "$n" -ge 3 ] && break
  sleep 0.01
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
done_before=$(find "$work/killed/chunks" -name '*.csv' | wc -l)
echo "killed with $done_before of $total chunks committed"
if [ "$done_before" -ge "$total" ]; then echo "FAIL: the run finished before it was killed: nothing was tested"; exit 1; fi
if [ -e "$work/killed/escape.csv" ]; then echo "FAIL: a layer file exists before every chunk is done"; exit 1; fi
# The finished chunks are not recomputed: their files keep their inode and time.
kept=$(cd "$work/killed/chunks" && ls *.csv)
stamp() { (cd "$work/killed/chunks" && stat -c '%n %i %Y.%y' $kept); }
stamp_before=$(stamp)

# Resuming with another command line is refused (exit 2) and changes nothing.
status=0
"$qwell" atlas --quiet --Omega 1.1:1.2:5 --f 0.2:0.25:2 --T 30 --out "$work/killed" --resume 2> "$work/refused" || status=$?
if [ "$status" -ne 2 ] || ! grep -q "horizons" "$work/refused"; then echo "FAIL: a resume with other horizons was not refused (exit $status)"; cat "$work/refused"; exit 1; fi

"$qwell" "${args[@]}" --threads 2 --out "$work/killed" --resume
if [ "$stamp_before" != "$(stamp)" ]; then echo "FAIL: finished chunks were rewritten"; exit 1; fi
diff -r "$work/whole" "$work/killed"
echo "resumed: byte-identical to the uninterrupted run ($total chunks, $done_before kept)"
