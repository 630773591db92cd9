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

# Processes that belong to the cluster in DIR: the daemons, slurmstepd and every job
# process carry SLURM_CONF=DIR/slurm.conf in their environment.
cluster_pids() {
  local dir=$1 self=$$ sub=$BASHPID f pid
  for f in $(env -u SLURM_CONF grep -lsF "SLURM_CONF=$dir/slurm.conf" /proc/[0-9]*/environ); do
    pid=${f#/proc/}
    pid=${pid%/environ}
    [ "$pid" = "$self" ] || [ "$pid" = "$sub" ] || echo "$pid"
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
  munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
    --seed-file="$dir/munge/munged.seed"
  slurmctld
  slurmd
  local i state=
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
  echo "slurm-local: partition $PARTITION up ($(sinfo -h -p "$PARTITION" -o %C | cut -d/ -f4) cores)" >&2
  echo "export SLURM_CONF=$SLURM_CONF"
}

# The given processes still running (a zombie counts as gone).
alive() {
  local pid
  for pid in "$@"; do
    [ -r "/proc/$pid/stat" ] && [ "$(awk '{print $3}' "/proc/$pid/stat" 2>/dev/null)" != Z ] && echo "$pid"
  done
  return 0
}

stop() {
  local dir=${1:?stop needs the cluster directory}
  dir=$(cd "$dir" && pwd)
  [ -e "$dir/slurm.conf" ] || die "$dir holds no cluster"
  export SLURM_CONF=$dir/slurm.conf
  scancel --full --quiet --partition="$PARTITION" 2>/dev/null || true
  local i f ours left
  for i in $(seq 1 60); do
    [ -z "$(squeue -h -t running,completing -o %i 2>/dev/null)" ] && break
    sleep 1
  done
  # Noted before the signals: an exiting process's environment can no longer be read.
  ours=$(cluster_pids "$dir")
  for f in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    if [ -s "$f" ]; then
      ours="$ours $(cat "$f")"
      kill "$(cat "$f")" 2>/dev/null || true
    fi
  done
  for i in $(seq 1 30); do
    left=$(alive $ours $(cluster_pids "$dir"))
    [ -z "$left" ] && break
    sleep 1
  done
  if [ -n "$left" ]; then
    echo "slurm-local: killing what is left: $(echo $left)" >&2
    kill -9 $left 2>/dev/null || true
    sleep 1
    left=$(alive $left)
    [ -z "$left" ] || die "processes of $dir still running: $(echo $left)"
  fi
  rm -rf "$dir"
  echo "slurm-local: stopped, $dir removed" >&2
}

run() {
  [ $# -gt 0 ] || die "run needs a command"
  local line rc=0
  RUN_DIR=$(mktemp -d /tmp/hydem-slurm.XXXXXX)
  trap '[ ! -e "$RUN_DIR/slurm.conf" ] || stop "$RUN_DIR"; rm -rf "$RUN_DIR"' EXIT
  trap 'exit 130' INT TERM
  line=$(start "$RUN_DIR")
  eval "$line"
  export USER=${USER:-$(id -un)}  # Snakemake's SLURM executor reads $USER; a container's root shell may lack it
  "$@" || rc=$?
  return $rc
}

case "${1:-}" in
  start) shift; start "$@" ;;
  stop) shift; stop "$@" ;;
  run) shift; run "$@" ;;
  install) install_missing ;;
  *) sed -n '2,13p' "$0"; exit 2 ;;
esac
