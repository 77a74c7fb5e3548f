"""How much memory a batched rollout needs, checked before any work starts.

Every row of a batch is one MjData, whose arena MuJoCo allocates in full (``model.narena``
bytes, ~15 MB for the horse) besides its buffer (``model.nbuffer``); a recording keeps ~the
state, excitations, forces and hoof data of every control step. All worker shards run at once,
so a generation of N candidates x K starts holds N x K rows at the same time.
"""

from __future__ import annotations

import os

import mujoco

HEADROOM = 0.8  # refuse a run that would need more than this fraction of the available memory


def available_bytes() -> int:
    """Memory available to new work: /proc/meminfo's MemAvailable, else the physical memory."""
    try:
        with open("/proc/meminfo", encoding="ascii") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def rollout_bytes(model: mujoco.MjModel, rows: int, recorded_steps: int = 0) -> int:
    """Estimated bytes of ``rows`` simulations at once, each recording ``recorded_steps`` steps."""
    per_row = int(model.narena) + int(model.nbuffer)
    per_step = 8 * (model.nq + model.nv + 4 * model.nu + 4 * 3 * 2 + 3 + 1)
    return rows * (per_row + recorded_steps * per_step)


def memory_problem(model: mujoco.MjModel, rows: int, recorded_steps: int = 0) -> str | None:
    """A sentence saying why ``rows`` simulations do not fit in memory, or None when they do."""
    need, have = rollout_bytes(model, rows, recorded_steps), available_bytes()
    if need <= HEADROOM * have:
        return None
    return (f"{rows} simulations at once need about {need / 2**30:.1f} GiB "
            f"({(int(model.narena) + int(model.nbuffer)) / 2**20:.0f} MiB each), more than {HEADROOM:.0%} of the "
            f"{have / 2**30:.1f} GiB available")
