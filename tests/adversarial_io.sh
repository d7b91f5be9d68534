#!/bin/bash
# Adversarial tests of output paths, standard output, options and gnuplot
# (issue 18): every case must end with its documented exit code and message,
# and leave nothing destroyed or half-written behind.
#   bash adversarial_io.sh QWELL SOURCE_DIR
# Device nodes are made with mknod in a scratch folder (never the real /dev);
# the full-disk and read-only cases mount a small tmpfs, so they need root and
# are skipped with a message otherwise. gnuplot is a stub (adversarial/gnuplot).
set -u
qwell=$1
source_dir=$2
scratch=$(mktemp -d)
mounted=()
cleanup() {
  for m in "${mounted[@]}"; do umount "$m" 2>/dev/null; done
  rm -rf "$scratch"
}
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

# expect CODE PATTERN DESCRIPTION -- COMMAND...: the exit code, and a stderr line matching PATTERN.
expect() {
  local code=$1 pattern=$2 what=$3
  shift 4
  "$@" >"$scratch/out" 2>"$scratch/err"
  local got=$?
  if [ "$got" != "$code" ]; then
    fail "$what: exit $got, expected $code; stderr: $(head -c 400 "$scratch/err")"
  elif [ -n "$pattern" ] && ! grep -q -- "$pattern" "$scratch/err"; then
    fail "$what: stderr lacks '$pattern': $(head -c 400 "$scratch/err")"
  else
    pass "$what"
  fi
}

# fill DIR [FREE]: fills the file system of DIR, then frees FREE bytes (default 0).
fill() {
  dd if=/dev/zero of="$1/filler" bs=4k 2>/dev/null
  [ "${2:-0}" = 0 ] || truncate -s "-$2" "$1/filler"
}

# Tiny, fast runs: two points at a short horizon; one response point.
scan=(escape-scan --Omega 1.1:1.2:2 --f 0.2:0.2:1 --T 1 --quiet --threads 1)
response=(response --f 0.25 --Omega 1.2:1.2:1 --threads 1)
# A run too long to finish within the timeout: a refusal must come before its work.
big=(escape-scan --Omega 1.1:1.2:201 --f 0.2:0.3:201 --T 300 --quiet)
atlas=(atlas --Omega 1.1:1.2:2 --f 0.2:0.21:2 --T 1 --quiet --threads 1)
"$qwell" "${scan[@]}" >"$scratch/scan.csv" || fail "the reference scan"

# ---- item 1: --out, --summary and response --out write through non-regular files ----
if mknod "$scratch/null" c 1 3 2>/dev/null && mknod "$scratch/full" c 1 7 2>/dev/null; then
  expect 0 "" "escape-scan --out device" -- "$qwell" "${scan[@]}" --out "$scratch/null"
  [ -c "$scratch/null" ] || fail "--out replaced the device node with a regular file"
  expect 0 "" "escape-scan --summary device" -- "$qwell" "${scan[@]}" --out "$scratch/rows.csv" --summary "$scratch/null"
  [ -c "$scratch/null" ] || fail "--summary replaced the device node"
  expect 0 "" "response --out device" -- "$qwell" "${response[@]}" --out "$scratch/null"
  [ -c "$scratch/null" ] || fail "response --out replaced the device node"
  # ---- item 8: standard output that cannot be written: exit 4 naming it ----
  for command in "eval beta" "constants --only beta --digits 20" "escape --Omega 1.1 --f 0.2 --T 1" "${scan[*]}" \
                 "${response[*]}" "eval --list"; do
    expect 4 "cannot write standard output: No space left on device" "$command > full device" -- \
      bash -c "exec \"\$0\" $command > \"$scratch/full\"" "$qwell"
  done
  expect 4 "--out: cannot write .*No space left on device" "escape-scan --out full device" -- \
    "$qwell" "${scan[@]}" --out "$scratch/full"
else
  echo "skipped: mknod not permitted (the device-node cases)"
fi
mkfifo "$scratch/fifo"
cat "$scratch/fifo" >"$scratch/fifo.csv" &
reader=$!
expect 0 "" "escape-scan --out FIFO" -- "$qwell" "${scan[@]}" --out "$scratch/fifo"
# A run that never opened the FIFO leaves the reader waiting: release it, never hang.
kill -0 $reader 2>/dev/null && sleep 1 && kill -0 $reader 2>/dev/null && timeout 5 bash -c ": >\"\$0\"" "$scratch/fifo"
wait $reader
[ -p "$scratch/fifo" ] || fail "--out replaced the FIFO"
cmp -s "$scratch/fifo.csv" "$scratch/scan.csv" || fail "the rows read from the FIFO differ from stdout's"
echo old >"$scratch/target.csv"
ln -s target.csv "$scratch/link.csv"
expect 0 "" "escape-scan --out symlink" -- "$qwell" "${scan[@]}" --out "$scratch/link.csv"
[ -L "$scratch/link.csv" ] || fail "--out replaced the symbolic link"
cmp -s "$scratch/target.csv" "$scratch/scan.csv" || fail "the link's target does not hold the rows"
chmod 640 "$scratch/target.csv"
"$qwell" "${scan[@]}" --out "$scratch/target.csv" || fail "rewriting target.csv"
[ "$(stat -c %a "$scratch/target.csv")" = 640 ] || fail "--out changed a replaced file's mode"

# ---- item 9: an unusable --out/--summary is refused before any work, exit 2, nothing left ----
expect 2 "--out: the folder '.*missing' of .* does not exist" "--out in a missing folder" -- \
  timeout 20 "$qwell" "${big[@]}" --out "$scratch/missing/rows.csv"
expect 2 "--summary: the folder" "--summary in a missing folder" -- \
  timeout 20 "$qwell" "${big[@]}" --summary "$scratch/missing/s.csv"
mkdir "$scratch/here"
expect 2 "--out: '.' is a folder; expected a file name" "--out ." -- \
  bash -c "cd \"$scratch/here\" && timeout 20 \"\$0\" \"\$@\" --out ." "$qwell" "${big[@]}"
[ -z "$(ls -A "$scratch/here")" ] || fail "--out . left files behind: $(ls -A "$scratch/here")"
expect 2 "is a folder" "response --out a folder" -- \
  timeout 20 "$qwell" response --f 0.25 --Omega 0.9:1.5:201 --out "$scratch/here"

# ---- item 10: --out and --summary naming one file ----
expect 2 "--summary: './same.csv' is the file --out writes" "--out same.csv --summary ./same.csv" -- \
  bash -c "cd \"$scratch\" && \"\$0\" \"\$@\" --out same.csv --summary ./same.csv" "$qwell" "${scan[@]}"
ln -s same.csv "$scratch/same-link.csv"
expect 2 "is the file --out writes" "--summary a link to --out's file" -- \
  "$qwell" "${scan[@]}" --out "$scratch/same.csv" --summary "$scratch/same-link.csv"

# ---- item 6: a grid too large is refused with the limit, before any work ----
expect 2 "above the limit of 1000000 points per run" "escape-scan 10001 x 10001" -- \
  timeout 20 "$qwell" escape-scan --Omega 1.1:1.2:10001 --f 0.2:0.3:10001 --T 1e-9
expect 2 "--Omega: N is at most 100000 points per axis" "--Omega 1.1:1.2:10000000" -- \
  "$qwell" escape-scan --Omega 1.1:1.2:10000000 --f 0.2:0.2:1 --T 1

# ---- item 17: options accepted and ignored, or refused with the wrong message ----
expect 2 "--threads: expected a value, got ''" "escape-scan --threads ''" -- "$qwell" "${scan[@]}" --threads ''
expect 2 "--threads: expected a value, got ''" "response --threads ''" -- "$qwell" "${response[@]}" --threads ''
expect 2 "--threads: expected a value, got ''" "atlas --threads ''" -- "$qwell" "${atlas[@]}" --out "$scratch/a0" --threads ''
expect 2 "--certify-digits requires --certify" "--certify-digits without --certify" -- \
  "$qwell" "${scan[@]}" --certify-digits 30
expect 2 "--seed: an option of the ensemble layer" "atlas --seed without --ensemble" -- \
  "$qwell" "${atlas[@]}" --out "$scratch/a1" --seed 5
expect 2 "--line-levels: an option of the lines layer" "atlas --line-levels without --lines" -- \
  "$qwell" "${atlas[@]}" --out "$scratch/a2" --line-levels 3
expect 2 "--lines: expected a value, got ''" "atlas --lines ''" -- "$qwell" "${atlas[@]}" --out "$scratch/a3" --lines ''
[ ! -e "$scratch/a0" ] && [ ! -e "$scratch/a1" ] && [ ! -e "$scratch/a2" ] && [ ! -e "$scratch/a3" ] ||
  fail "a refused atlas created its folder"
expect 2 "--T: response integrates each Omega over its own first beat" "response --T" -- "$qwell" "${response[@]}" --T 100
expect 2 "--Omega: N > 1 points need A < B" "--Omega 1.1:1.1:3" -- \
  "$qwell" escape-scan --Omega 1.1:1.1:3 --f 0.2:0.2:1 --T 1
expect 2 "--samples: expected a whole number from 2 to" "simulate --samples 1" -- \
  "$qwell" simulate --Omega 1.1 --f 0.2 --T 1 --samples 1
expect 2 "--threads: expected a whole number from 1 to 64, got 'abc'" "constants --threads abc" -- \
  "$qwell" constants --threads abc
expect 2 '\\x1b\[31m' "an escape sequence echoed as \\x1b" -- "$qwell" eval $'beta\x1b[31m'
printf 'expr,value\nbe\0ta,0.7\n' >"$scratch/nul.csv"
"$qwell" check "$scratch/nul.csv" >/dev/null 2>"$scratch/err"
if [ "$(tr -cd '\000' <"$scratch/err" | wc -c)" != 0 ]; then fail "a NUL byte echoed raw to stderr"
else pass "no NUL byte echoed raw to stderr"; fi
if [ "$(tr -cd '\033' <"$scratch/err" | wc -c)" != 0 ]; then fail "an ESC byte echoed raw to stderr"; fi

# ---- item 13: atlas, a damaged chunk on --resume ----
"$qwell" "${atlas[@]}" --out "$scratch/atlas-good" || fail "the reference atlas"
for damage in empty truncated folder; do
  cp -r "$scratch/atlas-good" "$scratch/atlas-$damage"
  chunk="$scratch/atlas-$damage/chunks/escape-00001.csv"
  case $damage in
    empty) : >"$chunk" ;;
    truncated) head -c 60 "$scratch/atlas-good/chunks/escape-00001.csv" >"$chunk" ;;
    folder) rm "$chunk" && mkdir "$chunk" ;;
  esac
  if [ $damage = folder ]; then
    expect 2 "escape-00001.csv is not a chunk file" "atlas --resume, a folder in a chunk's place" -- \
      "$qwell" "${atlas[@]}" --out "$scratch/atlas-$damage" --resume
  else
    expect 0 "escape-00001.csv is .*; recomputing the chunk" "atlas --resume, a chunk $damage" -- \
      "$qwell" "${atlas[@]}" --out "$scratch/atlas-$damage" --resume
    diff -r "$scratch/atlas-good" "$scratch/atlas-$damage" >/dev/null || fail "the recomputed atlas ($damage) differs"
  fi
done

# ---- items 7, 14: gnuplot failing, crashing, or writing nothing or half a file ----
mkdir -p "$scratch/bin" "$scratch/figs"
cp "$source_dir/tests/adversarial/gnuplot" "$scratch/bin/gnuplot"
chmod +x "$scratch/bin/gnuplot"
plot=(plot fig02 --format svg)
QWELL_STUB_GNUPLOT=good PATH="$scratch/bin:$PATH" "$qwell" "${plot[@]}" --out "$scratch/figs" 2>/dev/null ||
  fail "plot with a good stub gnuplot"
cp "$scratch/figs/fig02.svg" "$scratch/fig02.good"
for mode in fail crash nothing truncated; do
  expect 5 "gnuplot" "plot, gnuplot $mode" -- \
    env QWELL_STUB_GNUPLOT=$mode PATH="$scratch/bin:$PATH" "$qwell" "${plot[@]}" --out "$scratch/figs"
  cmp -s "$scratch/figs/fig02.svg" "$scratch/fig02.good" || fail "plot with gnuplot $mode replaced the good SVG"
done

# ---- item 15: tables --out and plot --out keep the folder's mode ----
mkdir -m 751 "$scratch/scripts"
"$qwell" plot fig02 --script-only --out "$scratch/scripts" 2>/dev/null || fail "plot --script-only"
[ "$(stat -c %a "$scratch/scripts")" = 751 ] || fail "plot --out changed the folder's mode to $(stat -c %a "$scratch/scripts")"
mkdir -m 751 "$scratch/tables"
"$qwell" tables --out "$scratch/tables" --digits 10 2>/dev/null || fail "tables --out"
[ "$(stat -c %a "$scratch/tables")" = 751 ] || fail "tables --out changed the folder's mode to $(stat -c %a "$scratch/tables")"

# ---- full disk and read-only folders: a small tmpfs (root only) ----
if [ "$(id -u)" = 0 ] && mkdir "$scratch/disk" && mount -t tmpfs -o size=256k tmpfs "$scratch/disk" 2>/dev/null; then
  mounted+=("$scratch/disk")
  "$qwell" "${scan[@]}" --out "$scratch/disk/rows.csv" || fail "a scan onto the tmpfs"
  cp "$scratch/disk/rows.csv" "$scratch/rows.before"
  fill "$scratch/disk" 4096  # one page left: the rows of a larger scan do not fit
  expect 4 "--out: cannot write '.*rows.csv': No space left on device" "escape-scan --out, the disk full mid-write" -- \
    "$qwell" escape-scan --Omega 1.1:1.2:41 --f 0.2:0.2:1 --T 1 --quiet --threads 1 --out "$scratch/disk/rows.csv"
  cmp -s "$scratch/disk/rows.csv" "$scratch/rows.before" || fail "a full disk changed the old rows.csv"
  ls -A "$scratch/disk" | grep -q partial && fail "a full disk left a temporary file"
  expect 4 "tables: --out: cannot write .*No space left on device" "tables, the disk full mid-write" -- \
    "$qwell" tables --out "$scratch/disk/tables" --digits 10
  [ ! -e "$scratch/disk/tables" ] || fail "tables on a full disk left a half set"
  rm -f "$scratch/disk/filler"
  fill "$scratch/disk" 8192  # the manifest and one chunk fit
  expect 4 "cannot write '.*chunks/escape-0000.\.csv': No space left on device" "atlas, the disk full mid-run" -- \
    "$qwell" atlas --Omega 1.1:1.2:6 --f 0.2:0.21:11 --T 1 --quiet --threads 1 --out "$scratch/disk/atlas"
  rm -rf "$scratch/disk/atlas"
  rm -f "$scratch/disk/filler"
  fill "$scratch/disk"
  expect 4 "cannot write '.*manifest.json': No space left on device" "atlas on a full disk" -- \
    "$qwell" "${atlas[@]}" --out "$scratch/disk/atlas"
  expect 2 "file system holding .* is full" "escape-scan --out on a full disk, before any work" -- \
    timeout 20 "$qwell" "${big[@]}" --out "$scratch/disk/rows.csv"
  expect 2 "is full" "tables --out on a full disk, before any work" -- "$qwell" tables --out "$scratch/disk/tables"
  rm -f "$scratch/disk/filler"
  # item 7: plot on a disk that fills while the set is written: exit 4, the old figures kept.
  mkdir "$scratch/disk/figs"
  QWELL_STUB_GNUPLOT=good PATH="$scratch/bin:$PATH" "$qwell" "${plot[@]}" --out "$scratch/disk/figs" 2>/dev/null ||
    fail "plot onto the tmpfs"
  cp "$scratch/disk/figs/fig02.svg" "$scratch/fig02.disk"
  fill "$scratch/disk" 4096
  expect 4 "No space left on device" "plot, the disk full while the set is written" -- \
    env QWELL_STUB_GNUPLOT=good PATH="$scratch/bin:$PATH" "$qwell" "${plot[@]}" --out "$scratch/disk/figs"
  cmp -s "$scratch/disk/figs/fig02.svg" "$scratch/fig02.disk" || fail "a full disk replaced the good SVG"
  rm -f "$scratch/disk/filler"
  mkdir "$scratch/ro" && mount -t tmpfs -o size=64k,ro tmpfs "$scratch/ro" && mounted+=("$scratch/ro")
  expect 2 "is not writable" "escape-scan --out in a read-only folder" -- \
    timeout 20 "$qwell" "${big[@]}" --out "$scratch/ro/rows.csv"
  expect 2 "is not writable" "response --out in a read-only folder" -- \
    timeout 20 "$qwell" response --f 0.25 --Omega 0.9:1.5:201 --out "$scratch/ro/r.csv"
else
  echo "skipped: the full-disk and read-only cases need root and a tmpfs mount"
fi

echo "$failures failure(s)"
[ $failures = 0 ]
