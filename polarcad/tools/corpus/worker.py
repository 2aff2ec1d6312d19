"""The validation process of a corpus run: ``python -P -m polarcad.tools.corpus.worker [MEMORY]``.

Started by :class:`~polarcad.tools.corpus.pool.ValidationProcess` (tied to its
parent: it dies with it, :func:`polarcad.occt.step.ties.tied_command`), it first
caps its own address space (``resource.setrlimit(RLIMIT_AS)``, ``MEMORY`` bytes;
``none`` or no argument: no cap) *before* it imports OCP, then serves requests
over the STEP reader worker's protocol (:func:`polarcad.occt.step.worker.serve`:
length-prefixed pickles, each request under its own alarm, the time limit plus
:data:`~polarcad.occt.step.ties.MARGIN`). Requests are ``("read", path, request)``
with ``request["kind"]``:

* ``"hello"``: ``{"polarcad": version, "occt": version, "pid": ..., "memory": cap}``, once
  OCP is imported (the parent's start-up limit covers the import; a file's
  limit covers only the file);
* ``"validate"``: one file (``path``, ``size``, ``sha256``, ``data``, ``options``):
  read here with OCCT (:func:`polarcad.occt.step.child.read_in_child`, looked up
  as a module attribute at each call), checked here
  (:func:`polarcad.tools.validate.check_records`); the answer is the file's
  record (:mod:`~polarcad.tools.corpus.records`). A file sent as bytes is
  validated as a private temporary copy and reported under its own path. A
  MemoryError (or OCCT's out-of-memory exception) answers an "out-of-memory"
  record; the parent then replaces the process;
* ``"status"``: the ``Vm*`` lines of ``/proc/self/status`` (address space and
  resident set, their peaks), for the measurements in :mod:`~polarcad.tools.corpus.pool`.
"""

from __future__ import annotations

import os
import resource
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

__all__ = ["VALIDATE_OPTIONS", "memory_argument", "set_memory_cap", "memory_text", "answer", "main"]

VALIDATE_OPTIONS = ("tolerance", "angle", "corner_angle", "deviation_limit", "strict", "select", "ignore")
"""The task options passed on to :func:`polarcad.tools.validate.check_records`."""

_cap: int | None = None


def memory_text(size: int | None) -> str:
    """A byte count for people: GiB or MiB; "no cap" for None.

    >>> memory_text(4 << 30), memory_text(1536 << 20), memory_text(None)
    ('4 GiB', '1536 MiB', 'no cap')
    """
    if size is None:
        return "no cap"
    if size % (1 << 30) == 0:
        return f"{size >> 30} GiB"
    return f"{size / (1 << 20):.0f} MiB"


def memory_argument(size: int | None) -> str:
    """The command-line argument for a cap: its bytes, or ``none``.

    >>> memory_argument(None), memory_argument(1024)
    ('none', '1024')
    """
    return "none" if size is None else str(int(size))


def set_memory_cap(size: int | None) -> None:
    """Cap this process's address space (RLIMIT_AS, soft limit) at ``size`` bytes; None leaves it as it is.

    The hard limit is kept; a cap above it becomes the hard limit.

    >>> set_memory_cap(None)  # no cap: nothing changes
    """
    global _cap
    _cap = size
    if size is None:
        return
    _, hard = resource.getrlimit(resource.RLIMIT_AS)
    soft = size if hard == resource.RLIM_INFINITY else min(size, hard)
    resource.setrlimit(resource.RLIMIT_AS, (soft, hard))


def _status() -> dict[str, int]:
    """The ``Vm*`` figures of ``/proc/self/status`` in bytes ({} where there is none)."""
    found: dict[str, int] = {}
    try:
        with open("/proc/self/status") as stream:
            for line in stream:
                name, _, value = line.partition(":")
                if name.startswith("Vm") and value.strip().endswith("kB"):
                    found[name] = int(value.split()[0]) * 1024
    except OSError:
        pass
    return found


def _out_of_memory(error: BaseException) -> bool:
    return isinstance(error, MemoryError) or "OutOfMemory" in type(error).__name__ or "bad_alloc" in str(error)


def _checked(target: Path, shown: str, options: dict[str, Any]) -> tuple[str, Any]:
    """("ok", report) or ("unreadable", message): the file read here with OCCT, then checked."""
    from polarcad.errors import PolarcadError
    from polarcad.occt.step import checks, child
    from polarcad.tools.validate import check_records

    try:
        checks._check_step_file(target)
        records = child.read_in_child(str(target), {"samples": True, "entities": True})
        text = target.read_bytes()
        chosen = {name: options[name] for name in VALIDATE_OPTIONS if name in options}
        return "ok", check_records(shown, text, records, **chosen)
    except MemoryError:
        raise
    except PolarcadError as error:
        message = str(error)
    except OSError as error:
        message = f"cannot read the STEP file {target}: {error.strerror or error}"
    except Exception as error:
        if _out_of_memory(error):
            raise MemoryError(f"{type(error).__name__}: {error}") from None
        message = child._failure(error)
    message = message.replace(str(target), shown)
    return "unreadable", message if shown in message else f"{shown}: {message}"


def _validate(request: dict[str, Any]) -> dict[str, Any]:
    from polarcad.occt import compat
    from polarcad.tools.corpus.records import make_record, report_record

    path, size, sha256, data = request["path"], request["size"], request["sha256"], request.get("data")
    options, occt, start = request.get("options") or {}, compat.ocp_version(), time.perf_counter()
    try:
        if data is None:
            status, result = _checked(Path(path), path, options)
        else:
            with tempfile.TemporaryDirectory(prefix="polarcad-corpus-") as folder:
                copy = Path(folder) / (Path(path).name or "file.step")
                copy.write_bytes(data)
                status, result = _checked(copy, path, options)
    except MemoryError as error:
        said = f"MemoryError: {error}" if str(error) else "MemoryError"
        cap = f"its address-space cap of {memory_text(_cap)} (RLIMIT_AS, --memory)"
        message = f"the validation process ran out of memory ({said}) under {cap}"
        return make_record(path, size, sha256, "out-of-memory", message=message, seconds=time.perf_counter() - start, occt=occt)
    seconds = time.perf_counter() - start
    if status == "ok":
        return report_record(path, size, sha256, result, seconds=seconds, occt=occt)
    return make_record(path, size, sha256, "unreadable", message=result, seconds=seconds, occt=occt)


def _starved(error: BaseException | None) -> bool:
    """Whether ``error`` (or what caused it) is a failure to get memory: a library that could not be mapped, ENOMEM."""
    while error is not None:
        if isinstance(error, MemoryError) or any(said in str(error) for said in ("failed to map segment", "Cannot allocate memory")):
            return True
        error = error.__cause__ or error.__context__
    return False


def _import_occt() -> None:
    """Import OCP and the reader (before the first file's time starts); under a cap too small for them, say so and exit."""
    try:
        from polarcad.occt.step import child  # noqa: F401 - imported for its OCP
    except (ImportError, MemoryError) as error:
        if _cap is None or not _starved(error):
            raise
        cause = error.__cause__ or error.__context__ or error
        sys.stderr.write(f"MemoryError: cannot import OCP under the address-space cap of {memory_text(_cap)}: {cause}\n")
        sys.stderr.flush()
        os._exit(1)


def answer(path: str, request: Any) -> Any:
    """The answer to one request (see the module docstring); never raises for a bad file.

    >>> answer("", {"kind": "status"})["VmSize"] > 0
    True
    """
    kind = request.get("kind") if isinstance(request, dict) else None
    if kind == "validate":
        return _validate(request)
    if kind == "hello":
        import polarcad

        _import_occt()
        from polarcad.occt import compat

        return {"polarcad": polarcad.__version__, "occt": compat.ocp_version(), "pid": os.getpid(), "memory": _cap}
    if kind == "status":
        return _status()
    return {"error": f"expected a request of kind validate, hello or status, got {request!r}"}


def main(arguments: list[str]) -> int:
    """The process: cap the memory (``arguments[0]``: bytes or ``none``), then serve requests until stdin ends; 0 then.

    >>> import subprocess, sys
    >>> from polarcad.occt.step.worker import environment
    >>> subprocess.run([sys.executable, "-P", "-m", "polarcad.tools.corpus.worker", "none"], input=b"", env=environment()).returncode
    0
    """
    given = arguments[0] if arguments else "none"
    set_memory_cap(None if given == "none" else int(given))
    from polarcad.occt.step import worker

    return worker.serve(answer)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
