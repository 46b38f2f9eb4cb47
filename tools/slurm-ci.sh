#!/usr/bin/env bash
# A throw-away one-node Slurm cluster on this machine (Debian 12, Slurm 22.05 + munge, run as
# root, no systemd), for testing `dssi matrix submit --slurm` against a real scheduler.
#   tools/slurm-ci.sh start    install slurmctld/slurmd/munge if missing, write slurm.conf,
#                              start the daemons, wait until the node is idle (~25 s with install)
#   tools/slurm-ci.sh stop     cancel our jobs, stop the daemons this script started (by pid file)
#   tools/slurm-ci.sh status   sinfo
# Everything lives under $DSSI_SLURM_DIR (default /tmp/dssi-slurm). tests/test_matrix_slurm.cpp
# runs when `sinfo` answers and skips otherwise. Modelled on ../shared/tools/single-node-slurm.sh.
set -euo pipefail
BASE=${DSSI_SLURM_DIR:-/tmp/dssi-slurm}
CONF=/etc/slurm/slurm.conf
NODE=$(hostname -s)
export SLURM_CONF=$CONF
say() { printf '[slurm-ci] %s\n' "$*" >&2; }

stop_pid() {  # pid file, name
  [ -s "$1" ] || return 0
  local pid; pid=$(cat "$1")
  if kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null || true
    say "stopped $2 (pid $pid)"
  fi
  rm -f "$1"
}

munge_ok() { munge -n 2>/dev/null | unmunge >/dev/null 2>&1; }

start() {
  [ "$(id -u)" -eq 0 ] || { say "needs root"; return 1; }
  mkdir -p "$BASE"
  if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v sbatch >/dev/null || ! command -v munged >/dev/null; then
    say "installing slurmctld slurmd slurm-client munge"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends -o DPkg::Lock::Timeout=600 \
      slurmctld slurmd slurm-client munge >"$BASE/apt.log" 2>&1 || { tail -20 "$BASE/apt.log" >&2; return 1; }
  fi
  if [ -s "$BASE/slurmctld.pid" ] && kill -0 "$(cat "$BASE/slurmctld.pid")" 2>/dev/null; then
    say "already running"; return 0
  fi
  rm -rf "$BASE/state" "$BASE/spool" "$BASE/log"
  mkdir -p "$BASE/state" "$BASE/spool" "$BASE/log"
  chmod 0755 "$BASE" "$BASE/log"
  if ! munge_ok; then
    [ -s /etc/munge/munge.key ] || mungekey --create --keyfile=/etc/munge/munge.key
    chown munge:munge /etc/munge /etc/munge/munge.key
    chmod 0700 /etc/munge; chmod 0400 /etc/munge/munge.key
    install -d -o munge -g munge -m 0755 /run/munge /var/lib/munge /var/log/munge
    chmod 0700 /var/log/munge
    rm -f /run/munge/munged.pid
    runuser -u munge -- /usr/sbin/munged
    for _ in $(seq 1 50); do munge_ok && break; sleep 0.2; done
    munge_ok || { say "munged does not answer"; return 1; }
    cp /run/munge/munged.pid "$BASE/munged.pid"
  fi
  local mem; mem=$(awk '/MemTotal/ {printf "%d", $2/1024*0.9}' /proc/meminfo)
  mkdir -p /etc/slurm
  cat >"$CONF" <<CONFEOF
# written by dssi tools/slurm-ci.sh
ClusterName=dssi-ci
SlurmctldHost=$NODE(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
StateSaveLocation=$BASE/state
SlurmdSpoolDir=$BASE/spool
SlurmctldPidFile=$BASE/slurmctld.pid
SlurmdPidFile=$BASE/slurmd.pid
SlurmctldLogFile=$BASE/log/slurmctld.log
SlurmdLogFile=$BASE/log/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
ReturnToService=2
MinJobAge=3600
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
MessageTimeout=30
SlurmdTimeout=300
InactiveLimit=0
KillWait=5
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$mem State=UNKNOWN
PartitionName=ci Nodes=$NODE Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
CONFEOF
  slurmctld -c
  slurmd
  local st=""
  for _ in $(seq 1 120); do
    st=$(sinfo -h -n "$NODE" -o %t 2>/dev/null || true)
    [ "$st" = idle ] && break
    sleep 0.5
  done
  [ "$st" = idle ] || { say "node state '$st', not idle"; tail -20 "$BASE/log/slurmctld.log" "$BASE/log/slurmd.log" >&2 || true; return 1; }
  say "cluster up (node $NODE idle)"
}

stop() {
  if [ -s "$BASE/slurmctld.pid" ] && kill -0 "$(cat "$BASE/slurmctld.pid")" 2>/dev/null; then
    scancel --partition=ci 2>/dev/null || true
    sleep 1
  fi
  stop_pid "$BASE/slurmd.pid" slurmd
  stop_pid "$BASE/slurmctld.pid" slurmctld
  stop_pid "$BASE/munged.pid" munged
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  status) sinfo ;;
  *) echo "usage: $0 start|stop|status" >&2; exit 2 ;;
esac
