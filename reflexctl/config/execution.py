"""``execution``: where the rollouts run (local worker processes, actors on a Ray cluster, or
one batch of worlds on MuJoCo Warp).

The local and Ray backends give the same run folder bit for bit for any worker or actor count.
The warp backend simulates in single precision (``engine.warp_backend``): its costs are close
to, not equal to, the CPU engine's. None of these keys is compared when a run resumes.
"""

from __future__ import annotations

import re
from typing import Annotated, Any, Optional

from pydantic import BeforeValidator, Field

from .errors import describe
from .fields import Integer, OptInteger, OptNumber, Range, Section, choice, reason

__all__ = ["BACKENDS", "ExecutionConfig"]

BACKENDS = ("local", "ray", "warp")
_ADDRESS = re.compile(r"(ray://)?[A-Za-z0-9_.\-\[\]:]+:[0-9]{1,5}")
_DEVICE = re.compile(r"cpu|cuda(:[0-9]{1,2})?")
_NOT_SWEPT = {"sweep": False}


def _address(value: Any) -> Optional[str]:
    if value is None:
        return None
    if not isinstance(value, str) or not (value == "auto" or _ADDRESS.fullmatch(value)):
        raise reason(f"must be null, 'auto' or host:port (ray://host:port for Ray Client), got {describe(value)}")
    return value


def _device(value: Any) -> str:
    if not isinstance(value, str) or not _DEVICE.fullmatch(value):
        raise reason(f"must be 'cpu', 'cuda' or 'cuda:N' (a Warp device), got {describe(value)}")
    return value


class ExecutionConfig(Section):
    """The execution backend: worker processes on this machine (``local``, the default),
    persistent actors on a Ray cluster (``ray``, the optional ``cluster`` extra; results the same
    as local, bit for bit) or one MuJoCo Warp batch per generation on a GPU (``warp``, the
    optional ``gpu`` extra; single precision, docs/gpu.md)."""

    backend: choice(BACKENDS) = Field(
        "local", description="local: worker processes on this machine (top-level workers of them); ray: actors on "
                             "a Ray cluster (pip install -e '.[cluster]'); warp: the whole generation as one batch "
                             "of MuJoCo Warp worlds on device (pip install -e '.[gpu]'; single precision, costs "
                             "close to but not equal to local's); reflexctl optimize --backend overrides it.",
        json_schema_extra=_NOT_SWEPT)
    address: Annotated[Optional[str], BeforeValidator(_address)] = Field(
        None, description="With backend ray: the cluster. null: a private Ray instance on this machine, started "
                          "for the run; auto: the cluster this machine joined with ray start; host:port: the head "
                          "node's GCS address (ray://host:port: Ray Client). reflexctl optimize --address overrides it.",
        json_schema_extra=_NOT_SWEPT)
    actors: Annotated[OptInteger, Range(1, 100000)] = Field(
        None, description="With backend ray: rollout actors (one CPU each); null: one per CPU of the cluster. "
                          "reflexctl optimize --workers overrides it.", json_schema_extra=_NOT_SWEPT)
    task_timeout_s: Annotated[OptNumber, Range(0.0, 604800.0, lo_open=True, unit="s")] = Field(
        None, description="With backend ray: a task (one actor's share of a generation) still running after this "
                          "long has its actor replaced and is run again; null: no limit.",
        json_schema_extra=_NOT_SWEPT)
    retries: Annotated[Integer, Range(0, 100)] = Field(
        2, description="With backend ray: how many times a failed task (its actor lost, timed out or the rollout "
                       "raised) is run again, each on another actor; after that its rows score as fallen "
                       "(cost 1e9, as a non-finite cost), and the run goes on.", json_schema_extra=_NOT_SWEPT)
    device: Annotated[str, BeforeValidator(_device)] = Field(
        "cuda:0", description="With backend warp: the Warp device the worlds run on: cuda:N (a GPU), cuda (the "
                              "default GPU) or cpu (Warp's CPU device: for checks, far slower than backend local).",
        json_schema_extra=_NOT_SWEPT)
