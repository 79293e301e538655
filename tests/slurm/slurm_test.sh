#!/usr/bin/env bash
# docs/scaling.md's Slurm array job on a real one-node Slurm: munged, slurmctld and slurmd started
# here on private ports with a private slurm.conf, state, spool, logs and munge key and socket.
# `sbatch --array=0-2` runs `shadecheck run --shard 3` once a task; the three reports, merged,
# must equal one run of the same cases, file by file and byte for byte (the journal aside, as in
# tests/support/report_folders.h), and each must come from its own array task.
# Skipped (exit 77) only where Slurm cannot run here: not root, no Slurm or MUNGE binaries, or
# daemons that do not start (their log tails are printed).
# Usage: slurm_test.sh SHADECHECK_BINARY
set -euo pipefail

readonly skip_code=77
readonly filters=(--filter 'directional/*' --filter 'spot/*')  # a few cases: seconds, not minutes
readonly tasks=3
readonly start_timeout=30  # seconds for a daemon to answer
readonly job_timeout=300   # seconds for the array job to finish

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
skip() {
  echo "SKIP: $*"
  exit "$skip_code"
}

[ $# -eq 1 ] || fail "usage: slurm_test.sh SHADECHECK_BINARY"
[ -x "$1" ] || fail "$1 is not an executable shadecheck (build the shadecheck target)"
shadecheck=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")

# The shard must come from Slurm alone: no variable of the caller may name one.
unset GTEST_SHARD_INDEX GTEST_TOTAL_SHARDS JOB_COMPLETION_INDEX SHADECHECK_TOTAL_SHARDS
unset SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_MIN SLURM_ARRAY_TASK_STEP SLURM_ARRAY_TASK_COUNT

[ "$(id -u)" -eq 0 ] ||
  skip "not root: the test starts its own slurmd, which needs root to start jobs"
PATH=$PATH:/usr/sbin:/sbin
for tool in munged slurmctld slurmd sbatch squeue scontrol python3; do
  command -v "$tool" > /dev/null ||
    skip "no $tool on PATH (Debian: apt-get install slurm-wlm munge)"
done

work=$(mktemp -d)
pids=()   # daemons started here and still running, stopped in reverse order
jobid=''
# Stops daemon PID if it is still this script's child (a PID that ended may have been reused).
stop_daemon() {
  local pid=$1 kept=() p
  if [ "$(ps -o ppid= -p "$pid" 2> /dev/null | tr -d ' ')" = "$$" ]; then
    kill "$pid" 2> /dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2> /dev/null || true
  fi
  wait "$pid" 2> /dev/null || true
  for p in "${pids[@]}"; do [ "$p" = "$pid" ] || kept+=("$p"); done
  pids=("${kept[@]}")
}
cleanup() {
  local status=$?
  if [ -n "$jobid" ] && scancel "$jobid" 2> /dev/null; then
    for _ in $(seq 20); do [ -z "$(squeue -h -j "$jobid" 2> /dev/null)" ] && break; sleep 0.5; done
  fi
  while [ ${#pids[@]} -gt 0 ]; do stop_daemon "${pids[-1]}"; done
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# Skips with the tail of each log given: a daemon that will not start here is not a failure of
# shadecheck.
skip_with_logs() {
  local reason=$1 log
  shift
  for log in "$@"; do
    echo "--- tail of $(basename "$log")"
    tail -n 20 "$log" 2> /dev/null || echo "(no log)"
  done
  skip "$reason"
}

# Waits until `command...` succeeds while the daemon PID lives; 1 if it died or timed out.
wait_for() {
  local pid=$1
  shift
  for _ in $(seq $((start_timeout * 5))); do
    kill -0 "$pid" 2> /dev/null || return 1
    "$@" > /dev/null 2>&1 && return 0
    sleep 0.2
  done
  return 1
}

# A TCP port nobody on this machine holds (listening or connected), from a range outside both
# Slurm's defaults (6817-6819) and Linux's ephemeral ports.
port_in_use() {
  local hex
  hex=$(printf '%04X' "$1")
  awk -v p="$hex" 'FNR > 1 && substr($2, length($2) - 3) == p { found = 1 } END { exit !found }' \
    /proc/net/tcp /proc/net/tcp6 2> /dev/null
}
free_port() {
  local port
  while :; do
    port=$((20000 + RANDOM % 12000))
    port_in_use "$port" || { echo "$port"; return; }
  done
}

# MUNGE: its own key, socket, PID, seed and log files. --force: the socket's folder is private
# (every client here is root), which munged would otherwise refuse.
mkdir -m 700 "$work/munge" "$work/log" "$work/state" "$work/spool"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
socket=$work/munge/munge.socket
munged --foreground --force --socket="$socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" \
  --log-file="$work/log/munged.log" > "$work/log/munged.out" 2>&1 &
pids+=($!)
wait_for "${pids[-1]}" test -S "$socket" ||
  skip_with_logs "munged did not start" "$work/log/munged.out" "$work/log/munged.log"

node=$(hostname -s)
cpus=$(nproc)
conf=$work/slurm.conf
: > "$work/plugstack.conf"  # no SPANK plugins from /etc/slurm
write_conf() {
  cat > "$conf" << EOF
ClusterName=shadecheck
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$1
SlurmdPort=$2
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
PlugStackConfig=$work/plugstack.conf
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=shadecheck Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}
export SLURM_CONF=$conf

# slurmctld, then slurmd, each in the foreground of its own background job. A port taken between
# free_port and the daemon's bind (another test doing the same) gets a second and third try.
node_idle() {
  scontrol show node "$node" | grep -Eq 'State=IDLE( |$)'
}
started=''
for attempt in 1 2 3; do
  ctld_port=$(free_port)
  slurmd_port=$(free_port)
  [ "$slurmd_port" != "$ctld_port" ] || continue
  write_conf "$ctld_port" "$slurmd_port"
  rm -rf "${work:?}/state/"* "${work:?}/spool/"*
  slurmctld -D -i -f "$conf" > "$work/log/slurmctld.out" 2>&1 &
  ctld=$!
  pids+=("$ctld")
  if ! wait_for "$ctld" scontrol ping; then
    echo "slurmctld on port $ctld_port did not answer (try $attempt)"
    stop_daemon "$ctld"
    continue
  fi
  slurmd -D -f "$conf" -N "$node" > "$work/log/slurmd.out" 2>&1 &
  slurmd_pid=$!
  pids+=("$slurmd_pid")
  if ! wait_for "$slurmd_pid" node_idle; then
    echo "slurmd on port $slurmd_port did not register an idle node (try $attempt)"
    stop_daemon "$slurmd_pid"
    stop_daemon "$ctld"
    continue
  fi
  started=yes
  break
done
[ -n "$started" ] ||
  skip_with_logs "slurmctld and slurmd did not start" "$work/log/slurmctld.out" \
    "$work/log/slurmctld.log" "$work/log/slurmd.out" "$work/log/slurmd.log"
echo "Slurm up: node $node ($cpus CPUs), slurmctld port $ctld_port, slurmd port $slurmd_port"

# docs/scaling.md's array job, with a small selection of cases, naming its task in its output.
mkdir "$work/submit"
cd "$work/submit"
run=$(printf '%q ' "$shadecheck" run --shard "$tasks" "${filters[@]}")
cat > shard.sbatch << EOF
#!/bin/bash
#SBATCH --job-name=shadecheck
#SBATCH --array=0-$((tasks - 1))
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=slurm-%A_%a.out
cd "\$SLURM_SUBMIT_DIR"
echo "array task \$SLURM_ARRAY_TASK_ID of job \$SLURM_ARRAY_JOB_ID on \$SLURMD_NODENAME"
${run}--report-dir "shards/\$SLURM_ARRAY_TASK_ID"
echo "shadecheck exited \$?"
exit 0
EOF
started_at=$SECONDS
jobid=$(sbatch --parsable shard.sbatch) || fail "sbatch refused the array job"
jobid=${jobid%%;*}  # --parsable prints ID or ID;CLUSTER
echo "submitted array job $jobid"
finished=''
for _ in $(seq "$job_timeout"); do
  if queued=$(squeue -h -j "$jobid" -o '%i %T' 2> /dev/null) && [ -z "$queued" ]; then
    finished=yes
    break
  fi
  sleep 1
done
[ -n "$finished" ] || fail "array job $jobid not finished after ${job_timeout}s: ${queued-}"
echo "array job $jobid finished in $((SECONDS - started_at))s"
records=$(scontrol show job "$jobid" -o) || fail "scontrol knows no job $jobid"

# The same cases as one run, outside Slurm.
single_status=0
"$shadecheck" run "${filters[@]}" --report-dir "$work/whole" > "$work/whole.log" 2>&1 ||
  single_status=$?
[ "$single_status" -le 1 ] || {
  cat "$work/whole.log" >&2
  fail "the single run exited $single_status"
}
case_count() {
  python3 -c 'import json, sys; print(len(json.load(open(sys.argv[1]))["cases"]))' "$1"
}
whole_cases=$(case_count "$work/whole/report.json")

# Task I completed under Slurm, said so in its output, and wrote shard I of the run's cases.
shard_cases=0
shards=()
for ((i = 0; i < tasks; i++)); do
  record=$(grep -E "(^| )ArrayTaskId=$i( |$)" <<< "$records") ||
    fail "scontrol show job $jobid has no array task $i: $records"
  grep -Eq '(^| )JobState=COMPLETED( |$)' <<< "$record" ||
    fail "array task $i did not complete: $record"
  grep -Eq '(^| )ExitCode=0:0( |$)' <<< "$record" || fail "array task $i failed: $record"
  out=slurm-${jobid}_$i.out
  [ -f "$out" ] || fail "array task $i wrote no $out"
  grep -Fxq "array task $i of job $jobid on $node" "$out" ||
    fail "$out does not come from array task $i: $(cat "$out")"
  grep -Fxq "shadecheck exited $single_status" "$out" ||
    fail "task $i's shadecheck did not exit $single_status as the single run: $(cat "$out")"
  report=shards/$i/report.json
  [ -s "$report" ] || fail "array task $i wrote no $report: $(cat "$out")"
  shard=$(python3 -c 'import json, sys; s = json.load(open(sys.argv[1]))["shard"]
print(s["index"], s["total"], s["run_cases"])' "$report") || fail "$report has no shard"
  read -r index total of_run <<< "$shard"
  [ "$index $total" = "$i $tasks" ] || fail "$report is shard $index of $total, not $i of $tasks"
  [ "$of_run" -eq "$whole_cases" ] ||
    fail "$report counts $of_run cases in the run, the single run has $whole_cases"
  cases=$(case_count "$report")
  [ "$cases" -ge 1 ] || fail "shard $i ran no case"
  shard_cases=$((shard_cases + cases))
  shards+=("shards/$i")
  echo "array task $i: COMPLETED, shard $index/$total, $cases of $of_run cases"
done
[ "$shard_cases" -eq "$whole_cases" ] ||
  fail "the shards ran $shard_cases cases together, the single run $whole_cases"

# Merged, the shards are the single run: the same files, each byte for byte.
merge_status=0
"$shadecheck" merge "${shards[@]}" --report-dir "$work/merged" > "$work/merge.log" 2>&1 ||
  merge_status=$?
[ "$merge_status" -eq "$single_status" ] || {
  cat "$work/merge.log" >&2
  fail "merge exited $merge_status, the single run $single_status"
}
for file in report.json junit.xml report.html; do
  [ -s "$work/whole/$file" ] || fail "the single run wrote no $file"
done
images=$(find "$work/whole" -name '*.png' | wc -l)
[ "$images" -ge 1 ] || fail "the single run wrote no image"
diff -r --exclude=journal.jsonl "$work/whole" "$work/merged" ||
  fail "the merged report differs from the single run's"
echo "the merged shards of $tasks array tasks equal the single run, byte for byte:" \
  "$whole_cases cases, $images images"
