#!/usr/bin/env bash
# The converged Fig. 13 run (issue 19) against a straightforward MPFR Taylor integrator.
#   bench/reference_vs_taylor_mp.sh QWELL [ROUNDS] [Omega f T]
# Runs `qwell escape --Omega 1.115 --f 0.219 --T 2000` (the reference mode: a P-digit run with the first
# variation, then 2P) and the comparator taylor_mp from ../shared/peers/ (or $QWELL_PEERS) at the same two
# precisions qwell chose: P with its first variation (-var), then 2P. The comparator is built into a
# temporary folder and is skipped when the peers folder is absent. The two are interleaved (A B A B, ROUNDS
# rounds, default 3); it prints CPU seconds (user + sys, /usr/bin/time) per round with the load beside it,
# the medians and their ratio, and the escape times to the digits they agree on. The machine is shared:
# quote the medians' ratio, not one absolute time.
set -euo pipefail
qwell=${1:?usage: reference_vs_taylor_mp.sh path/to/qwell [rounds] [Omega f T]}
rounds=${2:-3}
Omega=${3:-1.115}
f=${4:-0.219}
T=${5:-2000}
here=$(cd "$(dirname "$0")/.." && pwd)
peers=${QWELL_PEERS:-$here/../shared/peers}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cpu_of() {  # file written by /usr/bin/time -f '%U %S'
  awk 'END { printf "%.3f", $1 + $2 }' "$1"
}
load() { uptime | sed 's/.*load average: //'; }

peer=""
if [ -f "$peers/taylor_mp.c" ]; then
  gcc -O2 "$peers/taylor_mp.c" -lmpfr -lgmp -lm -o "$tmp/taylor_mp"
  peer="$tmp/taylor_mp"
else
  echo "comparator: $peers/taylor_mp.c absent, qwell alone"
fi

qwell_cpu=()
peer_cpu=()
for ((r = 1; r <= rounds; r++)); do
  /usr/bin/time -f '%U %S' -o "$tmp/time_q" \
    "$qwell" escape --Omega "$Omega" --f "$f" --T "$T" --format json > "$tmp/qwell.json"
  qwell_cpu+=("$(cpu_of "$tmp/time_q")")
  digits=$(python3 -c "import json; print(json.load(open('$tmp/qwell.json'))['digits_used'])")
  P=$((digits / 2))
  line="round $r (load $(load)): qwell ${qwell_cpu[-1]} s (P = $P, 2P = $digits)"
  if [ -n "$peer" ]; then
    /usr/bin/time -f '%U %S' -o "$tmp/time_a" "$peer" "$Omega" "$f" "$T" "$P" -var > "$tmp/peer_P.txt"
    /usr/bin/time -f '%U %S' -o "$tmp/time_b" "$peer" "$Omega" "$f" "$T" "$digits" > "$tmp/peer_2P.txt"
    a=$(cpu_of "$tmp/time_a")
    b=$(cpu_of "$tmp/time_b")
    peer_cpu+=("$(python3 -c "print(f'{$a + $b:.3f}')")")
    line="$line, taylor_mp ${peer_cpu[-1]} s ($a at P with -var + $b at 2P)"
  fi
  echo "$line"
done

python3 - "$tmp" "${qwell_cpu[*]}" "${peer_cpu[*]:-}" <<'EOF'
import json, statistics, sys
tmp, qwell_cpu, peer_cpu = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
q = json.load(open(f"{tmp}/qwell.json"))
mq = statistics.median(float(x) for x in qwell_cpu)
print(f"qwell: {q['class']}, escaped {q['escaped']}, t_escape {q.get('t_escape', '')} "
      f"({q.get('t_escape_digits', '')} digits agree between P and 2P), median CPU {mq:.2f} s")
if peer_cpu:
    def fields(name):
        return dict(kv.split("=", 1) for kv in open(f"{tmp}/{name}").read().split())
    lo, hi = fields("peer_P.txt"), fields("peer_2P.txt")
    mp = statistics.median(float(x) for x in peer_cpu)
    def agreeing(a, b):  # leading characters of two decimal mantissas that agree
        a, b = a.split("e")[0].replace(".", "").lstrip("-0"), b.split("e")[0].replace(".", "").lstrip("-0")
        n = 0
        while n < min(len(a), len(b)) and a[n] == b[n]:
            n += 1
        return n
    if lo["escape"] == "1" and hi["escape"] == "1":
        pair = agreeing(lo["tesc"], hi["tesc"])
        shown = agreeing(str(q.get("t_escape", "")), hi["tesc"])
        print(f"taylor_mp: escape at P and 2P, t_escape {hi['tesc'][:pair + 2]}... "
              f"(P and 2P agree on {pair} digits; qwell's printed t_escape agrees with it on {shown} digits), "
              f"median CPU {mp:.2f} s")
    else:
        print(f"taylor_mp: escape at P {lo['escape']}, at 2P {hi['escape']}, median CPU {mp:.2f} s")
    print(f"ratio qwell / taylor_mp (medians of {len(qwell_cpu)} interleaved rounds): {mq / mp:.3f}")
EOF
