#!/bin/bash
# examples/sweeps/slurm-array.sh on a single-node Slurm cluster started for the test (Debian's slurmctld,
# slurmd and munge, as root, on ports (from its pid) and a munge socket of its own, so that it meets no other cluster): a
# 2-task array sweeps the small sweep, the shards are merged and compared with the unsharded run.
# usage: sweep_slurm.sh GAP8SIM SOURCE_DIR WORK_DIR
set -u
sim=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"/{state,spool,log} && cd "$work" || exit 1
fail() { echo "FAIL: $*"; tail -5 log/*.log 2>/dev/null; exit 1; }
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; wait 2>/dev/null; }
trap cleanup EXIT
[ "$(id -u)" = 0 ] || fail "the test cluster's daemons need root"
chown slurm:slurm state 2>/dev/null
dd if=/dev/urandom of=munge.key bs=1024 count=1 status=none && chmod 600 munge.key
/usr/sbin/munged --force --foreground --key-file="$work/munge.key" --socket="$work/munge.sock" \
    --pid-file="$work/munged.pid" --log-file="$work/log/munged.log" --seed-file="$work/munge.seed" &
pids+=($!)
node=$(hostname -s)
# Ports of this test's own (from its pid: two suites on one machine do not meet).
port=$((20000 + ($$ % 10000) * 2))
cat >slurm.conf <<CONF
ClusterName=gap8simtest
SlurmctldHost=$node
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge.sock
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
NodeName=$node CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=10 State=UP
CONF
export SLURM_CONF=$work/slurm.conf
n=0; while [ ! -S munge.sock ] && [ $n -lt 100 ]; do sleep 0.1; n=$((n + 1)); done
/usr/sbin/slurmctld -D -i &
pids+=($!)
/usr/sbin/slurmd -D &
pids+=($!)
n=0; until sinfo -h -o %T 2>/dev/null | grep -q idle; do sleep 0.5; n=$((n + 1)); [ $n -lt 120 ] || fail "the node never became idle"; done
cat >small.yaml <<'YAML'
network: resblock
gamma: 0.125
bypass: false
axes:
  cores: [2, 8]
  opp: [energy-efficient, max-performance]
YAML
"$sim" sweep small.yaml -o whole -j 2 -q || fail "unsharded run: status $?"
GAP8SIM=$sim sbatch --wait --array=1-2 --time=5 "$src/examples/sweeps/slurm-array.sh" small.yaml out || fail "sbatch: status $?"
cat gap8sim-sweep-*.out
"$sim" sweep merge out/shard-1 out/shard-2 -o out/all || fail "merge: status $?"
cmp out/all/results.csv whole/results.csv || fail "the array's merged results differ from the unsharded run's"
cmp out/all/results.jsonl whole/results.jsonl || fail "results.jsonl differs"
echo "a 2-task Slurm array, merged: identical to the unsharded run"
