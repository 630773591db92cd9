#!/usr/bin/env bash
# A single-node Slurm on this machine (root, Debian 12), for trying the workflow's SLURM
# profile without a cluster. Every config, key, socket, state, spool and log file lives
# in one temporary directory; nothing is written to /etc/slurm, /etc/munge, /run or /var.
#
#   tools/slurm-local.sh run CMD [ARGS...]  # start, run CMD with SLURM_CONF set, stop
#   tools/slurm-local.sh start [DIR]        # start; prints the `export SLURM_CONF=...` line
#   tools/slurm-local.sh stop DIR           # stop its jobs and daemons, remove DIR
#   tools/slurm-local.sh install            # only install slurm-wlm and munge if missing
#
# One partition, `compute` (the name workflow/profiles/slurm uses), holds all the cores.
# There is no job accounting (no slurmdbd): sacct fails and Snakemake's SLURM executor
# falls back to `scontrol show job`, so finished jobs are kept queryable (MinJobAge).
# munged, slurmctld and slurmd run in the foreground (they do not fork themselves away
# to pid 1), children of the shell that starts them; DIR/daemons names them by pid and
# start time. `stop` stops each by its pid and returns only once each, and each slurmstepd
# and job process, has left the process table (a zombie, exited but not yet reaped by its
# parent, has not). Under `run` that shell stays their parent to the end and, a child
# subreaper, also becomes the parent of whatever the cluster orphans, and reaps it all.
set -euo pipefail

PARTITION=${HYDEM_SLURM_PARTITION:-compute}

die() { echo "slurm-local: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || die "run as root (the daemons and jobs run as root)"

install_missing() {
  local missing=() p
  for p in slurm-wlm munge; do
    [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" = "install ok installed" ] || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "slurm-local: installing ${missing[*]}"
  # The packages' own services must not start: this script runs its own daemons.
  local made_policy=
  if [ ! -e /usr/sbin/policy-rc.d ]; then
    printf '#!/bin/sh\nexit 101\n' > /usr/sbin/policy-rc.d && chmod +x /usr/sbin/policy-rc.d
    made_policy=1
  fi
  local rc=0
  { apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"; } || rc=$?
  [ -z "$made_policy" ] || rm -f /usr/sbin/policy-rc.d
  return $rc
}

# Processes are named by "PID START": START, from /proc/PID/stat (field 22, clock ticks
# after boot), tells the process apart from a later one given the same pid.
# probe PID START: the process's state and parent into P_STATE and P_PARENT; false once it
# has left the process table. A zombie has not (state Z): ps and pgrep list it until its
# parent reaps it. Builtins only (no subshell).
probe() {
  local line f
  { read -r line < "/proc/$1/stat"; } 2>/dev/null || return 1
  read -ra f <<< "${line##*) }"   # the fields from the state on (a command name may hold spaces)
  [ "${f[19]}" = "$2" ] || return 1
  P_STATE=${f[0]} P_PARENT=${f[1]}
}

# start_time PID: the process's START into P_START; false if there is no such process.
start_time() {
  local line f
  { read -r line < "/proc/$1/stat"; } 2>/dev/null || return 1
  read -ra f <<< "${line##*) }"
  P_START=${f[19]}
}

# find_jobs DIR: the processes of the cluster in DIR other than its daemons, "PID START"
# each, into JOBS: slurmstepd and the jobs, found by the SLURM_CONF=DIR/slurm.conf in the
# environment they were started with (a job's has SLURM_JOB_ID too; slurmstepd keeps
# slurmd's). Other processes that name the cluster (a shell of the user's, srun) are not
# the cluster's to stop. Builtins only, so that no subshell of this script is counted.
find_jobs() {
  local dir=$1 stepd f pid kv ours job
  stepd=$(command -v slurmstepd)
  JOBS=()
  for f in /proc/[0-9]*/environ; do
    pid=${f#/proc/}
    pid=${pid%/environ}
    [ "$pid" != $$ ] || continue
    ours= job=
    { while IFS= read -r -d '' kv; do
        case $kv in
          "SLURM_CONF=$dir/slurm.conf") ours=1 ;;
          SLURM_JOB_ID=*) job=1 ;;
        esac
      done < "$f"; } 2>/dev/null || true
    [ -n "$ours" ] || continue
    [ -n "$job" ] || [ "/proc/$pid/exe" -ef "$stepd" ] || continue
    ! start_time "$pid" || JOBS+=("$pid $P_START")
  done
  return 0
}

write_config() {
  local dir=$1 host node
  host=$(hostname -s)
  # slurmd -C gives this machine's CPU layout and memory in slurm.conf syntax.
  node=$(slurmd -C | head -n1 | sed "s/^NodeName=[^ ]*/NodeName=$host NodeAddr=127.0.0.1/")
  cat > "$dir/slurm.conf" <<EOF
ClusterName=hydemlocal
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=${HYDEM_SLURMCTLD_PORT:-6817}
SlurmdPort=${HYDEM_SLURMD_PORT:-6818}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
PlugStackConfig=$dir/plugstack.conf
# No cgroups, no accounting: nothing outside this directory, nothing a container lacks.
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
# Without accounting, scontrol is the only record of a finished job: keep it a day.
MinJobAge=86400
$node State=UNKNOWN
PartitionName=$PARTITION Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  : > "$dir/plugstack.conf"
}

# launch DIR NAME ARGS...: the daemon NAME in the foreground, a child of this shell, in a
# session of its own (a Ctrl-C at the terminal reaches it only through stop); its output
# goes to DIR/log/NAME.out and "PID START NAME" to DIR/daemons.
launch() {
  local dir=$1 name=$2
  shift 2
  setsid "$name" "$@" < /dev/null >> "$dir/log/$name.out" 2>&1 &
  start_time $! || die "$name exited at once (see $dir/log/$name.out)"
  echo "$! $P_START $name" >> "$dir/daemons"
}

start() {
  local dir=${1:-}
  install_missing
  if [ -z "$dir" ]; then dir=$(mktemp -d /tmp/hydem-slurm.XXXXXX); else mkdir -p "$dir"; fi
  dir=$(cd "$dir" && pwd)
  [ -e "$dir/slurm.conf" ] && die "$dir already holds a cluster (stop it first)"
  # munged wants its socket's directories searchable by all.
  chmod 711 "$dir"
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
  chmod 755 "$dir/munge"
  export SLURM_CONF=$dir/slurm.conf
  write_config "$dir"

  mungekey --create --keyfile="$dir/munge/munge.key" >/dev/null
  : > "$dir/daemons"
  launch "$dir" munged --foreground --key-file="$dir/munge/munge.key" \
    --socket="$dir/munge/munge.socket" --pid-file="$dir/munge/munged.pid" \
    --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed"
  local i
  for i in $(seq 1 100); do   # up to 10 s
    [ -S "$dir/munge/munge.socket" ] && break
    sleep 0.1
  done
  [ -S "$dir/munge/munge.socket" ] || { tail -n 20 "$dir"/log/munged.*; stop "$dir"; die "munged did not start"; } >&2
  launch "$dir" slurmctld -D
  launch "$dir" slurmd -D
  local state=
  for i in $(seq 1 120); do
    state=$(sinfo -h -N -p "$PARTITION" -o %t 2>/dev/null || true)
    [ "$state" = idle ] && break
    sleep 1
  done
  if [ "$state" != idle ]; then
    echo "slurm-local: node not idle after 120 s (state '$state'); logs in $dir/log" >&2
    tail -n 20 "$dir"/log/*.log >&2 || true
    stop "$dir"
    exit 1
  fi
  # Each pid noted is the daemon itself: setsid and the shell exec'd it without a fork.
  local pid start name
  while read -r pid start name; do
    [ "$(readlink "/proc/$pid/exe" 2>/dev/null)" = "$(readlink -f "$(command -v "$name")")" ] || {
      stop "$dir"; die "pid $pid is not $name"; }
  done < "$dir/daemons"
  echo "slurm-local: partition $PARTITION up ($(sinfo -h -p "$PARTITION" -o %C | cut -d/ -f4) cores)" >&2
  echo "export SLURM_CONF=$SLURM_CONF"
}

# wait_gone SECS "PID START [NAME]"...: waits up to SECS seconds until every process
# given has left the process table, reaping those that are children of this shell. False
# if some have not; they are then in LEFT, described.
wait_gone() {
  local secs=$1 i p pid start name
  shift
  local todo=("$@")
  for i in $(seq 1 $((secs * 5))); do
    LEFT=()
    for p in ${todo[@]+"${todo[@]}"}; do
      read -r pid start name <<< "$p"
      probe "$pid" "$start" || continue
      if [ "$P_STATE" = Z ] && [ "$P_PARENT" = $$ ]; then
        wait "$pid" 2>/dev/null || true
        probe "$pid" "$start" || continue
      fi
      LEFT+=("$p")
    done
    [ ${#LEFT[@]} -gt 0 ] || return 0
    todo=("${LEFT[@]}")
    sleep 0.2
  done
  LEFT=()
  for p in "${todo[@]}"; do
    read -r pid start name <<< "$p"
    ! probe "$pid" "$start" || LEFT+=("${name:-pid} $pid (state $P_STATE, parent $P_PARENT)")
  done
  [ ${#LEFT[@]} -eq 0 ]
}

# signal SIG "PID START [NAME]"...: SIG to each process given that is still running.
signal() {
  local sig=$1 p pid start name
  shift
  for p in "$@"; do
    read -r pid start name <<< "$p"
    ! probe "$pid" "$start" || [ "$P_STATE" = Z ] || kill "-$sig" "$pid" 2>/dev/null || true
  done
}

# stop_processes WHAT "PID START [NAME]"...: SIGTERM, and SIGKILL to those still there 30 s
# later; returns once all have left the process table, or dies.
stop_processes() {
  local what=$1
  shift
  [ $# -gt 0 ] || return 0
  signal TERM "$@"
  wait_gone 30 "$@" && return 0
  echo "slurm-local: $what still running 30 s after SIGTERM, SIGKILL: ${LEFT[*]}" >&2
  signal KILL "$@"
  wait_gone 10 "$@" || die "$what still in the process table: ${LEFT[*]}"
}

stop() {
  local dir=${1:?stop needs the cluster directory}
  dir=$(cd "$dir" && pwd)
  [ -e "$dir/slurm.conf" ] || die "$dir holds no cluster"
  export SLURM_CONF=$dir/slurm.conf
  # The jobs' processes are noted before the cancel and again before the daemons stop: an
  # exiting process's environment can no longer be read.
  local i jobs=()
  find_jobs "$dir"
  jobs=(${JOBS[@]+"${JOBS[@]}"})
  scancel --full --quiet --partition="$PARTITION" 2>/dev/null || true
  for i in $(seq 1 60); do
    [ -z "$(squeue -h -t running,completing -o %i 2>/dev/null)" ] && break
    sleep 1
  done
  find_jobs "$dir"
  jobs+=(${JOBS[@]+"${JOBS[@]}"})
  # The daemons one by one, the last started first, each waited for; then slurmstepd and
  # the jobs (there are any only if one outlived scancel).
  local name line pid start daemon
  for name in slurmd slurmctld munged; do
    [ -e "$dir/daemons" ] || break
    while read -r line; do
      read -r pid start daemon <<< "$line"
      [ "$daemon" != "$name" ] || stop_processes "$name" "$line"
    done < "$dir/daemons"
  done
  stop_processes "processes of $dir" ${jobs[@]+"${jobs[@]}"}
  if [ -n "$REAPER" ]; then   # and, under `run`, the last of what the cluster orphaned
    find_kids
    stop_processes "children of $$ left by the cluster" ${KIDS[@]+"${KIDS[@]}"}
  fi
  rm -rf "$dir"
  echo "slurm-local: stopped, $dir removed" >&2
}

# The shell of `run` is a child subreaper (prctl PR_SET_CHILD_SUBREAPER, kept across
# exec): what the cluster leaves without a parent (slurmd's slurmstepd, a job's own
# background processes) becomes its child instead of pid 1's, and is reaped by it.
REAPER=
if [ "${1:-}" = run ]; then
  case ${HYDEM_SLURM_REAPER:-} in
    "$$") REAPER=1 ;;
    "$$ no") echo "slurm-local: could not become a child subreaper; orphans go to pid 1" >&2 ;;
    *) HYDEM_SLURM_REAPER=$$ exec /usr/bin/python3 -c '
import ctypes, os, sys
if ctypes.CDLL(None, use_errno=True).prctl(36, 1, 0, 0, 0) != 0:  # PR_SET_CHILD_SUBREAPER
    os.environ["HYDEM_SLURM_REAPER"] += " no"
os.execv(sys.argv[1], sys.argv[1:])' "$BASH" "$0" "$@" ;;
  esac
  unset HYDEM_SLURM_REAPER
fi

# The children of this shell left after the cluster stopped (only a subreaper has any it
# did not start), "PID START" each, into KIDS. No subshell: it would be one of them.
find_kids() {
  local kids=() pid
  KIDS=()
  { read -ra kids < "/proc/$$/task/$$/children"; } 2>/dev/null || true
  for pid in ${kids[@]+"${kids[@]}"}; do
    ! start_time "$pid" || KIDS+=("$pid $P_START")
  done
  return 0
}

run() {
  [ $# -gt 0 ] || die "run needs a command"
  local rc=0
  RUN_DIR=$(mktemp -d /tmp/hydem-slurm.XXXXXX) RUN_CMD=
  trap end_run EXIT
  trap 'exit 130' INT TERM
  start "$RUN_DIR" > /dev/null   # in this shell: the daemons are its children (sets SLURM_CONF)
  export USER=${USER:-$(id -un)}  # Snakemake's SLURM executor reads $USER; a container's root shell may lack it
  # In the background, waited for: a SIGTERM to this shell then stops the cluster at once.
  "$@" <&0 &
  start_time $! && RUN_CMD="$! $P_START $1"
  wait $! || rc=$?
  RUN_CMD=
  return $rc
}

# On the way out of `run`: the command if it still runs (the shell was signalled), then
# the cluster.
end_run() {
  [ -z "$RUN_CMD" ] || stop_processes "the command" "$RUN_CMD"
  [ ! -e "$RUN_DIR/slurm.conf" ] || stop "$RUN_DIR"
  rm -rf "$RUN_DIR"
}

case "${1:-}" in
  start) shift; start "$@" ;;
  stop) shift; stop "$@" ;;
  run) shift; run "$@" ;;
  install) install_missing ;;
  *) sed -n '2,16p' "$0"; exit 2 ;;
esac
