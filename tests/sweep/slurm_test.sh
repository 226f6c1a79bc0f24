#!/bin/sh
# The sweep on a real single-node Slurm cluster: munged, slurmctld and slurmd started here on loopback, on
# free ports, in a temporary directory. Two submissions of tests/sweep/small.toml (sweep/slurm/submit.sh):
#  1. 2 array tasks and the dependent aggregate step, graindrag found only through a set-up line (a stand-in
#     for a site's `module load`): every job completes, each task runs only its own shard, the sbatch options
#     reach the aggregate job too, the output is in DIR/logs, and the table is the local reference's byte for
#     byte.
#  2. 1 task killed by its time limit in the middle of a replica (state TIMEOUT), then the same command again:
#     the second submission resumes the killed replica from its checkpoint and the table is the reference's.
# Nothing runs twice (journal). The daemons are stopped however the test ends.
#
#   sh tests/sweep/slurm_test.sh GRAINDRAG REFERENCE_DIR
#
# Needs root and the Debian 12 packages slurmctld slurmd slurm-client munge (scripts/setup.sh installs them);
# fails with a message saying which is missing otherwise. Notes: /work/shared/notes/slurm-single-node.md.
# About 90 s, most of it waiting for Slurm's time limit (one minute at least, checked every 30 s).
set -eu
fail() {
  echo "slurm_test: FAIL: $*" >&2
  exit 1
}
[ $# -eq 2 ] || fail "usage: slurm_test.sh GRAINDRAG REFERENCE_DIR"
graindrag=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") reference=$(cd "$2" && pwd)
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
cluster=gdtest$$  # told apart from the clusters of other test runs on this machine (see `ours` below)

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
ours=false  # true once the controller answering on our port is shown to be ours
cleanup() {
  status=$?
  if $ours; then timeout 10 scancel --quiet --user=root 2>/dev/null || true; fi
  stop "$tmp/slurmd.pid"
  stop "$tmp/slurmctld.pid"
  stop "$tmp/munge/munged.pid"
  if [ "$status" -eq 0 ]; then
    rm -rf "$tmp"
  else
    echo "slurm_test: logs kept in $tmp" >&2
    tail -n 20 "$tmp"/*.log "$tmp"/*/logs/*.out 2>/dev/null >&2 || true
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

# A TCP port from 10000-29999 (below the kernel's ephemeral range) that nothing listens on now: the clusters of
# other test runs on this machine must not be reached. One taken between this look and the daemon's bind makes
# the daemon fail, and the cluster is started again on other ports.
free_port() {
  while :; do
    port=$((10000 + $(od -An -N2 -tu2 /dev/urandom) % 20000))
    taken=false
    for hex in $(cat /proc/net/tcp /proc/net/tcp6 2>/dev/null | awk '$4 == "0A" { n = split($2, a, ":"); print a[n] }'); do
      [ "$(printf '%d' "0x$hex")" != "$port" ] || taken=true
    done
    $taken || { echo "$port"; return; }
  done
}

mem=$(awk '/MemTotal/ { print int($2 / 1024) - 1024 }' /proc/meminfo)
start_cluster() {
  ctld_port=$(free_port) slurmd_port=$(free_port)
  [ "$ctld_port" != "$slurmd_port" ] || return 1
  cat >"$SLURM_CONF" <<CONF
ClusterName=$cluster
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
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
KillWait=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
  rm -rf "$tmp/state" "$tmp/spool"
  mkdir -p "$tmp/state" "$tmp/spool"
  setsid slurmctld -D -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
  if ! wait_for 30 sh -c 'scontrol ping | grep -q UP' ||
    [ "$(scontrol show config | awk '$1 == "ClusterName" { print $3 }')" != "$cluster" ]; then
    stop "$tmp/slurmctld.pid"
    return 1
  fi
  ours=true
  setsid slurmd -D -N "$node" -f "$SLURM_CONF" >"$tmp/slurmd.out" 2>&1 &
  wait_for 30 sh -c 'sinfo -h -o %T | grep -q idle' && return 0
  ours=false
  stop "$tmp/slurmd.pid"
  stop "$tmp/slurmctld.pid"
  return 1
}
attempt=1
until start_cluster; do
  [ "$attempt" -lt 4 ] || fail "the cluster did not come up in $attempt attempts (see $tmp/*.log)"
  attempt=$((attempt + 1))
done

state_of() {  # "JobState=... ExitCode=..." of job $1
  scontrol -o show job "$1" | grep -o 'JobState=[A-Z_]*\|ExitCode=[0-9:]*' | tr '\n' ' '
}
field_of() {  # the value of field $2 (e.g. Comment) in `scontrol show job $1`
  scontrol -o show job "$1" | tr ' ' '\n' | sed -n "s/^$2=//p"
}
# Submits with sweep/slurm/submit.sh "$@" (GRAINDRAG and GRAINDRAG_SETUP from the caller) and waits for both
# jobs to leave the queue; sets $array and $aggregate.
submit() {
  ids=$(sh "$root/sweep/slurm/submit.sh" "$root/tests/sweep/small.toml" "$@") || fail "submit.sh $* failed"
  array=$(echo "$ids" | awk '/^array/ { print $2 }')
  aggregate=$(echo "$ids" | awk '/^aggregate/ { print $2 }')
  [ -n "$array" ] && [ -n "$aggregate" ] || fail "submit.sh printed no job ids: $ids"
  wait_for 240 sh -c "[ -z \"\$(squeue -h -j $array,$aggregate)\" ]" || fail "jobs still queued or running after 240 s"
}
no_repeats() {  # nothing settled or completed twice in sweep directory $1
  for event in completed settled; do
    repeated=$(cat "$1"/journal/*.log | awk -F'\t' -v e=$event '$2 == e { print $3 }' | sort | uniq -d)
    [ -z "$repeated" ] || fail "$event twice: $repeated"
  done
}

cd "$tmp"
# 1. graindrag only through the set-up line: a `module` function that puts it on PATH, as a site's would.
mkdir "$tmp/module-bin"
ln -s "$graindrag" "$tmp/module-bin/graindrag"
echo "module() { [ \"\$1 \$2\" = 'load graindrag' ] && PATH=$tmp/module-bin:\$PATH && export PATH; }" >"$tmp/modules.sh"
PATH=$(dirname "$(command -v sbatch)"):/usr/bin:/bin:/usr/sbin:/sbin
! command -v graindrag >/dev/null || fail "graindrag is on PATH without the set-up line: $(command -v graindrag)"
dir="$tmp/run"
comment="graindrag-slurm-test-$$"
GRAINDRAG_SETUP=". $tmp/modules.sh && module load graindrag" submit "$dir" 2 --cpus-per-task=1 --time=10 \
  --comment="$comment"
for job in "${array}_0" "${array}_1" "$aggregate"; do
  [ "$(state_of "$job")" = "JobState=COMPLETED ExitCode=0:0 " ] || fail "job $job: $(state_of "$job")"
  [ "$(field_of "$job" Comment)" = "$comment" ] || fail "job $job: Comment=$(field_of "$job" Comment), not $comment"
  [ "$(field_of "$job" TimeLimit)" = "00:10:00" ] || fail "job $job: TimeLimit=$(field_of "$job" TimeLimit)"
done
for log in "graindrag-sweep-${array}_0" "graindrag-sweep-${array}_1" "graindrag-aggregate-$aggregate"; do
  [ -s "$dir/logs/$log.out" ] || fail "no output $dir/logs/$log.out"
  [ "$(field_of "${log##*-}" StdOut)" = "$dir/logs/$log.out" ] || fail "job ${log##*-}: StdOut=$(field_of "${log##*-}" StdOut)"
done
for out in "$tmp"/graindrag-*.out; do
  [ ! -e "$out" ] || fail "job output in the submission directory: $out"
done
grep -q "shard 0/2 finished" "$dir/logs/graindrag-sweep-${array}_0.out" || fail "array task 0 did not run shard 0/2"
grep -q "shard 1/2 finished" "$dir/logs/graindrag-sweep-${array}_1.out" || fail "array task 1 did not run shard 1/2"
grep -q "4 done" "$dir/logs/graindrag-aggregate-$aggregate.out" || fail "the aggregate step's status: not 4 done"
cmp "$dir/results.csv" "$reference/results.csv" || fail "the table differs from the local sweep's"
no_repeats "$dir"

# 2. A task killed by its time limit (1 minute) in the middle of a replica. So that no minute of CPU is spent
# on it, its graindrag is frozen (SIGSTOP) once a replica has written a checkpoint: a stand-in for a shard
# whose work outlasts its --time. Then the same submission again, with time enough. What is on disk is judged
# while graindrag is stopped: a replica that ended between the look and the stop (its result written, its
# checkpoint about to go or gone) is not in the middle of anything, so graindrag goes on to the next one.
cat >"$tmp/frozen-graindrag" <<WRAPPER
#!/bin/sh
[ -n "\${SLURM_JOB_ID:-}" ] && [ "\$1" = sweep ] || exec "$graindrag" "\$@"
"$graindrag" "\$@" &
pid=\$!
while kill -0 \$pid 2>/dev/null; do  # (no process started per look: the windows last ~0.1 s)
  for checkpoint in "$tmp/killed/checkpoints/"r*.h5; do
    [ -f "\$checkpoint" ] && kill -STOP \$pid 2>/dev/null || continue
    [ -f "\$checkpoint" ] && [ ! -e "$tmp/killed/results/\${checkpoint##*/}" ] && { wait \$pid; exit; }
    kill -CONT \$pid
  done
  sleep 0.01
done
wait \$pid
WRAPPER
chmod +x "$tmp/frozen-graindrag"
dir="$tmp/killed"
GRAINDRAG="$tmp/frozen-graindrag" submit "$dir" 1 --cpus-per-task=1 --time=1
case $(state_of "${array}_0") in
  JobState=TIMEOUT*) ;;
  *) fail "job ${array}_0 was not ended by its time limit: $(state_of "${array}_0")" ;;
esac
[ "$(state_of "$aggregate")" = "JobState=COMPLETED ExitCode=0:0 " ] || fail "job $aggregate: $(state_of "$aggregate")"
killed_in=$(ls "$dir/checkpoints")
case $killed_in in r*.h5) ;; *) fail "the killed task left no replica checkpoint: '$killed_in'" ;; esac
killed=${killed_in%.h5}
[ ! -f "$dir/results/$killed.h5" ] || fail "$killed has a result: the task was not killed in the middle of it"
grep -q " 0 running, 1 checkpointed" "$dir/logs/graindrag-aggregate-$aggregate.out" ||
  fail "the first aggregate step's status does not show the killed replica checkpointed"
GRAINDRAG="$graindrag" submit "$dir" 1 --cpus-per-task=1 --time=10
for job in "${array}_0" "$aggregate"; do
  [ "$(state_of "$job")" = "JobState=COMPLETED ExitCode=0:0 " ] || fail "job $job: $(state_of "$job")"
done
grep -q "$killed .*resumed)" "$dir/logs/graindrag-sweep-${array}_0.out" ||
  fail "the second submission did not resume $killed from its checkpoint"
cmp "$dir/results.csv" "$reference/results.csv" || fail "the table after the time limit differs from the local sweep's"
no_repeats "$dir"
echo "slurm_test: on $node, 2 array tasks and the aggregate step, then a task killed by its time limit and" \
  "resumed by the next submission, gave the local sweep's table byte for byte"
