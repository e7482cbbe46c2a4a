"""Compiling the physics kernels: one decorator, so every kernel is compiled and cached the same way.

Kernels are compiled with numba ahead of their first call (an explicit
signature), to machine code cached in :data:`CACHE_DIR` (``cache=True``), so only
the first import of a version of the source on a machine pays the compile time.  There is no pure-Python
fallback: a kernel that does not compile raises :class:`KernelCompileError`
naming it.
"""
from __future__ import annotations

import hashlib
import os
import types
from pathlib import Path

import numba
from numba.core import caching

_KERNEL_LAYERS = ("core", "vehicle", "sim")
_PACKAGE = Path(__file__).resolve().parent.parent


def _cache_dir() -> str:
    """Where the kernels are cached: a folder per version of the package's source, the same for every copy.

    numba checks a cached kernel against its own file only, not against the kernels it calls
    in other files, so a changed engine kernel would leave a stale model kernel in the cache:
    keying the folder by the hash of the source files of the layers that hold kernels makes any
    change there recompile everything once.  And numba keys its caches by the file's absolute
    path, so a second copy of the same source (a colcon install, a fresh clone) would compile
    again: this folder does not depend on where the package is.  Under ``NUMBA_CACHE_DIR`` if
    set, else ``~/.cache/hsct_sim/numba``.
    """
    digest = hashlib.sha1()
    for path in sorted(p for layer in _KERNEL_LAYERS for p in (_PACKAGE / layer).rglob("*.py")):
        digest.update(path.relative_to(_PACKAGE).as_posix().encode())
        digest.update(path.read_bytes())
    root = os.environ.get("NUMBA_CACHE_DIR") or os.path.join(Path.home(), ".cache", "hsct_sim", "numba")
    return os.path.join(root, digest.hexdigest()[:16])


CACHE_DIR = _cache_dir()


class _PackageCacheLocator(caching._SourceFileBackedLocatorMixin, caching._CacheLocator):
    """numba's cache locator for this package's kernels: :data:`CACHE_DIR`, by module path within the package."""

    def __init__(self, py_func, py_file):
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno
        self._cache_path = os.path.join(CACHE_DIR, *Path(py_file).resolve().parent.relative_to(_PACKAGE).parts)

    def get_cache_path(self):
        return self._cache_path

    @classmethod
    def from_function(cls, py_func, py_file):
        if not Path(py_file).resolve().is_relative_to(_PACKAGE):
            return None                   # another library's function: numba's own locators
        return super().from_function(py_func, py_file)


caching.CacheImpl._locator_classes.insert(0, _PackageCacheLocator)


class KernelCompileError(RuntimeError):
    """A physics kernel could not be compiled."""


def kernel(signature: str, parallel: bool = False, on_first_call: bool = False, inline: bool = False):
    """``@kernel("void(float64[:], float64[:, :])")``: compile the function now, cached, without the GIL.

    ``parallel``: the kernel's ``numba.prange`` loops run on all cores (batches of aircraft).
    ``on_first_call``: compile it (or load it from the cache) when Python first calls it, not at import:
    for the large entry points a run may never use (a parallel build, a batch API); such a kernel is
    called from Python only.
    ``inline``: kernels that call it get its body in line (numba IR inlining) instead of a call; for the
    small per-aircraft pieces, where a call with its array arguments costs more than the arithmetic.
    """
    def compile_(fn):
        if on_first_call:
            return _FirstCall(fn, signature, parallel)
        return _compile(fn, signature, parallel, inline)
    return compile_


def _compile(fn, signature: str, parallel: bool, inline: bool = False):
    try:
        return numba.njit(signature, cache=True, nogil=True, error_model="numpy", parallel=parallel,
                          inline="always" if inline else "never")(fn)
    except Exception as exc:
        raise KernelCompileError(f"numba could not compile the kernel {fn.__module__}.{fn.__qualname__} "
                                 f"({signature}): {exc}") from exc


class _FirstCall:
    """A kernel compiled with its signature when first called (see :func:`kernel`)."""

    def __init__(self, fn, signature: str, parallel: bool):
        self.__wrapped__, self.__doc__, self.__name__ = fn, fn.__doc__, fn.__name__
        self._signature, self._parallel, self._compiled = signature, parallel, None
        FIRST_CALL_KERNELS.append(self)

    def compiled(self):
        """The compiled kernel (compiling it, or loading it from the cache, now if need be)."""
        if self._compiled is None:
            self._compiled = _compile(self.__wrapped__, self._signature, self._parallel)
        return self._compiled

    def __call__(self, *args):
        return (self._compiled or self.compiled())(*args)


def serial_and_parallel(signature: str, fn, name: str) -> tuple:
    """``fn`` (a loop over aircraft with ``numba.prange``) as two kernels compiled at their first call:
    ``<name>_serial`` on one thread and ``<name>_parallel`` over all cores.  numba caches a kernel by its
    name, so each build gets its own."""
    def named(suffix):
        copy = types.FunctionType(fn.__code__, fn.__globals__, f"{name}_{suffix}", fn.__defaults__, fn.__closure__)
        copy.__qualname__, copy.__doc__ = f"{name}_{suffix}", fn.__doc__
        return copy
    return (kernel(signature, on_first_call=True)(named("serial")),
            kernel(signature, parallel=True, on_first_call=True)(named("parallel")))


#: Every kernel compiled at its first call, in the modules imported so far (see hsct_sim.sim.kernels).
FIRST_CALL_KERNELS: list = []


def part(signature: str, inline: bool = False):
    """``@part("int64(float64[:], ...)")``: a per-aircraft piece that kernels call, compiled into them.

    Not compiled on its own: it costs nothing at import, and each kernel that calls it holds its
    code.  ``signature`` says what the callers pass (numba types it from them); ``inline`` as for
    :func:`kernel`.  Called from Python (a test), it compiles for the arguments given.
    """
    def compile_(fn):
        return numba.njit(cache=True, nogil=True, error_model="numpy", inline="always" if inline else "never")(fn)
    return compile_


def elementwise(fn):
    """A pure formula on floats, compiled for whatever it is called with (floats in kernels, arrays from Python).

    For the few formulas both the kernels and the NumPy-level API evaluate (the Earth's figure and
    gravitation): one source, compiled per argument type on first use and cached like the kernels.
    """
    try:
        return numba.njit(cache=True, nogil=True, error_model="numpy")(fn)
    except Exception as exc:   # pragma: no cover - numba rejects the decorator only on a broken install
        raise KernelCompileError(f"numba could not wrap {fn.__module__}.{fn.__qualname__}: {exc}") from exc
