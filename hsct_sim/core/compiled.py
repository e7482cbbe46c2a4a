"""Compiling the physics kernels: every kernel, part and formula through one function, cached the same way.

Three decorators say how a compiled function is called; all three compile through :func:`_jit` (numba,
no GIL, NumPy's error model, cached in :data:`CACHE_ROOT`) and a function that does not compile raises
:class:`KernelCompileError` naming it:

* :func:`kernel`: an entry point called from Python, compiled with its signature at import or at its
  first call;
* :func:`part`: a per-aircraft piece that kernels call, compiled once, with its declared signature, when
  the first kernel that calls it compiles (callers passing C-contiguous arrays use the same
  specialization: one machine-code body per part, not one per caller's array layouts);
* :func:`elementwise`: a formula on floats both the kernels and the NumPy API evaluate, compiled per
  argument type.

There is no pure-Python fallback.

Caching per dependency chain.  numba checks a cached function against its own source only, not against
the functions it calls nor the module constants it reads, which may live in other files.  So each
module's kernels are cached in a folder named by the hash of that module's source and of every package
module it imports, transitively (:func:`chain_digest`): a change to one aerodynamic model recompiles that
model's kernels and what imports it (the model evaluation, the stepping loop), and loads everything else
(the atmosphere, the Earth, the other models, the engines) from the cache.  The folder does not depend on
where the package is, and the cache's stamp is that hash rather than the file's time, so a second copy of
the same source (a colcon install, a fresh clone, another worktree) loads what the first compiled.

Kernels for one vehicle.  A kernel that dispatches on a component's kind (the model evaluation on the
aerodynamic model's and the engines' kinds) would compile every kind's functions, which a vehicle never
runs but one of them.  :func:`specialised` makes a copy of such a kernel, and of every part between it and
the kinds' functions, in which the functions of the kinds not used are stand-ins that do nothing: the copy
compiles only the vehicle's own components.  Its cache follows only the chain it calls: the import of an
unused kind's module by the module that dispatches on it is left out of its :func:`chain_digest`, so a
change to the rocket's aerodynamics leaves the Reference H's kernels cached.
"""
from __future__ import annotations

import functools
import hashlib
import importlib
import os
import re
import sys
import threading
import types
from pathlib import Path
from typing import Any

import numba
import numpy as np
from numba.core import caching, sigutils
from numba.core.typeconv import Conversion

from .errors import HsctSimError


def _load_blas_module_alone() -> None:
    """Import scipy.linalg.cython_blas without running scipy.linalg's ``__init__``.

    numba, as it sets up for its first kernel (compiled or loaded from the cache, after any import of numba
    itself: so this runs before this module's first kernel), checks that BLAS is
    there with ``import scipy.linalg.cython_blas``, which imports the whole of scipy.linalg: measured
    0.6-1.0 s, about half of a warm start (bench/bench_startup.py), for kernels that call no BLAS.  That
    one extension module alone takes about 20 ms; with it already imported numba's check passes at once,
    and scipy.linalg, when something uses it, imports as usual.
    """
    if "scipy.linalg" in sys.modules:
        return
    try:
        import scipy
    except ImportError:              # numba then says BLAS is missing, as it would without this
        return
    package = types.ModuleType("scipy.linalg")
    package.__path__ = [os.path.join(os.path.dirname(scipy.__file__), "linalg")]
    sys.modules["scipy.linalg"] = package
    try:
        importlib.import_module("scipy.linalg.cython_blas")
    except ImportError:
        pass
    finally:
        del sys.modules["scipy.linalg"]


_load_blas_module_alone()

_PACKAGE = Path(__file__).resolve().parent.parent
#: Where kernels are cached: ``$NUMBA_CACHE_DIR`` if set, else ``~/.cache/hsct_sim/numba``; a folder per
#: module and dependency chain below it.
CACHE_ROOT = os.environ.get("NUMBA_CACHE_DIR") or os.path.join(Path.home(), ".cache", "hsct_sim", "numba")


@functools.cache
def _module_file(module: str) -> Path | None:
    """The file of package module ``module`` (dotted, from the package's parent), or None if not one."""
    parts = module.split(".")
    if parts[0] != _PACKAGE.name:
        return None
    base = _PACKAGE.joinpath(*parts[1:])
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


# An import statement at the start of a line (function-level ones too): ``from [dots]module import names``
# (names possibly in parentheses over several lines) or ``import names``.  Scanned with this rather than
# parsed (ast.parse of every module of the chains took a quarter of a warm start); tests/test_compiled.py
# checks it finds what the parser finds in every module of the package.
_IMPORT = re.compile(r"^[ \t]*(?:from[ \t]+(\.*)([\w.]*)[ \t]+import[ \t]+(\([^)]*\)|[^\n#;]*)|import[ \t]+([^\n#;]*))",
                     re.MULTILINE)


def import_statements(source: str) -> list:
    """(level, module, imported names) of each import statement in ``source``: level 0 with module "" for
    ``import a.b, c``; the number of leading dots and the module for ``from ..m import x, y``."""
    found = []
    for dots, module, from_names, names in _IMPORT.findall(source):
        listed = [n.split()[0] for n in (from_names or names).strip("() \t\n\\").replace("\n", " ").split(",")
                  if n.strip() and not n.strip().startswith("#")]
        found.append((len(dots), module, listed) if from_names else (0, "", listed))
    return found


@functools.cache
def _import_targets(path: Path) -> tuple:
    """(file, names) of each package module ``path`` imports (every import statement, function-level ones
    too): the names taken from it by ``from m import names``, None where the module itself is imported."""
    package = path.relative_to(_PACKAGE.parent).with_suffix("").parts[:-1]
    found = []
    for level, module, listed in import_statements(path.read_text(encoding="utf-8")):
        if not module and not level:
            names, taken = listed, None
        else:
            base = list(package[:len(package) - level + 1]) if level else []
            root = ".".join(base + ([module] if module else []))
            names, taken = [root] + [f"{root}.{name}" for name in listed], (root, tuple(listed))
        for name in names:
            for prefix in range(1, name.count(".") + 2):   # a module's packages run their __init__ too
                dotted = ".".join(name.split(".")[:prefix])
                file = _module_file(dotted)
                if file is not None and file != path:
                    found.append((file, taken[1] if taken and dotted == taken[0] else None))
    return tuple(found)


@functools.cache
def _imports(path: Path) -> frozenset:
    """The package modules' files ``path`` imports (every import statement, function-level ones too)."""
    return frozenset(file for file, _ in _import_targets(path))


@functools.cache
def chain_files(path: Path, cut: frozenset = frozenset()) -> frozenset:
    """``path`` and every package module it imports, transitively; ``cut``: the imports (importing file,
    imported file) not followed (those of a specialised kernel's unused kinds, :func:`specialised`)."""
    seen, todo = set(), [path]
    while todo:
        p = todo.pop()
        if p not in seen:
            seen.add(p)
            todo.extend(q for q in _imports(p) if (p, q) not in cut)
    return frozenset(seen)


@functools.cache
def chain_digest(path: Path, cut: frozenset = frozenset()) -> str:
    """Hash of the source of the files of :func:`chain_files` (16 hex digits)."""
    digest = hashlib.sha1()
    for p in sorted(chain_files(path, cut)):
        digest.update(p.relative_to(_PACKAGE).as_posix().encode() + b"\0" + p.read_bytes())
    return digest.hexdigest()[:16]


class _PackageCacheLocator(caching._SourceFileBackedLocatorMixin, caching._CacheLocator):
    """numba's cache locator for this package's kernels: by module path and :func:`chain_digest`."""

    def __init__(self, py_func, py_file):
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno
        source = Path(py_file).resolve()
        self._digest = chain_digest(source, getattr(py_func, "unused_imports", frozenset()))
        self._cache_path = os.path.join(CACHE_ROOT, *source.relative_to(_PACKAGE).with_suffix("").parts,
                                        self._digest)

    def get_cache_path(self):
        return self._cache_path

    def get_source_stamp(self):
        return self._digest

    @classmethod
    def from_function(cls, py_func, py_file):
        if not Path(py_file).resolve().is_relative_to(_PACKAGE):
            return None                   # another library's function: numba's own locators
        return super().from_function(py_func, py_file)


caching.CacheImpl._locator_classes.insert(0, _PackageCacheLocator)


class KernelCompileError(HsctSimError, RuntimeError):
    """A physics kernel could not be compiled."""


def _jit(fn, signature: str | None = None, parallel: bool = False, inline: bool = False):
    """numba's compiled ``fn`` (now if ``signature`` is given, else per argument types at first use)."""
    options: dict[str, Any] = dict(cache=True, nogil=True, error_model="numpy", parallel=parallel,
                                   inline="always" if inline else "never")
    try:
        return (numba.njit(signature, **options) if signature else numba.njit(**options))(fn)
    except Exception as exc:
        raise KernelCompileError(f"numba could not compile {fn.__module__}.{fn.__qualname__}"
                                 f"{f' ({signature})' if signature else ''}: {exc}") from exc


class _KeyedCache(caching.FunctionCache):
    """numba's disk cache for a function whose closure holds compiled functions (a closed loop holds its law's),
    keyed by ``key`` (:func:`source_digest` of those) where numba keys it by the closure's pickle: a dispatcher
    pickles with a uuid new in every process, so numba never loaded what another process had compiled."""

    def __init__(self, py_func, key: str):
        self._key = key
        super().__init__(py_func)

    def _index_key(self, sig, codegen):
        return (sig, codegen.magic_tuple(), (hashlib.sha256(self._py_func.__code__.co_code).hexdigest(), self._key))


def keyed_jit(fn, key: str | None, parallel: bool = False):
    """``fn`` compiled per argument types at its first call, with :func:`_jit`'s options, and cached on disk by
    ``key`` (with ``parallel``) in place of its closure's contents (:class:`_KeyedCache`); not on disk where ``key``
    is None.

    Each key has its own index file (numba names it after the function: the key goes into the name).  In one
    index, two processes saving two keys at once can both take the first free data file and leave one key's
    entry naming the other's code, which a closed loop would then fly with the other law, without a word."""
    if key is not None:
        key = f"{key}-{'parallel' if parallel else 'serial'}"
        named = types.FunctionType(fn.__code__, fn.__globals__, fn.__name__, fn.__defaults__, fn.__closure__)
        named.__dict__.update(fn.__dict__)        # unused_imports: the chain its cache folder follows (specialised)
        named.__qualname__, named.__doc__ = f"{fn.__qualname__}__{key}", fn.__doc__
        fn = named
    dispatcher: Any = numba.njit(nogil=True, error_model="numpy", parallel=parallel)(fn)
    if key is not None:
        dispatcher._cache = _KeyedCache(dispatcher.py_func, key)
    return dispatcher


_PLAIN = (bool, int, float, complex, str, bytes, type(None))


def source_digest(dispatcher) -> str | None:
    """What a compiled function compiles from, as 16 hex digits, for the disk cache of a function that calls it
    (:func:`keyed_jit`): its file (a package module with its chain, :func:`chain_digest`; any other file its
    bytes), its name, and its closure's numbers, text and arrays (its functions' digests).  None where numba does not
    cache the function on disk itself (no ``cache=True``: its globals are then not promised to stay as compiled),
    where it has no source file, or where its closure holds anything else.  As numba's own cache, a change to
    another file of the user's that it calls is not seen."""
    if not hasattr(dispatcher, "py_func") or isinstance(getattr(dispatcher, "_cache", None), caching.NullCache):
        return None
    fn = dispatcher.py_func
    try:
        source = Path(fn.__code__.co_filename).resolve()
        where = chain_digest(source) if source.is_relative_to(_PACKAGE) else hashlib.sha1(source.read_bytes()).hexdigest()
    except OSError:
        return None
    digest = hashlib.sha1(f"{where}\0{fn.__module__}.{fn.__qualname__}\0".encode())
    for cell in fn.__closure__ or ():
        value = cell.cell_contents
        if isinstance(value, _PLAIN) or (isinstance(value, tuple) and all(isinstance(v, _PLAIN) for v in value)):
            digest.update(repr(value).encode() + b"\0")
        elif isinstance(value, np.ndarray) and value.dtype != object:      # numba compiles it in as a constant
            digest.update(f"{value.dtype.str}{value.shape}".encode() + np.ascontiguousarray(value).tobytes())
        elif (inner := source_digest(value)) is not None:
            digest.update(inner.encode())
        else:
            return None
    return digest.hexdigest()[:16]


def kernel(signature: str, parallel: bool = False, on_first_call: bool = False):
    """``@kernel("void(float64[:], float64[:, :])")``: an entry point called from Python, compiled now, cached.

    ``parallel``: the kernel's ``numba.prange`` loops run on all cores (batches of aircraft).
    ``on_first_call``: compile it (or load it from the cache) when Python first calls it, not at import:
    for the entry points a run may never use (a parallel build, a batch API).
    """
    def compile_(fn):
        if on_first_call:
            return _FirstCall(fn, signature, parallel)
        return _jit(fn, signature, parallel)
    return compile_


class _FirstCall:
    """A kernel compiled with its signature when first called (see :func:`kernel`)."""

    def __init__(self, fn, signature: str, parallel: bool, register: bool = True):
        self.__wrapped__, self.__doc__, self.__name__ = fn, fn.__doc__, fn.__name__
        self._signature, self._parallel, self._compiled = signature, parallel, None
        self._lock = threading.Lock()
        if register:
            FIRST_CALL_KERNELS.append(self)

    def compiled(self):
        """The compiled kernel (compiling it, or loading it from the cache, now if need be)."""
        if self._compiled is None:
            with self._lock:
                if self._compiled is None:
                    self._compiled = _jit(self.__wrapped__, self._signature, self._parallel)
        return self._compiled

    def __call__(self, *args):
        return (self._compiled or self.compiled())(*args)


def bound_call(dispatcher, *leading):
    """``dispatcher`` (a kernel compiled for its one signature) with its leading arguments ``leading`` given once:
    a callable of the remaining arguments that calls the compiled function itself.  numba's dispatcher types
    every argument again at each call (0.5 us of a 1.1 us call with 15 arguments, measured), which a per-step
    call repeating the same arrays need not pay: ``leading`` are checked against the signature here, once; the
    remaining arguments are the caller's to give as declared (float64 arrays of the declared dimensions:
    they are not checked)."""
    (signature,) = dispatcher.signatures
    for i, value in enumerate(leading):
        got = numba.typeof(value)
        if dispatcher.typingctx.can_convert(got, signature[i]) is None:
            raise TypeError(f"{dispatcher.__name__}: argument {i} is {got}, the signature declares {signature[i]}")
    return functools.partial(dispatcher.overloads[signature].entry_point, *leading)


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
#: Every part, in the modules imported so far (tests/test_compiled.py compiles each with its signature).
PARTS: list = []


def part(signature: str, inline: bool = False):
    """``@part("int64(float64[:], ...)")``: a per-aircraft piece that kernels call.

    Compiled once, with ``signature``, when the first kernel that calls it compiles (or Python first calls
    it), and cached; callers with other array layouts convert to it (a signature that does not fit its
    callers fails their compilation, naming the part).  ``inline``: kernels that call it get its body in
    line (numba IR inlining) instead of a call: only for the few-line scalar helpers, since each inlined
    copy is typed and optimised again in every caller.
    """
    def compile_(fn):
        dispatcher = _part(fn, signature, inline)
        PARTS.append(dispatcher)
        return dispatcher
    return compile_


def _part(fn, signature: str, inline: bool):
    """The dispatcher of :func:`part` (not listed in :data:`PARTS`)."""
    args, return_type = sigutils.normalize_signature(signature)
    dispatcher = _jit(fn, inline=inline)
    compile_any = dispatcher.compile

    def compile_declared(_sig):
        # Whatever the caller's argument types, the one declared specialization; then no others.
        if not dispatcher.overloads:
            try:
                compile_any(args)
            except Exception as exc:
                raise KernelCompileError(f"numba could not compile the part {fn.__module__}.{fn.__qualname__}"
                                         f" ({signature}): {exc}") from exc
            got = dispatcher.overloads[args].signature.return_type
            conversion = dispatcher.typingctx.can_convert(got, return_type)
            if conversion is None or conversion > Conversion.safe:
                raise KernelCompileError(f"the part {fn.__module__}.{fn.__qualname__} returns {got}, its "
                                         f"signature says {return_type} ({signature})")
            dispatcher.disable_compile()
        return dispatcher.overloads[args].entry_point

    dispatcher.compile = compile_declared
    dispatcher.declared_signature, dispatcher.inline_part = signature, inline
    return dispatcher


def elementwise(fn):
    """A pure formula on floats, compiled for whatever it is called with (floats in kernels, arrays from Python).

    For the few formulas both the kernels and the NumPy-level API evaluate (the Earth's figure and
    gravitation): one source, compiled per argument type on first use and cached like the kernels.
    """
    return _jit(fn)


def _unused():
    """What a specialised kernel calls in place of a function of a kind its vehicle has not (never run)."""
    return None


def _stand_in(dispatcher):
    """A part of ``dispatcher``'s signature that does nothing: :func:`_unused` with its arguments."""
    fn = dispatcher.py_func
    n, name = fn.__code__.co_argcount, f"unused_{fn.__name__}"
    code = _unused.__code__.replace(co_argcount=n, co_nlocals=n, co_varnames=fn.__code__.co_varnames[:n],
                                    co_name=name, co_qualname=name)
    stand_in = types.FunctionType(code, _unused.__globals__, name)
    stand_in.__doc__ = _unused.__doc__
    return _part(stand_in, dispatcher.declared_signature, False)


def _global_names(code) -> set:
    """The names ``code`` (and the code nested in it) looks up, globals among them."""
    names = set(code.co_names)
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            names |= _global_names(const)
    return names


#: What :func:`specialised` made: stand-ins by id of the part they stand for, copies by (id of the original,
#: the stand-ins they call), and walks by (id of the original, ids of the parts unused).
_STAND_INS: dict = {}
_COPIES: dict = {}
_WALKS: dict = {}


def specialised(template, unused):
    """``template`` (a :func:`kernel`, a :func:`part` or a Python function to be compiled) as it compiles
    for a vehicle that never calls the parts ``unused``: a copy in which those are stand-ins that do nothing,
    and so is every part on the way to them (copied the same way); ``template`` itself where none is on its
    way.  A copy is named ``<name>__<hash of the parts it leaves out>``, so the same copy serves every
    vehicle that leaves out the same ones (and numba caches it by that name).

    A copy is cached by its own chain (:func:`chain_digest`) without the imports of the modules of the parts
    it leaves out by the modules whose functions call them, where those take nothing else from there.  A
    copy's kernels are compiled at first call, like the template's; copies are made once per process.
    """
    for p in unused:
        if id(p) not in _STAND_INS:
            _STAND_INS[id(p)] = (p, _stand_in(p))
    unused_ids = frozenset(id(p) for p in unused)
    unused_names = {p.py_func.__name__ for p in unused}

    def walk(fn):
        """(globals to change, the parts left out below ``fn``, the imports its chain does not follow)."""
        changes, left_out, cut = {}, set(), set()
        here = Path(fn.__code__.co_filename).resolve()
        for name in _global_names(fn.__code__):
            value = fn.__globals__.get(name)
            if id(value) in unused_ids:
                changes[name] = _STAND_INS[id(value)][1]
                left_out.add(value.py_func.__qualname__)
                imported = Path(value.py_func.__code__.co_filename).resolve()
                # Left out of the chain only if ``here`` takes nothing else from there (a constant, a kept part).
                if all(names is not None and set(names) <= unused_names
                       for file, names in _import_targets(here) if file == imported):
                    cut.add((here, imported))
            elif hasattr(value, "declared_signature"):
                copied, below, below_cut = part_of(value)
                if below:
                    changes[name] = copied
                    left_out |= below
                    cut |= below_cut
        return changes, frozenset(left_out), frozenset(cut)

    def copy_of(fn, changes, left_out, cut):
        tag = hashlib.sha1("\0".join(sorted(left_out)).encode()).hexdigest()[:10]
        namespace = dict(fn.__globals__)
        namespace.update(changes)
        copy = types.FunctionType(fn.__code__, namespace, f"{fn.__name__}__{tag}", fn.__defaults__, fn.__closure__)
        copy.__qualname__, copy.__doc__ = f"{fn.__qualname__}__{tag}", fn.__doc__
        copy.unused_imports = cut
        return copy

    def made(original, fn, wrap):
        """(the copy of ``original`` (``fn`` its Python function) wrapped by ``wrap``, what it leaves out, cut)."""
        key = (id(original), unused_ids)
        if key not in _WALKS:
            changes, left_out, cut = walk(fn)
            if not left_out:
                _WALKS[key] = (original, left_out, cut)
            else:
                copy_key = (id(original), left_out)
                if copy_key not in _COPIES:
                    _COPIES[copy_key] = wrap(copy_of(fn, changes, left_out, cut))
                _WALKS[key] = (_COPIES[copy_key], left_out, cut)
        return _WALKS[key]

    def part_of(dispatcher):
        return made(dispatcher, dispatcher.py_func,
                    lambda fn: _part(fn, dispatcher.declared_signature, dispatcher.inline_part))

    if hasattr(template, "declared_signature"):
        return part_of(template)[0]
    if isinstance(template, _FirstCall):
        return made(template, template.__wrapped__,
                    lambda fn: _FirstCall(fn, template._signature, template._parallel, register=False))[0]
    changes, left_out, cut = walk(template)       # a function built per call (a closed loop): not kept
    return copy_of(template, changes, left_out, cut) if left_out else template
