"""Reverse search in parallel: worker processes on one machine, or a Dask cluster.

The reverse-search tree (:mod:`hyperfan.secondary.reverse_search`) splits into independent
subtrees.  A *task* is a list of subtree roots (triangulations, shipped as hyperfan surface
data, :func:`hyperfan.surface.formats.to_data`) and a budget: a worker walks the subtrees
depth first, expands at most ``budget`` cones and sends back their records and the roots of
what it did not reach; the master turns those into new tasks.  Workers share nothing, so the
same loop runs on

* ``jobs=1``: in this process;
* ``jobs=N``: ``N`` worker processes (:class:`concurrent.futures.ProcessPoolExecutor`);
* ``dask="local"``: an embedded ``dask.distributed.LocalCluster`` with ``jobs`` single-threaded
  worker processes, or ``dask="tcp://host:8786"``: the scheduler of a real cluster whose
  workers have hyperfan installed (``pip install hyperfan[scale]``).

Load balance: budgets start small (so that the first tasks spread the tree over the workers
quickly) and grow with the number of cones done; left-over roots are split into several
tasks while fewer than two tasks per worker are queued or running.

Checkpoints (:mod:`hyperfan.secondary.checkpoint`): with ``checkpoint=PATH`` every finished
task's cones are appended to the stream ``PATH.cones.jsonl`` at once, and every ``interval``
seconds the state (stream length and the roots still to walk, running tasks included) is
written atomically; ``resume=True`` continues from it.  The fan of a resumed run is exactly
the fan of an uninterrupted one: the tree does not depend on timing, only the order of the
lines in the stream does.

>>> from hyperfan.surface.library import tetrahedron
>>> run = run_reverse_search(tetrahedron(), jobs=1)
>>> len(run.fan.maximal_cones), run.fan.f_vector
(47, (42, 132, 138, 47))
"""

from __future__ import annotations

import hashlib
import os
import resource
import signal
import time
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from ..errors import FormatError, InputError
from ..surface.formats import from_data, to_data
from ..surface.triangulation import DecoratedTriangulation
from .checkpoint import State, check_stream, lock_stream, read_state, stream_location, stream_path_of, surface_hash, write_state
from ..io.stream import dump_line, fan_from_stream, header
from .assembly import assemble_fan
from .records import ConeRecord
from .reverse_search import explore_task, root_of
from .traversal import SurfaceFan
from ..progress import ProgressCallback

__all__ = ["RunResult", "run_reverse_search", "peak_memory_mib", "available_cores", "worker_pool", "worker_start", "dask_security"]


def available_cores() -> int:
    """The cores this process may run on (its CPU affinity where the system tells, else
    :func:`os.cpu_count`): the bound of the CLI's ``--jobs``."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def dask_security(ca_file: str | None, cert: str | None, key: str | None) -> Any:
    """``distributed``'s TLS settings for a client of a ``tls://`` scheduler: the files of the
    cluster's CA and of this client's certificate and key (PEM), encryption required.  A
    missing or unreadable file is an :class:`InputError` naming it."""
    try:
        from distributed.security import Security
    except ImportError:
        raise InputError("--dask needs dask.distributed: pip install 'hyperfan[scale]'") from None
    files = (("--tls-ca-file", ca_file), ("--tls-cert", cert), ("--tls-key", key))
    for option, path in files:
        if path is None:
            raise InputError(f"TLS with a cluster's certificates needs {option} too (--tls-ca-file, --tls-cert, --tls-key)")
    for option, path in files:
        if not os.path.isfile(path) or not os.access(path, os.R_OK):  # type: ignore[arg-type]
            raise FormatError(f"cannot read {path} ({option}): no such readable file")
    return Security(tls_ca_file=ca_file, tls_client_cert=cert, tls_client_key=key, require_encryption=True)


def worker_pool(jobs: int) -> Any:
    """The pool of ``jobs`` worker processes of every parallel run (reverse search, census):
    forked where there is fork (no re-import of the caller's main module, so a script
    without a main guard works, and the master has no threads at this point), each started
    by :func:`worker_start`."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    methods = multiprocessing.get_all_start_methods()
    context = multiprocessing.get_context("fork" if "fork" in methods else "spawn")
    return ProcessPoolExecutor(max_workers=jobs, mp_context=context, initializer=worker_start, initargs=(os.getpid(),))


def worker_start(master: int) -> None:
    """The initializer of every worker process: Ctrl-C is the master's to handle (a worker
    ignores SIGINT, so no worker prints a traceback), and a worker dies with its master.

    On Linux the kernel sends the worker SIGKILL when the master ends, however it ends
    (``prctl(PR_SET_PDEATHSIG)``; SIGKILL of the master included); the check of
    :func:`os.getppid` afterwards covers a master that died before the call.  Elsewhere
    (macOS, the BSDs) there is no such call: a worker whose master was SIGKILLed finds out
    only when it next talks to it, that is when its task is done.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if hasattr(os, "sched_getaffinity"):  # Linux
        try:
            import ctypes

            libc = ctypes.CDLL(None, use_errno=True)
            PR_SET_PDEATHSIG = 1
            libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):  # pragma: no cover - a libc without prctl
            pass
    if os.getppid() != master:
        os._exit(1)


def peak_memory_mib() -> dict[str, float]:
    """Peak resident memory (MiB) of this process and of the largest finished child process."""
    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    children = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    return {"main": round(own, 1), "largest child": round(children, 1)}


@dataclass
class RunResult:
    """What :func:`run_reverse_search` did: the fan (when assembled), where the stream is,
    how many tasks ran and how long it took (``seconds`` includes earlier, resumed parts)."""

    surface: DecoratedTriangulation
    root_point: tuple[int, ...]
    cones: int
    seconds: float
    tasks: int
    workers: int
    kind: str = "serial"
    fan: Optional[SurfaceFan] = None
    stream: Optional[Path] = None
    records: list[ConeRecord] = field(default_factory=list)
    resumed: bool = False


class _DoneFuture:
    def __init__(self, value: Any):
        self.value = value

    def result(self) -> Any:
        return self.value


class _Executor:
    """submit / wait for the first finished / close, over the three kinds of workers."""

    def __init__(self, jobs: int, dask: str | None, security: Any = None):
        self.kind = "serial"
        self.slots = 1
        self._pool: Any = None
        self._client: Any = None
        self._cluster: Any = None
        if dask is not None:
            try:
                from dask.distributed import Client, LocalCluster
            except ImportError:
                raise InputError("--dask needs dask.distributed: pip install 'hyperfan[scale]'") from None
            import logging

            self.kind = "dask"
            if dask in ("", "local"):
                self._cluster = LocalCluster(
                    n_workers=max(1, jobs),
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=None,
                    silence_logs=logging.ERROR,
                    **({"security": security, "protocol": "tls://"} if security is not None else {}),
                )
                self._client = Client(self._cluster, **({"security": security} if security is not None else {}))
            else:
                self._client = Client(dask, **({"security": security} if security is not None else {}))
            self.slots = max(1, sum(self._client.nthreads().values()))
        elif jobs > 1:
            self.kind = "processes"
            self.slots = jobs
            self._pool = worker_pool(jobs)

    def submit(self, payload: Any) -> Any:
        if self.kind == "dask":
            return self._client.submit(explore_task, payload, pure=False)
        if self.kind == "processes":
            return self._pool.submit(explore_task, payload)
        return _DoneFuture(explore_task(payload))

    def wait_first(self, futures: list[Any]) -> list[Any]:
        if self.kind == "dask":
            from dask.distributed import wait

            return list(wait(futures, return_when="FIRST_COMPLETED").done)
        if self.kind == "processes":
            from concurrent.futures import FIRST_COMPLETED, wait

            return list(wait(futures, timeout=0.5, return_when=FIRST_COMPLETED).done)
        return list(futures)

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(cancel_futures=True)
        if self._client is not None:
            self._client.close()
        if self._cluster is not None:
            self._cluster.close()


def _split(roots: list[Any], parts: int) -> list[list[Any]]:
    parts = max(1, min(parts, len(roots)))
    return [roots[i::parts] for i in range(parts)]


def run_reverse_search(
    surface: DecoratedTriangulation | None = None,
    *,
    jobs: int = 1,
    dask: str | None = None,
    checkpoint: str | Path | None = None,
    stream: str | Path | None = None,
    resume: bool = False,
    interval: float = 60.0,
    budget: int | None = None,
    assemble: bool = True,
    inspect: bool = False,
    progress: ProgressCallback | None = None,
    force: bool = False,
    dask_security: Any = None,
) -> RunResult:
    """The secondary fan by reverse search, serially, on ``jobs`` processes or on Dask.

    ``checkpoint``: keep a checkpoint there (and the cone stream beside it, or at ``stream``,
    see :mod:`hyperfan.secondary.checkpoint`), written every ``interval`` seconds; ``resume``:
    continue the run of that checkpoint (``surface`` may then be omitted; if given it must be
    the checkpoint's).  ``budget``: cones per task (default adaptive).  ``assemble=False``
    leaves the fan in the stream (``checkpoint`` needed) instead of building a
    :class:`SurfaceFan` in memory.  ``inspect``: census data on intermediate triangulations.
    ``force``: a fresh run may replace an existing checkpoint (else that is an :class:`InputError`).
    ``dask_security``: a ``distributed.security.Security`` for the client of a Dask scheduler
    (:func:`dask_security`; an embedded cluster given one talks TLS, ``tls://``).

    Checkpoints are checked as untrusted input (:mod:`hyperfan.secondary.checkpoint`).  A
    Ctrl-C (:class:`KeyboardInterrupt`) during a checkpointed run saves the state (the tasks
    running count as pending) and then ends the run with a :class:`KeyboardInterrupt` whose
    message says so; the workers ignore SIGINT.

    Long because it is the one loop that owns the run's state (the pending subtrees, the
    stream's length and the checkpoint's timing) for all three executors; the state is
    consistent only between its steps, which is why they are not spread over functions.
    """
    if jobs < 1:
        raise InputError(f"jobs must be at least 1, got {jobs}")
    if resume and checkpoint is None:
        raise InputError("resuming needs the checkpoint file (--checkpoint PATH)")
    if not assemble and checkpoint is None:
        raise InputError("a fan left in a stream needs a checkpoint path (the stream lives beside it)")
    if stream is not None and checkpoint is None:
        raise InputError("streaming cones while the traversal runs needs a checkpoint path")
    started = time.perf_counter()
    stream_handle = None
    digest: Any = None
    state: State | None = None
    records: list[ConeRecord] = []
    if resume:
        state = read_state(checkpoint)  # type: ignore[arg-type]
        stored = from_data(state.surface, state.arithmetic)
        if surface is not None and surface_hash(to_data(surface)) != state.surface_sha256:
            raise InputError(
                f"the checkpoint {checkpoint} is of another surface ({_describe(stored)}, sha256 "
                f"{state.surface_sha256[:12]}) than the one given ({_describe(surface)}, sha256 {surface_hash(to_data(surface))[:12]})"
            )
        surface = stored
        q = tuple(state.root_point)
        if len(q) != surface.num_punctures:
            raise InputError(f"{checkpoint}: \"root_point\" has {len(q)} coordinates, the surface {surface.num_punctures} punctures")
        stream_path, _ = stream_location(checkpoint, state.stream)  # type: ignore[arg-type]
        if stream is not None and Path(stream).resolve() != stream_path.resolve():
            raise InputError(f"the checkpoint {checkpoint} streams its cones to {stream_path}, not to {stream}")
        try:
            stream_handle = os.fdopen(os.open(stream_path, os.O_RDWR), "r+b")
        except FileNotFoundError:
            raise InputError(f"the cone stream {stream_path} of checkpoint {checkpoint} is missing") from None
        except OSError as error:
            raise InputError(f"cannot open the cone stream {stream_path} of checkpoint {checkpoint}: {error.strerror}") from None
        lock_stream(stream_handle, checkpoint)  # type: ignore[arg-type]
        try:
            digest = check_stream(stream_handle, state, checkpoint)  # type: ignore[arg-type]
        except BaseException:
            stream_handle.close()
            raise
        stream_handle.truncate(state.stream_bytes)  # lines past the state are redone
        stream_handle.seek(state.stream_bytes)
        pending: deque[list[Any]] = deque(state.pending)
        done = state.cones
    else:
        if surface is None:
            raise InputError("no surface given")
        root, q = root_of(surface)
        pending = deque([[to_data(root.triangulation)]])
        done = 0
        if checkpoint is not None:
            stream_path, relative = stream_location(checkpoint, Path(stream) if stream is not None else stream_path_of(checkpoint))
            if Path(checkpoint).exists() and not force:
                raise InputError(f"the checkpoint {checkpoint} exists: resume it (--resume) or replace it (--force)")
            try:
                stream_handle = os.fdopen(os.open(stream_path, os.O_RDWR | os.O_CREAT, 0o666), "r+b")
            except OSError as error:
                raise InputError(f"cannot write the cone stream {stream_path}: {error.strerror}") from None
            lock_stream(stream_handle, checkpoint)
            stream_handle.truncate(0)
            digest = hashlib.sha256()
            _append(stream_handle, digest, dump_line(header(surface, q)).encode())
            data = to_data(surface)
            state = State(data, list(q), relative, stream_handle.tell(), 0, [list(t) for t in pending])
            state.arithmetic = surface.backend.name
            state.surface_sha256 = surface_hash(data)
            _save(checkpoint, state, stream_handle, digest, pending, {}, done, 0.0)
    previous = state.elapsed if state is not None else 0.0
    executor = _Executor(jobs, dask, dask_security) if (pending or not resume) else _Executor(1, None)
    inflight: dict[Any, list[Any]] = {}
    tasks = 0
    last_save = time.monotonic()
    interrupted: list[bool] = []
    catching = state is not None and _main_thread()  # Ctrl-C: finish the step, save, then stop
    previous_handler = signal.signal(signal.SIGINT, lambda *_: interrupted.append(True)) if catching else None
    try:
        while pending or inflight:
            if interrupted:
                _save(checkpoint, state, stream_handle, digest, pending, inflight, done, previous + time.perf_counter() - started)
                raise KeyboardInterrupt(f"the state is saved in {checkpoint}: continue with --resume")
            while pending and len(inflight) < executor.slots:
                roots = pending.popleft()
                size = budget or _adaptive_budget(done, executor.slots, checkpoint is not None)
                if executor.kind == "serial" and budget is None and checkpoint is None:
                    size = None  # one task walks the whole tree
                future = executor.submit((roots, q, size, inspect, surface.backend.name))
                inflight[future] = roots
                tasks += 1
            for future in executor.wait_first(list(inflight)):
                del inflight[future]
                found, left = future.result()
                done += len(found)
                if stream_handle is not None:
                    _append(stream_handle, digest, "".join(dump_line(r) for r in found).encode())
                if assemble:
                    records.extend(ConeRecord.from_json(r) for r in found)
                if left:
                    queued = len(pending) + len(inflight)
                    want = 2 * executor.slots - queued
                    pending.extend(_split(left, want) if want > 1 else [left])
                if progress is not None:
                    progress(done, done + sum(len(t) for t in pending) + sum(len(t) for t in inflight.values()))
            if state is not None and (time.monotonic() - last_save >= interval or not (pending or inflight)):
                _save(checkpoint, state, stream_handle, digest, pending, inflight, done, previous + time.perf_counter() - started)
                last_save = time.monotonic()
    except BaseException:
        if stream_handle is not None:
            stream_handle.close()
        raise
    finally:
        if catching:
            signal.signal(signal.SIGINT, previous_handler if previous_handler is not None else signal.default_int_handler)
        executor.close()
    seconds = previous + time.perf_counter() - started
    stream = None
    if stream_handle is not None and state is not None:
        if not state.complete:
            _append(stream_handle, digest, dump_line({"end": True, "maximal_cones": done}).encode())
            state.complete = True
            _save(checkpoint, state, stream_handle, digest, deque(), {}, done, seconds)
        stream_handle.close()
        stream = stream_location(checkpoint, state.stream)[0]  # type: ignore[arg-type]
    result = RunResult(surface, q, done, seconds, tasks, executor.slots, executor.kind, stream=stream, resumed=resume)
    if assemble:
        if resume and stream is not None:
            result.fan = fan_from_stream(stream, seconds, surface.backend)  # cones of earlier parts live in the stream only
        else:
            result.fan = assemble_fan(surface, records, seconds)
            result.records = records
    return result


def _adaptive_budget(done: int, slots: int, checkpointing: bool) -> int:
    if slots == 1:
        return 64 if checkpointing else 4096
    return max(8, min(512, done // (4 * slots)))


def _describe(surface: DecoratedTriangulation) -> str:
    return f"{surface.num_punctures} punctures, genus {surface.genus}, {surface.num_edges} edges"


def _main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


def _append(handle, digest, data: bytes) -> None:
    """Append to the stream, keeping the running hash of what it holds."""
    handle.write(data)
    digest.update(data)


def _save(checkpoint, state: State, handle, digest, pending, inflight, done: int, elapsed: float) -> None:
    handle.flush()
    os.fsync(handle.fileno())
    state.stream_bytes = handle.tell()
    state.stream_sha256 = digest.hexdigest()
    state.cones = done
    state.pending = [list(t) for t in inflight.values()] + [list(t) for t in pending]
    state.elapsed = elapsed
    write_state(checkpoint, state)
