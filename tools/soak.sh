#!/usr/bin/env bash
# Soak test (docs/soak.md): a long campaign over every built-in scenario with the systems none, std
# and dms, run as a few long-lived `dmsnav eval` processes ("pieces", one `--shard I/P` each), with
# each piece's RSS sampled from /proc every few seconds. At the end tools/soak_report.py prints and
# writes the summary and decides the exit code: 0 RSS growth within the threshold and no crash;
# 1 a piece crashed, an episode ended in `error`, a piece fell short of its plan, descriptors
# leaked or RSS grew beyond the threshold; 2 bad input; 130 interrupted (the summary of what ran
# is still written).
#
#   tools/soak.sh                          # 100,002 episodes in 11 pieces of ~9,091
#   nice -n 19 tools/soak.sh --episodes 300 --jobs 2 --work /tmp/soak-small
#   tools/soak.sh --work DIR --resume      # continue a stopped soak
set -uo pipefail

# The whole script is one function, so bash has read all of it before it runs: editing this file
# during an hours-long soak cannot change the running one.
main() {

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
systems=(none std dms)

usage() {
  cat <<EOF
usage: tools/soak.sh [--episodes N] [--piece-size K | --pieces P] [--jobs J] [--bin DMSNAV]
                     [--work DIR] [--interval S] [--seed S] [--max-growth KB] [--max-time S]
                     [--resume]

  --episodes N     total episodes (default 100000), rounded up to a multiple of 3 (every run of a
                   scenario is played by none, std and dms on the same seed)
  --piece-size K   at most K episodes per dmsnav eval process (default 10000)
  --pieces P       number of processes instead (each runs shard I/P of the campaign)
  --jobs J         dmsnav eval --jobs (default: online cores)
  --bin DMSNAV     the binary to soak (default build/release/apps/dmsnav); it is copied into
                   the work folder first, so a rebuild during the soak cannot change it
  --work DIR       work folder (default \${TMPDIR:-/tmp}/dmsnav-soak-<UTC time>); must be
                   outside the repository
  --interval S     RSS sampling period in seconds (default 5)
  --seed S         campaign base seed (default 1)
  --max-growth KB  RSS growth threshold, kB per 1000 episodes of one process after warm-up
                   (default 8192; docs/soak.md says why)
  --max-time S     stop after S seconds of wall time (the running piece is ended, the summary
                   covers what ran, and the exit code is the verdict's); default no limit
  --resume         continue the soak in --work: finished pieces are kept, the others resume
EOF
}

bad() { # option, expected, got
  echo "error: command line: $1: expected $2, got $3" >&2
  exit 2
}

atleast() { # option, value, minimum
  [[ $2 =~ ^[0-9]{1,12}$ ]] || bad "$1" "a non-negative integer" "${2:-nothing}"
  ((10#$2 >= $3)) || bad "$1" "at least $3" "$2"
}

episodes=100000 piece_size=10000 pieces="" jobs=$(nproc) interval=5 seed=1 max_growth=8192
max_time=0 jobs_given=0
bin="$repo/build/release/apps/dmsnav" work="" resume=0
while (($#)); do
  opt=$1
  case $opt in
    --help | -h) usage; exit 0 ;;
    --resume) resume=1; shift; continue ;;
    --episodes | --piece-size | --pieces | --jobs | --bin | --work | --interval | --seed | \
      --max-growth | --max-time)
      (($# >= 2)) || bad "$opt" "a value after $opt" "the end of the line"
      val=$2; shift 2 ;;
    *)
      known="--episodes --piece-size --pieces --jobs --bin --work --interval --seed --max-growth"
      bad "$opt" "one of $known --max-time --resume" "$opt" ;;
  esac
  case $opt in
    --episodes) atleast "$opt" "$val" 3; episodes=$((10#$val)) ;;
    --piece-size) atleast "$opt" "$val" 1; piece_size=$((10#$val)) ;;
    --pieces) atleast "$opt" "$val" 1; pieces=$((10#$val)) ;;
    --jobs) atleast "$opt" "$val" 1; jobs=$((10#$val)) jobs_given=1 ;;
    --interval) atleast "$opt" "$val" 1; interval=$((10#$val)) ;;
    --seed) [[ $val =~ ^[0-9]{1,19}$ ]] || bad "$opt" "a non-negative integer below 10^19" "$val"
      seed=$val ;;
    --max-growth) atleast "$opt" "$val" 0; max_growth=$((10#$val)) ;;
    --max-time) atleast "$opt" "$val" 0; max_time=$((10#$val)) ;;
    --bin) bin=$val ;;
    --work) work=$val ;;
  esac
done
# Debian's python3 (stdlib only), not whatever python3 a version manager puts first in PATH.
python=/usr/bin/python3
if [[ ! -x $python ]]; then
  python=$(command -v python3) || { echo "error: python3 is needed for the summary" >&2; exit 2; }
fi
((resume)) && [[ -z $work ]] && bad --resume "--work DIR naming the soak to continue" "no --work"
[[ -n $work ]] || work="${TMPDIR:-/tmp}/dmsnav-soak-$(date -u +%Y%m%d-%H%M%S)"
work=$(realpath -m "$work")
case "$work/" in
  "$(realpath "$repo")/"*) bad --work "a folder outside the repository" "$work" ;;
esac
mkdir -p "$work" || bad --work "a folder that can be created" "$work"

# --- The binary: a private copy, so the soak is of one build from start to end. -------------------
if ((resume)); then
  [[ -x $work/dmsnav && -f $work/suite.yaml ]] ||
    bad --resume "a soak folder (dmsnav, suite.yaml)" "$work"
  read -r episodes pieces jobs_planned < "$work/plan.txt" ||
    bad --resume "a soak folder with plan.txt" "$work"
  ((jobs_given)) || jobs=$jobs_planned
else
  [[ -x $bin ]] || bad --bin "an executable dmsnav" "$bin"
  "$bin" --help >/dev/null 2>&1 || bad --bin "a dmsnav that answers --help" "$bin"
  cp "$bin" "$work/dmsnav"
  {
    echo "binary: $(readlink -f "$bin")"
    echo "sha256: $(sha256sum "$work/dmsnav" | cut -d' ' -f1)"
    echo "binary mtime: $(date -u -r "$bin" '+%Y-%m-%dT%H:%M:%SZ')"
    echo "repo HEAD at soak start: $(git -C "$repo" rev-parse HEAD 2>/dev/null || echo unknown)"
    echo "uncommitted changes at soak start:" \
      "$(git -C "$repo" status --short 2>/dev/null | wc -l) files"
    echo "host: $(uname -srm), $(nproc) cores"
  } > "$work/binary.txt"
fi
dmsnav="$work/dmsnav"

# --- The scenarios: every file a built-in suite names, plus every other scenarios/**.yaml that
# loads.
if ((!resume)); then
  : > "$work/scenarios.txt"
  : > "$work/skipped_scenarios.txt"
  declare -A seen=()
  add() { # path, from_suite
    local real
    real=$(readlink -f "$1") || return
    [[ -n ${seen[$real]:-} ]] && return
    seen[$real]=1
    if "$dmsnav" validate "$real" >"$work/validate.out" 2>&1; then
      echo "$real" >> "$work/scenarios.txt"
    elif (($2)); then
      echo "error: $real (named by a built-in suite) does not load:" >&2
      cat "$work/validate.out" >&2
      exit 2
    else
      printf '%s\t%s\n' "$real" "$(tr '\n' ' ' < "$work/validate.out")" \
        >> "$work/skipped_scenarios.txt"
    fi
  }
  for suite in "$repo"/suites/*.yaml; do
    while IFS= read -r file; do
      add "$repo/suites/$file" 1
    done < <(sed -nE 's/.*file:[[:space:]]*([^,}[:space:]]+).*/\1/p' "$suite")
  done
  while IFS= read -r file; do add "$file" 0; done < <(find "$repo/scenarios" -name '*.yaml' | sort)
  rm -f "$work/validate.out"

  # --- The suite: runs per scenario so that runs x 3 systems sums to the total. ------------------
  mapfile -t files < "$work/scenarios.txt"
  count=${#files[@]}
  ((count > 0)) || { echo "error: no scenario loads" >&2; exit 2; }
  total_runs=$(((episodes + 2) / 3))
  episodes=$((total_runs * 3))
  base=$((total_runs / count)) extra=$((total_runs % count))
  {
    echo "# Generated by tools/soak.sh: $episodes episodes, every built-in scenario" \
      "x [none, std, dms]."
    echo "name: soak"
    echo "systems: [none, std, dms]"
    echo "seed: $seed"
    echo "scenarios:"
    for i in "${!files[@]}"; do
      runs=$((base + (i < extra ? 1 : 0)))
      ((runs > 0)) && echo "  - {file: \"${files[$i]}\", runs: $runs}"
    done
  } > "$work/suite.yaml"
  ((base == 0)) &&
    echo "note: $episodes episodes cover only $total_runs of the $count scenarios" >&2
  [[ -n $pieces ]] || pieces=$(((episodes + piece_size - 1) / piece_size))
  ((pieces <= episodes)) || pieces=$episodes
  # --shard I/P takes the tasks whose canonical index is I mod P, and the canonical order
  # interleaves the 3 systems: with P a multiple of 3 each piece would run one system only.
  if ((pieces % 3 == 0)); then
    echo "note: $pieces pieces would each run a single system; using $((pieces + 1))" >&2
    pieces=$((pieces + 1))
  fi
  echo "$episodes $pieces $jobs" > "$work/plan.txt"
  {
    printf 'time_s,unix_time,piece,pid,episodes_piece,episodes_total,rss_kb,hwm_kb,fds,children,'
    echo 'child_rss_max_kb,cpu_s'
  } > "$work/samples.csv"
  echo "piece,pid,start_unix,end_unix,exit_code,signal,stopped,episodes,planned" \
    > "$work/pieces.csv"
fi

echo "soak: $episodes episodes over $(grep -c 'file:' "$work/suite.yaml") scenarios" \
  "x ${#systems[@]} systems," \
  "$pieces piece(s), --jobs $jobs, work folder $work"

# --- Running the pieces. ------------------------------------------------------------------------
start_unix=$(date +%s.%N)
if [[ -f $work/start_unix ]]; then
  start_unix=$(cat "$work/start_unix")
else
  echo "$start_unix" > "$work/start_unix"
fi
current=""
interrupted=0 timed_out=0
# shellcheck disable=SC2317  # run by the trap below
on_signal() {
  interrupted=1
  # Only the piece this script started, by its pid.
  [[ -n $current ]] && kill -TERM "$current" 2>/dev/null
}
deadline=0
((max_time > 0)) && deadline=$(($(date +%s) + max_time))
trap on_signal INT TERM

lines() { # complete lines of a results file
  [[ -f $1 ]] && wc -l < "$1" || echo 0
}

# VmRSS and VmHWM of a pid in kB, "- -" once it is gone.
mem() {
  awk '/^VmRSS:/ {r = $2} /^VmHWM:/ {h = $2} END {print (r == "" ? "-" : r), (h == "" ? "-" : h)}' \
    "/proc/$1/status" 2>/dev/null || echo "- -"
}

hz=$(getconf CLK_TCK)
done_before=0
for ((p = 0; p < pieces; ++p)); do
  out="$work/piece_$p"
  if [[ -f $out/done ]]; then
    done_before=$((done_before + $(lines "$out/results.jsonl")))
    continue
  fi
  ((interrupted || timed_out)) && break
  mkdir -p "$out"
  args=(eval "$work/suite.yaml" --shard "$p/$pieces" --jobs "$jobs" --out "$out")
  [[ -f $out/results.jsonl ]] && args+=(--resume)
  piece_start=$(date +%s.%N)
  "$dmsnav" "${args[@]}" > "$out/stdout.txt" 2> "$out/stderr.txt" &
  current=$!
  echo "piece $p/$pieces: pid $current"
  share=$(((episodes - p + pieces - 1) / pieces)) # tasks i with i mod P == p
  next=0 n=0
  while kill -0 "$current" 2>/dev/null; do
    now=$(date +%s)
    if ((deadline > 0 && now >= deadline && !timed_out)); then
      timed_out=1
      echo "soak: --max-time $max_time s reached, stopping piece $p"
      kill -TERM "$current" 2>/dev/null
    fi
    if ((now >= next)); then
      next=$((now + interval))
      read -r rss hwm <<<"$(mem "$current")"
      # utime + stime + cutime + cstime (fields 14-17, after the ")" that ends the name): the CPU
      # time of the piece and of its episode processes reaped so far, in clock ticks.
      cpu=$(awk -v hz="$hz" '{sub(/.*\) /, ""); printf "%.2f", ($12 + $13 + $14 + $15) / hz}' \
        "/proc/$current/stat" 2>/dev/null)
      fds=$(find "/proc/$current/fd" -mindepth 1 -maxdepth 1 2>/dev/null | wc -l)
      kids=$(cat "/proc/$current/task/$current/children" 2>/dev/null)
      nkids=0 kid_max=0
      for kid in $kids; do
        read -r krss _ <<<"$(mem "$kid")"
        [[ $krss == - ]] && continue
        nkids=$((nkids + 1))
        ((krss > kid_max)) && kid_max=$krss
      done
      n=$(lines "$out/results.jsonl")
      # A process that ended during the sample leaves no stat to read: the sample is dropped.
      row="$p,$current,$n,$((done_before + n)),$rss,$hwm,$fds,$nkids,$kid_max,$cpu"
      [[ $rss == - || -z $cpu ]] || awk -v now="$(date +%s.%N)" -v t0="$start_unix" -v row="$row" \
        'BEGIN { printf "%.1f,%d,%s\n", now - t0, now, row }' >> "$work/samples.csv"
    fi
    # Once all its episodes are in, the piece sorts the results and writes its reports, for a
    # second or so, at its highest RSS: sampled every 0.2 s so that the peak is seen.
    if ((n >= share)); then
      next=0
      sleep 0.2
    else
      sleep 1
    fi
  done
  wait "$current"
  code=$?
  pid=$current current=""
  signal=""
  ((code > 128)) && signal=$(kill -l $((code - 128)) 2>/dev/null || echo $((code - 128)))
  n=$(lines "$out/results.jsonl")
  planned=$("$python" -c \
    'import json, sys; print(json.load(open(sys.argv[1]))["expected_episodes"])' \
    "$out/summary.json" 2>/dev/null)
  stopped=$((interrupted || timed_out))
  echo "$p,$pid,$piece_start,$(date +%s.%N),$code,$signal,$stopped,$n,$planned" \
    >> "$work/pieces.csv"
  if ((interrupted || timed_out)); then
    echo "piece $p: stopped after $n episodes"
    break
  fi
  ((code == 0)) && touch "$out/done"
  echo "piece $p: exit $code${signal:+ ($signal)}, $n episodes"
  done_before=$((done_before + n))
done

"$python" "$repo/tools/soak_report.py" "$work" --max-growth "$max_growth"
status=$?
((interrupted)) && exit 130
exit $status
}

main "$@"
