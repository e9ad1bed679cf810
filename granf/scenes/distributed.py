"""Scenes on Dask distributed: a LocalCluster of worker processes, or a
running scheduler, and the DSMC tasks of a plan handed to it.

Dask is an optional extra (``pip install granf[distributed]``) and is
imported only here, only when a cluster is asked for.
"""

from __future__ import annotations

import contextlib
import os

from ..errors import ClusterLost, InputError, positive_int

__all__ = ["connect", "submit_all", "local_cluster_threads", "worker_count", "cluster_lost", "cluster_failures"]


def cluster_lost(cause, folder) -> ClusterLost:
    """What to tell the user when the cluster fails midway (a lost scheduler,
    a task that killed its workers): what failed, in one line, and that the
    finished tasks are kept."""
    name = type(cause).__name__
    if name == "KilledWorker":
        what = "a task killed every worker it ran on"
    elif name == "TimeoutError":
        what = "the scheduler stopped answering"
    else:                       # CommClosedError, FutureCancelledError, OSError
        what = "lost the connection to the scheduler"
    return ClusterLost(f"the Dask cluster failed ({what}); every finished task is kept in {folder}/.granf-cache: "
                       "run the same command again to continue")


def cluster_failures() -> tuple[type[BaseException], ...]:
    """The exceptions by which a cluster fails (not granf's own errors);
    none without Dask (then connect has said so already)."""
    try:
        import distributed
    except ImportError:
        return ()
    from distributed.client import FutureCancelledError
    from distributed.comm.core import CommClosedError
    return (CommClosedError, FutureCancelledError, distributed.KilledWorker, OSError, TimeoutError)

_MISSING = ("{flag} needs Dask distributed, which is not installed: "
            "pip install 'granf[distributed]' (or pip install 'dask[distributed]')")


def _import_distributed(flag: str):
    try:
        import distributed
    except ImportError:
        raise InputError(_MISSING.format(flag=flag)) from None
    return distributed


def local_cluster_threads(workers: int) -> int:
    """Kernel threads per worker so that N workers use the machine's cores once."""
    return max(1, (os.cpu_count() or 1) // workers)


@contextlib.contextmanager
def connect(workers: int | None = None, scheduler: str | None = None):
    """A dask.distributed Client: to `scheduler` (or DASK_SCHEDULER_ADDRESS)
    or to a LocalCluster of `workers` processes on the loopback interface,
    closed on exit. Each local worker runs one task at a time and gives its
    kernel cores/N threads."""
    if workers is not None and scheduler is not None:
        raise InputError("--workers and --scheduler: give one of them (a local cluster or a running scheduler)")
    flag = "--workers" if workers is not None else "--scheduler"
    n = positive_int("--workers", workers, maximum=4 * (os.cpu_count() or 1)) if workers is not None else 0
    distributed = _import_distributed(flag)
    import logging
    # granf says what failed, in one line
    for name in ["distributed", *(n for n in logging.root.manager.loggerDict if n.startswith("distributed."))]:
        logging.getLogger(name).setLevel(logging.CRITICAL)
    if workers is not None:
        cluster = client = None
        try:
            # A local cluster's processes must not see a terminal's Ctrl-C
            # (sent to the whole process group): each would print its own
            # traceback. SIGINT is ignored while the cluster starts, so every
            # process it spawns starts with SIGINT ignored (an ignored signal
            # stays ignored across exec; a blocked one does not survive
            # multiprocessing's spawn); then this process takes it back and
            # stops the workers itself. A Ctrl-C during that half second is
            # not seen (the price of no worker tracebacks).
            ignoring = _ignore_sigint()
            try:
                cluster = distributed.LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                                   host="127.0.0.1", dashboard_address=":0", silence_logs=50,
                                                   env={"GRANF_THREADS": str(local_cluster_threads(n))},
                                                   preload=[_WORKER_IGNORES_SIGINT])
            finally:
                _restore_sigint(ignoring)
            client = distributed.Client(cluster)
            yield client
        except BaseException as exc:
            # A Ctrl-C while the cluster starts or stops surfaces from Dask's
            # own teardown as another error (AssertionError: Status.init ...):
            # it is the interrupt the user asked for.
            if isinstance(exc, KeyboardInterrupt) or isinstance(exc.__context__, KeyboardInterrupt):
                raise KeyboardInterrupt from None
            raise
        finally:       # whatever ended the block, the workers go with it
            _close_quietly(client, cluster)
        return
    address = scheduler or os.environ.get("DASK_SCHEDULER_ADDRESS")
    if not address:
        raise InputError("--scheduler: give an address (tcp://HOST:PORT) or set DASK_SCHEDULER_ADDRESS")
    if "://" in address and not address.startswith("tcp://"):
        raise InputError(f"--scheduler: {address}: granf connects to tcp://HOST:PORT schedulers (tls:// and "
                         "ucx:// need a Dask security or UCX configuration that granf does not set up)")
    _probe(address)
    try:
        client = _client_within(distributed, address, CONNECT_SECONDS)
    except (OSError, TimeoutError) as exc:
        raise InputError(f"--scheduler: cannot reach a Dask scheduler at {address} ({type(exc).__name__})") from None
    except (MemoryError, TypeError, EOFError, ValueError) as exc:   # it answers, but not as a Dask scheduler
        raise InputError(f"--scheduler: {address} does not answer as a Dask scheduler ({exc})") from None
    with client:
        yield client


def _ignore_sigint():
    """SIGINT ignored (from the main thread only: elsewhere signals are not
    ours to set); returns what to restore, or None."""
    import signal
    import threading
    if threading.current_thread() is not threading.main_thread():
        return None
    return (signal.signal(signal.SIGINT, signal.SIG_IGN),)


def _restore_sigint(saved) -> None:
    if saved is not None:
        import signal
        signal.signal(signal.SIGINT, saved[0])


# Run in each worker process as it starts (a Dask preload given as source): a
# terminal's Ctrl-C reaches the whole process group, and this process, not
# each worker, is the one to act on it (the workers' own asyncio runners
# would turn it into a traceback apiece).
_WORKER_IGNORES_SIGINT = "import signal\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\n"


def _close_quietly(client, cluster) -> None:
    """Close a local cluster without a word: what its teardown prints after
    an interrupt (tracebacks from its event loop) is none of the user's."""
    import io
    with contextlib.redirect_stderr(io.StringIO()):
        for thing in (client, cluster):
            if thing is not None:
                try:
                    thing.close()
                except BaseException:      # noqa: BLE001 (a second Ctrl-C included: we are stopping)
                    pass


# The whole connection, handshake included: Client's own timeout does not bound
# a server that accepts and then waits (an HTTP server reading a request line).
CONNECT_SECONDS = 15.0


def _client_within(distributed, address: str, seconds: float):
    """distributed.Client(address), or TimeoutError after `seconds`."""
    import threading
    box: dict = {}

    def connect_():
        try:
            box["client"] = distributed.Client(address, timeout="10s")
        except BaseException as exc:       # handed to the caller's thread
            box["error"] = exc

    t = threading.Thread(target=connect_, daemon=True, name="granf-dask-connect")
    t.start()
    t.join(seconds)
    if t.is_alive():
        raise TimeoutError(f"no Dask handshake within {seconds:g} s")
    if "error" in box:
        raise box["error"]
    return box["client"]


def _probe(address: str) -> None:
    """A refused connection to a tcp:// scheduler, reported at once (Dask
    would retry it until its 10 s timeout). Other schemes go to Dask as given."""
    import socket
    from urllib.parse import urlsplit
    if not address.startswith("tcp://"):
        return
    try:
        parts = urlsplit(address)
        host, port = parts.hostname, parts.port
    except ValueError:
        return                                   # Dask's own message names what is wrong
    if host is None or port is None:
        return
    try:
        socket.create_connection((host, port), timeout=2.0).close()
    except ConnectionRefusedError:
        raise InputError(f"--scheduler: nobody listens at {address} (connection refused)") from None
    except OSError:
        return                                   # unreachable or slow: Dask's timeout decides


def worker_count(client) -> int:
    return len(client.scheduler_info()["workers"])


def submit_all(client, specs: dict[str, dict]):
    """Submit every DSMC task (hash -> spec) and yield (hash, payload) as
    each finishes. The Dask key is the task's hash, so a resubmission or a
    retry after a lost worker computes the same thing."""
    from distributed import as_completed
    from .tasks import compute_dsmc
    futures = {client.submit(compute_dsmc, spec, key=f"granf-dsmc-{h}", pure=False): h
               for h, spec in specs.items()}
    try:
        for future in as_completed(futures):
            yield futures[future], future.result()
    finally:
        for future in futures:
            future.cancel()
