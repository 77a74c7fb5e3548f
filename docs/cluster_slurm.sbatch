#!/bin/bash
# A reflexctl campaign on a Ray cluster made of a SLURM allocation (see docs/cluster.md).
#
#   sbatch docs/cluster_slurm.sbatch experiments/walk_faster.yaml [more reflexctl optimize options]
#
# One Ray node per SLURM node: the first is the head, and the driver (reflexctl optimize, which
# runs CMA-ES and writes the run folders) runs beside it in this batch step. Every node needs the
# same environment: reflexctl installed with its cluster extra (pip install -e '.[cluster]') in
# VENV, on a file system that every node sees. Resubmitting the same command continues the
# campaign from its checkpoints.
#SBATCH --job-name=reflexctl-ray
#SBATCH --nodes=4
#SBATCH --exclusive
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=24:00:00
#SBATCH --output=reflexctl-ray-%j.log

set -euo pipefail
campaign=${1:?usage: sbatch docs/cluster_slurm.sbatch CAMPAIGN.yaml [reflexctl optimize options]}
shift
# shellcheck disable=SC1091
source "${VENV:-$HOME/reflexctl-venv}/bin/activate"

mapfile -t nodes < <(scontrol show hostnames "$SLURM_JOB_NODELIST")
head=${nodes[0]}
head_ip=$(srun --nodes=1 --ntasks=1 -w "$head" hostname --ip-address | awk '{print $1}')
port=${RAY_PORT:-6379}
address="$head_ip:$port"
cpus=${SLURM_CPUS_PER_TASK:-1}

echo "ray head on $head ($address), ${#nodes[@]} nodes of $cpus CPUs"
srun --nodes=1 --ntasks=1 -w "$head" \
    ray start --head --node-ip-address="$head_ip" --port="$port" --num-cpus="$cpus" --include-dashboard=false --block &
sleep 20  # let the head come up before the workers join
for node in "${nodes[@]:1}"; do
    srun --nodes=1 --ntasks=1 -w "$node" \
        ray start --address="$address" --num-cpus="$cpus" --block &
done
sleep 20

# one actor per cluster CPU unless the campaign's execution.actors (or --workers) says otherwise
status=0
reflexctl optimize "$campaign" --backend ray --address "$address" "$@" || status=$?
ray stop --force >/dev/null 2>&1 || true  # the job's end stops the other nodes' ray start steps
exit $status
