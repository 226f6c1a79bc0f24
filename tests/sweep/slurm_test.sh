#!/bin/sh
# The sweep on a real single-node Slurm cluster: munged, slurmctld and slurmd started here on loopback, in a
# temporary directory, run tests/sweep/small.toml as a job array of 2 shards plus the dependent aggregate
# step (sweep/slurm/submit.sh); the table must be the local reference sweep's byte for byte, and each shard
# must have run only its own slice. The daemons are stopped however the test ends.
#
#   sh tests/sweep/slurm_test.sh GRAINDRAG REFERENCE_DIR
#
# Needs root and the Debian 12 packages slurmctld slurmd slurm-client munge (scripts/setup.sh installs them);
# fails with a message saying which is missing otherwise. Notes: /work/shared/notes/slurm-single-node.md.
set -eu
fail() {
  echo "slurm_test: FAIL: $*" >&2
  exit 1
}
[ $# -eq 2 ] || fail "usage: slurm_test.sh GRAINDRAG REFERENCE_DIR"
graindrag=$1 reference=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
[ "$(id -u)" = 0 ] || fail "must run as root: it starts munged, slurmctld and slurmd"
for tool in munged munge unmunge slurmctld slurmd sbatch squeue scontrol sinfo scancel; do
  command -v "$tool" >/dev/null ||
    fail "$tool not found: install the Debian packages slurmctld slurmd slurm-client munge (sh scripts/setup.sh)"
done
[ -f /etc/munge/munge.key ] || fail "/etc/munge/munge.key is missing (the munge package makes it)"
[ -f "$reference/results.csv" ] || fail "no reference table $reference/results.csv (ctest fixture sweep_reference)"

tmp=$(mktemp -d /tmp/graindrag-slurm.XXXXXX)
chmod 755 "$tmp"
export SLURM_CONF="$tmp/slurm.conf"
node=$(uname -n | cut -d. -f1)  # not `hostname`: a minimal system may lack it

# Waits up to $1 seconds for the command "$2..." to succeed.
wait_for() {
  limit=$1
  shift
  t=0
  until "$@" >/dev/null 2>&1; do
    t=$((t + 1))
    [ "$t" -le "$((limit * 5))" ] || return 1
    sleep 0.2
  done
}
stop() {  # the pid in file $1, if it is running
  [ -f "$1" ] || return 0
  pid=$(cat "$1")
  kill "$pid" 2>/dev/null || return 0
  wait_for 10 sh -c "! kill -0 $pid" || kill -9 "$pid" 2>/dev/null || true
}
cleanup() {
  status=$?
  [ ! -f "$tmp/slurmctld.pid" ] || timeout 10 scancel --quiet --user=root 2>/dev/null || true
  stop "$tmp/slurmd.pid"
  stop "$tmp/slurmctld.pid"
  stop "$tmp/munge/munged.pid"
  if [ "$status" -eq 0 ]; then
    rm -rf "$tmp"
  else
    echo "slurm_test: logs kept in $tmp" >&2
    tail -n 20 "$tmp"/*.log "$tmp"/*.out 2>/dev/null >&2 || true
  fi
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# munge on a private socket, so that a munged already running on the machine is left alone.
mkdir -p "$tmp/munge"
chown munge:munge "$tmp/munge"
chmod 755 "$tmp/munge"  # munged wants its socket's directory searchable by all
socket="$tmp/munge/munge.socket"
runuser -u munge -- munged --socket="$socket" --pid-file="$tmp/munge/munged.pid" \
  --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/munged.seed" || fail "munged did not start"
munge -S "$socket" -n | unmunge -S "$socket" >/dev/null || fail "munge credentials do not round-trip"

mem=$(awk '/MemTotal/ { print int($2 / 1024) - 1024 }' /proc/meminfo)
cat >"$SLURM_CONF" <<CONF
ClusterName=graindrag-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=26817
SlurmdPort=26818
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
mkdir -p "$tmp/state" "$tmp/spool"
setsid slurmctld -D -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
wait_for 30 sh -c 'scontrol ping | grep -q UP' || fail "slurmctld did not come up"
setsid slurmd -D -N "$node" -f "$SLURM_CONF" >"$tmp/slurmd.out" 2>&1 &
wait_for 30 sh -c 'sinfo -h -o %T | grep -q idle' || fail "slurmd did not come up idle"

# The sweep: 2 array tasks of one CPU each, and the aggregate after them.
cd "$tmp"
dir="$tmp/run"
ids=$(GRAINDRAG="$graindrag" sh "$root/sweep/slurm/submit.sh" "$root/tests/sweep/small.toml" "$dir" 2 \
  --cpus-per-task=1) || fail "submit.sh failed"
array=$(echo "$ids" | awk '/^array/ { print $2 }')
aggregate=$(echo "$ids" | awk '/^aggregate/ { print $2 }')
[ -n "$array" ] && [ -n "$aggregate" ] || fail "submit.sh printed no job ids: $ids"
wait_for 240 sh -c "[ -z \"\$(squeue -h -j $array,$aggregate)\" ]" || fail "jobs still queued or running after 240 s"

for job in "${array}_0" "${array}_1" "$aggregate"; do
  state=$(scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]*\|ExitCode=[0-9:]*' | tr '\n' ' ')
  [ "$state" = "JobState=COMPLETED ExitCode=0:0 " ] || fail "job $job: $state"
done
grep -q "shard 0/2 finished" "graindrag-sweep-${array}_0.out" || fail "array task 0 did not run shard 0/2"
grep -q "shard 1/2 finished" "graindrag-sweep-${array}_1.out" || fail "array task 1 did not run shard 1/2"
cmp "$dir/results.csv" "$reference/results.csv" || fail "the table differs from the local sweep's"
for event in completed settled; do
  repeated=$(cat "$dir"/journal/*.log | awk -F'\t' -v e=$event '$2 == e { print $3 }' | sort | uniq -d)
  [ -z "$repeated" ] || fail "$event twice: $repeated"
done
echo "slurm_test: 2 array tasks and the aggregate step on $node gave the local sweep's table byte for byte"
