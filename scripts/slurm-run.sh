#!/usr/bin/env bash
# A Seiche run on a Slurm cluster (docs/user-guide.md, "Runs on several ranks"):
#   sbatch scripts/slurm-run.sh CASE [OUTPUT_DIR] [more `seiche run` options, e.g. --restart]
# from the repository's root on a shared file system, after `cmake --preset release && cmake
# --build --preset release` there (OpenMPI, Zoltan and hypre found: `seiche --version` says MPI).
# Edit the #SBATCH lines for the cluster: ranks per node (one per socket or NUMA domain is a good
# start) and threads per rank (the cores of that socket).
#
# Five minutes before the time limit Slurm sends SIGTERM; the script passes it to mpirun as SIGINT,
# which every rank takes as Ctrl-C: the run finishes its step, writes a checkpoint and exits (mpirun
# then exits non-zero). Continue it with the same command and --restart, on any number of ranks and nodes:
#   sbatch scripts/slurm-run.sh CASE OUTPUT_DIR --restart
# Outside Slurm (a test of the script) it runs with SEICHE_RANKS ranks of SEICHE_THREADS threads.
#SBATCH --job-name=seiche
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=2
#SBATCH --cpus-per-task=16
#SBATCH --time=24:00:00
#SBATCH --signal=B:TERM@300
#SBATCH --output=seiche-%j.log
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: sbatch scripts/slurm-run.sh CASE [OUTPUT_DIR] [seiche run options]" >&2
  exit 2
fi
case_file=$1
shift
out=results/$(basename "$case_file" .toml)
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then
  out=$1
  shift
fi
ranks=${SLURM_NTASKS:-${SEICHE_RANKS:-2}}
threads=${SLURM_CPUS_PER_TASK:-${SEICHE_THREADS:-1}}
bin=${SEICHE_BIN:-build/release/bin/seiche}
export OMP_NUM_THREADS=$threads OMP_PROC_BIND=close OMP_PLACES=cores
# OpenMPI's mpirun reads the allocation from Slurm: one rank per task, each bound to its cores.
place=(--map-by "slot:pe=$threads" --bind-to core)
[ -n "${SLURM_JOB_ID:-}" ] || place=(--oversubscribe --bind-to none)  # a workstation: ranks may outnumber cores
mpirun "${place[@]}" -n "$ranks" "$bin" run "$case_file" -o "$out" --threads "$threads" "$@" &
pid=$!
trap 'kill -INT "$pid" 2>/dev/null || true' TERM INT
status=0
wait "$pid" || status=$?
if kill -0 "$pid" 2>/dev/null; then  # the trap interrupted the first wait: wait for the checkpoint
  status=0
  wait "$pid" || status=$?
fi
if [ "$status" -ne 0 ] && [ -f "$out/checkpoint.bin" ]; then
  echo "seiche stopped (mpirun's status $status); its last checkpoint is in $out: continue with"
  echo "  sbatch scripts/slurm-run.sh $case_file $out --restart"
fi
exit "$status"
