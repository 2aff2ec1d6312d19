"""Seeded faults for the isolation tests: STEP files that crash, hang or exhaust memory IN THE READER PROCESS.

:func:`seeded_corpus` writes ``crash.step``, ``hang.step`` and ``memory.step``: small
valid STEP files (polarcad's own export of a segment) whose HEADER carries the
comment ``/* polarcad-test-fault: crash|hang|memory */``. Nothing in polarcad
knows the marker: :func:`faults_enabled` puts a folder holding a
``sitecustomize.py`` first on ``sys.path``, so every fresh Python started with
:func:`polarcad.occt.step.worker.environment` (its ``PYTHONPATH`` is this
process's ``sys.path``) imports it at start. It wraps
``polarcad.occt.step.child.read_in_child`` when that module is imported (an
import hook: OCP is not imported any earlier than without it): a file with the
marker makes the process kill itself with SIGSEGV, sleep forever, allocate
until MemoryError (at most :data:`GUARD` bytes: without a cap the guard raises
the MemoryError, so a test without a cap cannot eat the machine), or
(``bad-alloc``, not in :func:`seeded_corpus`) end as an uncaught
``std::bad_alloc`` does (the message on stderr, then SIGABRT).
"""

from __future__ import annotations

import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

MARKER = "polarcad-test-fault"
FAULTS = ("crash", "hang", "memory", "bad-alloc")
GUARD = 6 << 30

_SITECUSTOMIZE = f'''
"""polarcad's seeded test faults (tests/tools/corpus/faults.py): wraps read_in_child when it is imported."""
import importlib.abc, importlib.machinery, os, signal, sys, time

_MARKER = b"/* {MARKER}: "
_TARGET = "polarcad.occt.step.child"


def _fault(path):
    try:
        with open(path, "rb") as stream:
            head = stream.read(4096)
    except OSError:
        return None
    at = head.find(_MARKER)
    return None if at < 0 else head[at + len(_MARKER):].split(b" ", 1)[0].decode()


def _wrap(module):
    original = module.read_in_child

    def read_in_child(path, request):
        kind = _fault(path)
        if kind == "crash":
            os.kill(os.getpid(), signal.SIGSEGV)
        if kind == "hang":
            while True:
                time.sleep(1.0)
        if kind == "bad-alloc":  # how OCCT's uncaught std::bad_alloc ends a process
            os.write(2, b"terminate called after throwing an instance of 'std::bad_alloc'\\n  what():  std::bad_alloc\\n")
            os.abort()
        if kind == "memory":
            blocks, size = [], 0
            while size < {GUARD}:
                blocks.append(bytearray(64 << 20))
                size += 64 << 20
            raise MemoryError("the seeded memory fault reached its guard without a cap")
        return original(path, request)

    module.read_in_child = read_in_child


class _Loader(importlib.abc.Loader):
    def __init__(self, real):
        self.real = real

    def create_module(self, spec):
        return self.real.create_module(spec)

    def exec_module(self, module):
        self.real.exec_module(module)
        _wrap(module)


class _Finder(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path, target=None):
        if name != _TARGET:
            return None
        spec = importlib.machinery.PathFinder.find_spec(name, path)
        if spec is not None and spec.loader is not None:
            spec.loader = _Loader(spec.loader)
        return spec


sys.meta_path.insert(0, _Finder())
'''


def seeded_file(path: Path, fault: str) -> Path:
    """A small valid STEP file (polarcad's export of a segment) carrying the marker of ``fault`` in its HEADER."""
    import polarcad

    assert fault in FAULTS, fault
    polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0]]), path)
    data = path.read_bytes()
    assert data.count(b"HEADER;") == 1
    path.write_bytes(data.replace(b"HEADER;", f"HEADER;\n/* {MARKER}: {fault} */".encode()))
    return path


def seeded_corpus(folder: Path) -> dict[str, Path]:
    """``crash.step``, ``hang.step`` and ``memory.step`` in ``folder``, by fault."""
    folder.mkdir(parents=True, exist_ok=True)
    return {fault: seeded_file(folder / f"{fault}.step", fault) for fault in ("crash", "hang", "memory")}


@contextmanager
def faults_enabled() -> Iterator[Path]:
    """While open, fresh Pythons started with this process's ``sys.path`` run the seeded faults (the folder given)."""
    with tempfile.TemporaryDirectory(prefix="polarcad-faults-") as folder:
        (Path(folder) / "sitecustomize.py").write_text(_SITECUSTOMIZE)
        sys.path.insert(0, folder)
        try:
            yield Path(folder)
        finally:
            sys.path.remove(folder)
