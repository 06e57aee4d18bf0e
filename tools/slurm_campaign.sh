#!/usr/bin/env bash
# A real Slurm run of a sharded campaign, on one machine (docs/slurm.md). As root on Debian 12:
# installs slurm-wlm and munge if missing (apt-get, nothing else), starts a private munged and a
# single-node cluster (slurmctld + slurmd, node `localhost`, one partition) whose config, state and
# logs live in a temporary folder, submits the campaign as a 4-task array job running
# `dmsnav eval SUITE --shard auto`, waits for it, merges the shards with `dmsnav merge`, runs the
# same campaign unsharded, and compares the two. Every daemon it started is stopped at exit, also on
# failure. Exit 0 only if the merged campaign equals the single-machine one; 2 bad input; 1 otherwise.
#
# Usage: tools/slurm_campaign.sh [DMSNAV] [--suite FILE] [--shards N] [--keep]
#   DMSNAV    the dmsnav binary (default build/release/apps/dmsnav, built with scripts/build.sh
#             release if missing)
#   --suite   the campaign (default tools/slurm_suite.yaml, 18 episodes)
#   --shards  array size (default 4: --array=0-3)
#   --keep    keep the temporary folder (config, logs, shard and merged results); it is also kept
#             when the check fails
# Opt-in: scripts/test.sh does not call it (it installs packages and starts daemons; docs/slurm.md).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"

usage() { sed -n '10,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0; }
# Bad input: exit 2 with the project's message shape, the command standing where the file would.
bad() { echo "error: slurm_campaign.sh: $1: expected $2, got '$3'" >&2; exit 2; }
die() { echo "slurm_campaign: $*" >&2; exit 1; }
log() { printf '[%s] %s\n' "$(date +%T)" "$*"; }

dmsnav="" suite="$root/tools/slurm_suite.yaml" shards=4 keep=0
while (($#)); do
  case "$1" in
    --suite) [[ $# -ge 2 ]] || bad --suite "a suite file" ""; suite="$2"; shift 2 ;;
    --shards) [[ $# -ge 2 && "${2:-}" =~ ^[1-9][0-9]{0,2}$ ]] || bad --shards "an integer 1 to 999" "${2:-}"
              shards="$2"; shift 2 ;;
    --keep) keep=1; shift ;;
    -h|--help) usage ;;
    -*) bad "$1" "DMSNAV, --suite FILE, --shards N or --keep (--help)" "$1" ;;
    *) [[ -z "$dmsnav" ]] || bad DMSNAV "one dmsnav binary" "$dmsnav $1"; dmsnav="$1"; shift ;;
  esac
done

[[ $(id -u) -eq 0 ]] || die "must run as root (it installs packages and starts slurmctld, slurmd, munged)"
[[ -f "$suite" ]] || bad --suite "an existing suite file" "$suite"
suite="$(cd "$(dirname "$suite")" && pwd)/$(basename "$suite")"

if [[ -z "$dmsnav" ]]; then
  dmsnav="$root/build/release/apps/dmsnav"
  if [[ ! -x "$dmsnav" ]]; then
    log "no $dmsnav: building it (scripts/build.sh release)"
    "$root/scripts/build.sh" release
  fi
fi
[[ -f "$dmsnav" && -x "$dmsnav" ]] || bad DMSNAV "an executable dmsnav binary" "$dmsnav"
dmsnav="$(cd "$(dirname "$dmsnav")" && pwd)/$(basename "$dmsnav")"
# A bad suite is bad input here, before any package or daemon, not four FAILED array tasks later.
"$dmsnav" validate "$suite" >/dev/null || exit $?

# --- packages --------------------------------------------------------------------------------------
missing=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  log "installing ${missing[*]} (apt-get)"
  # The packages' maintainer scripts would start the system's munge/slurm services where an init
  # system runs them; this run brings its own daemons, so keep the packaged ones stopped
  # (policy-rc.d exit 101: "action forbidden"), and only if no policy is in place already.
  policy=/usr/sbin/policy-rc.d
  own_policy=0
  if [[ ! -e $policy ]]; then printf '#!/bin/sh\nexit 101\n' >$policy && chmod 755 $policy && own_policy=1; fi
  status=0
  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
      --no-install-recommends slurm-wlm munge; } || status=$?
  ((own_policy)) && rm -f $policy
  ((status == 0)) || die "apt-get install slurm-wlm munge failed ($status)"
fi
for tool in munged sbatch squeue scontrol slurmctld slurmd; do
  command -v $tool >/dev/null || die "no $tool after installing slurm-wlm and munge"
done

for port in 6817 6818; do  # slurmctld's and slurmd's default ports, which slurm.conf below uses
  if (: >"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
    die "port $port is in use (another Slurm on this machine?); stop it first"
  fi
done

# --- the temporary cluster -------------------------------------------------------------------------
work="$(mktemp -d /tmp/dmsnav-slurm.XXXXXX)"   # 0700, owned by root: munged insists on both
mkdir -p "$work"/{etc,munge,state,spool,log,jobs,results}
pids=() jobid="" ok=0

stop_pid() {  # TERM, up to 15 s, then KILL: one daemon this script started
  local pid=$1 i
  kill -0 "$pid" 2>/dev/null || return 0
  kill -TERM "$pid" 2>/dev/null
  for ((i = 0; i < 150; i++)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null || true
}

cleanup() {
  local status=$? i
  set +e
  if [[ -n "$jobid" ]] && squeue -h -j "$jobid" 2>/dev/null | grep -q .; then
    log "cancelling job $jobid"
    scancel "$jobid"
    for ((i = 0; i < 30; i++)); do squeue -h -j "$jobid" 2>/dev/null | grep -q . || break; sleep 1; done
  fi
  # Reverse start order: slurmd, slurmctld, munged.
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do stop_pid "${pids[i]}"; done
  if ((ok == 0)); then
    for f in "$work"/log/*.log "$work"/jobs/*.out; do
      [[ -s "$f" ]] || continue
      echo "--- last lines of $f"; tail -n 15 "$f"
    done
  fi
  if ((keep || ok == 0)); then
    echo "slurm_campaign: kept $work (config, logs, results)"
  else
    rm -rf "$work"
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# munge: a fresh key and a private munged on its own socket, so a system munged (if any) is untouched.
if command -v mungekey >/dev/null; then
  mungekey --create --keyfile="$work/munge/munge.key"
else
  dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
fi
chmod 400 "$work/munge/munge.key"
socket="$work/munge/munge.socket"
munged --foreground --force --key-file="$work/munge/munge.key" --socket="$socket" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" \
  >"$work/log/munged.log" 2>&1 &
pids+=($!)
for ((i = 0; i < 50; i++)); do [[ -S "$socket" ]] && break; sleep 0.1; done
munge --socket="$socket" -n | unmunge --socket="$socket" >/dev/null || die "munged does not answer"
log "munged up (socket $socket)"

# The node as slurmd itself sees it (CPUs, sockets, cores, threads, memory), renamed `localhost`: a
# node whose config claims more than slurmd detects is drained.
hw="$(slurmd -C | head -n 1 | sed -E 's/^NodeName=[^ ]+ //; s/ ?UpTime=.*//')"
[[ "$hw" == *CPUs=* ]] || die "slurmd -C printed no CPUs: $hw"
export SLURM_CONF="$work/etc/slurm.conf"
cat >"$SLURM_CONF" <<EOF
# Written by tools/slurm_campaign.sh: a single-node cluster, no systemd, no database.
ClusterName=dmsnav
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
SlurmctldPort=6817
SlurmdPort=6818
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# Containers without systemd (and often without writable cgroups): track job processes through
# /proc and bind no tasks to CPUs, so no job needs a cgroup of its own.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
# No slurmdbd (it needs a MySQL/MariaDB server), hence no sacct: finished jobs are logged to a text
# file instead, one line per array task with its state, exit code and times.
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$work/log/jobcomp.txt
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
# Keep finished jobs in slurmctld for 10 minutes so that scontrol can print their states and times.
MinJobAge=600
NodeName=localhost NodeAddr=127.0.0.1 $hw State=UNKNOWN
PartitionName=main Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
# slurmd 22.05 reads cgroup.conf and loads a cgroup plugin whatever the plugins above are (it dies on
# an unreadable file). autodetect takes v1 on a v1 or hybrid host; on a cgroup v2 host without
# systemd, IgnoreSystemd=yes makes cgroup/v2 build its hierarchy itself instead of asking systemd
# (over D-Bus) for a scope, which fails there. Nothing is constrained: the jobs need no limits.
cat >"$work/etc/cgroup.conf" <<EOF
CgroupPlugin=autodetect
IgnoreSystemd=yes
ConstrainCores=no
ConstrainRAMSpace=no
ConstrainDevices=no
EOF

# -D: in the foreground of a background job, so that this script has their pids; -c: no old state.
slurmctld -D -c -f "$SLURM_CONF" >"$work/log/slurmctld.stderr" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" >"$work/log/slurmd.stderr" 2>&1 &
pids+=($!)
state=""
for ((i = 0; i < 60; i++)); do
  state="$(sinfo -h -n localhost -o %T 2>/dev/null || true)"
  [[ "$state" == idle ]] && break
  for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null || die "a daemon exited during start-up"; done
  sleep 1
done
[[ "$state" == idle ]] || { scontrol show node localhost || true; die "node localhost is '$state', not idle, after 60 s"; }
log "cluster up: $(sinfo -h -o '%P %D nodes, %c CPUs, %T')"
sinfo

# --- the array job ---------------------------------------------------------------------------------
results="$work/results"
jobs_total=$(nproc)
cat >"$work/shard.sbatch" <<EOF
#!/bin/bash
#SBATCH --job-name=dmsnav-shards
#SBATCH --cpus-per-task=1
#SBATCH --output=$work/jobs/%A_%a.out
set -euo pipefail
echo "task \$SLURM_ARRAY_TASK_ID of \$SLURM_ARRAY_TASK_COUNT on \$SLURMD_NODENAME, \$SLURM_CPUS_PER_TASK CPU"
exec $(printf %q "$dmsnav") eval $(printf %q "$suite") --shard auto --jobs "\$SLURM_CPUS_PER_TASK" \\
  --out $(printf %q "$results")/shard_\$SLURM_ARRAY_TASK_ID
EOF
log "sbatch --array=0-$((shards - 1)) $work/shard.sbatch"
jobid="$(sbatch --parsable --array=0-$((shards - 1)) --chdir="$root" "$work/shard.sbatch")"
jobid="${jobid%%;*}"
log "submitted array job $jobid"
submitted=$SECONDS

start=$SECONDS last=""
while :; do
  now="$(squeue -h -j "$jobid" -o '%i %T %M %R' 2>/dev/null | sort -V || true)"
  if [[ "$now" != "$last" ]]; then
    log "squeue -j $jobid:"
    if [[ -n "$now" ]]; then sed 's/^/    /' <<<"$now"; else echo "    (no job left in the queue)"; fi
    last="$now"
  fi
  [[ -z "$now" ]] && break
  ((SECONDS - start < 1800)) || die "the array job is still queued or running after 30 min"
  sleep 2
done

array_seconds=$((SECONDS - submitted))
log "scontrol show job $jobid (one line per array task):"
scontrol -o show job "$jobid" | awk '{
  for (i = 1; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = substr($i, length(kv[1]) + 2) }
  printf "    %s_%s JobId=%s %s ExitCode=%s Submit=%s Start=%s End=%s RunTime=%s %s\n", v["ArrayJobId"],
    v["ArrayTaskId"], v["JobId"], v["JobState"], v["ExitCode"], v["SubmitTime"], v["StartTime"],
    v["EndTime"], v["RunTime"], v["NodeList"] }' | sort -V
log "job completion log (JobCompType=jobcomp/filetxt; sacct needs slurmdbd):"
sed -E 's/ (UserId|GroupId|TimeLimit|NodeCnt|WorkDir|ReservationName|Tres|Account|QOS|WcKey|Cluster|EligibleTime|DerivedExitCode)=[^ ]*//g; s/^/    /' \
  "$work/log/jobcomp.txt"
for f in "$work"/jobs/*.out; do echo "--- $f"; cat "$f"; done
states="$(scontrol -o show job "$jobid" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c |
  awk '{ printf "%s%s x%s", sep, substr($2, 10), $1; sep = ", " }')"
done_ok="$(scontrol -o show job "$jobid" | grep -c 'JobState=COMPLETED.*ExitCode=0:0' || true)"
((done_ok == shards)) || die "$done_ok of $shards array tasks COMPLETED with exit 0: $states"

# --- merge, single run, comparison -----------------------------------------------------------------
shard_dirs=()
for ((i = 0; i < shards; i++)); do
  shard_dirs+=("$results/shard_$i")
  # --shard auto must have turned SLURM_ARRAY_TASK_ID/_COUNT into slice i of N.
  grep -q "^ \"shard\": \"$i/$shards\"" "$results/shard_$i/campaign.json" ||
    die "$results/shard_$i/campaign.json is not shard $i/$shards: $(grep '"shard"' "$results/shard_$i/campaign.json")"
done
log "each shard_i/campaign.json says \"shard\": \"i/$shards\""
log "dmsnav merge ${shard_dirs[*]} --out $results/merged"
"$dmsnav" merge "${shard_dirs[@]}" --out "$results/merged"
log "dmsnav eval $suite --jobs $jobs_total --out $results/single (no shards, no Slurm)"
single_start=$SECONDS
"$dmsnav" eval "$suite" --jobs "$jobs_total" --out "$results/single" 2>&1 | tail -n 3
single_seconds=$((SECONDS - single_start))

# Excluded from the comparison, and why:
#   summary.json and campaign.json: the top-level "wall_time" (the merge sums the shards' wall
#     clocks; a single run measures its own). campaign.json holds nothing else that differs: the
#     merged folder writes shard "0/1" like an unsharded run.
#   results.jsonl: each episode's metrics.wall_time (real seconds the episode took), and the line
#     order (finish order in a run's log; canonical order after a merge), hence sorted.
# Everything else must be byte-identical: report.md and plots/*.svg too, which hold no wall clock.
cmp_files() {  # label, normalised single, normalised merged
  if cmp -s "$2" "$3"; then
    echo "    equal:   $1"
  else
    echo "    DIFFERS: $1"; diff "$2" "$3" | cut -c1-240 | head -n 20 || true; failed=1
  fi
}
norm="$work/compare"
mkdir -p "$norm"
failed=0
for d in single merged; do
  grep -v '^ "wall_time": ' "$results/$d/summary.json" >"$norm/$d.summary.json"
  grep -v '^ "wall_time": ' "$results/$d/campaign.json" >"$norm/$d.campaign.json"
  sed -E 's/"wall_time":[-+0-9.eE]+,?//' "$results/$d/results.jsonl" | LC_ALL=C sort >"$norm/$d.results.jsonl"
  (cd "$results/$d" && find . -name '*.svg' | LC_ALL=C sort) >"$norm/$d.plots"
done
log "comparing $results/merged with $results/single:"
single_n=$(wc -l <"$results/single/results.jsonl") merged_n=$(wc -l <"$results/merged/results.jsonl")
echo "    episodes: single $single_n, merged $merged_n (shards: $(for d in "${shard_dirs[@]}"; do
  printf '%s ' "$(wc -l <"$d/results.jsonl")"; done))"
((single_n > 0)) || { echo "    DIFFERS: the single run wrote no episode"; failed=1; }
grep -q '^ "wall_time": ' "$results/merged/summary.json" || { echo "    DIFFERS: no wall_time line"; failed=1; }
cmp_files "summary.json without wall_time" "$norm/single.summary.json" "$norm/merged.summary.json"
cmp_files "campaign.json without wall_time" "$norm/single.campaign.json" "$norm/merged.campaign.json"
cmp_files "results.jsonl without metrics.wall_time, sorted" "$norm/single.results.jsonl" "$norm/merged.results.jsonl"
cmp_files "report.md" "$results/single/report.md" "$results/merged/report.md"
cmp_files "list of plots" "$norm/single.plots" "$norm/merged.plots"
while read -r svg; do
  cmp_files "$svg" "$results/single/$svg" "$results/merged/$svg"
done <"$norm/single.plots"

if ((failed)); then
  echo "slurm_campaign: FAILED: the merged Slurm campaign differs from the single-machine run"
  exit 1
fi
ok=1
echo "slurm_campaign: OK: job $jobid, $shards array tasks (${array_seconds} s from sbatch to an empty" \
  "queue), merged campaign equals the single-machine run (${single_seconds} s)"
