"""The kernels' compilation: each part has one specialization, its declared signature; caches per dependency chain.

A part compiled once per caller's array layouts cost most of the cold compile (the engines' evaluation four
times, the thrust range three times: 525 s of compile events, 148 s after); a change to one aerodynamic
model recompiled every kernel because the cache folder was keyed by all the sources.
"""
from pathlib import Path

import pytest

from hsct_sim.core import compiled
from hsct_sim.sim.kernels import compile_all

PKG = compiled._PACKAGE


@pytest.fixture(scope="module")
def parts():
    # every kind's kernels, and the parallel builds of the Reference H's (the suite's set-up compiled those; the
    # other kinds' parallel builds call the same parts, and would cost ~28 s each to compile here)
    compile_all(parallel=False)
    compile_all(["refh"])
    for p in compiled.PARTS:          # the parts no kernel calls (helpers, inlined ones) compile here
        p.compile(None)
    return compiled.PARTS


def test_every_part_compiles_with_its_declared_signature_and_nothing_else(parts):
    assert len(parts) > 30
    for p in parts:
        assert len(p.overloads) == 1, (p.py_func.__qualname__, list(p.overloads))
        assert [str(t) for t in p.signatures[0]] == [str(t) for t in compiled.sigutils.normalize_signature(
            p.declared_signature)[0]]


@pytest.mark.parametrize("scenario", ["yaw_doublet", "rocket_boost"])
def test_a_vehicles_own_evaluation_is_the_one_of_every_kind_to_the_bit(parts, scenario):
    # The evaluation specialised for the vehicle's kinds (the others' functions stand-ins) is the template's.
    import numpy as np

    from hsct_sim.sim.scenario import load_scenario
    from hsct_sim.vehicle import model_kernel as K
    case = load_scenario(scenario)
    model = case.model
    kd, _, fdata, idata = model.kernel_data
    results = []
    for evaluate in (K.evaluate_aircraft, K.for_vehicle(K.evaluate_aircraft, idata)):
        xdot, out, m_total = np.zeros(model.n_states), np.zeros(int(idata[K.MH_N_OUTPUTS])), np.zeros((6, 6))
        counts, seen = kd.scratch(1)
        status = evaluate(np.array(case.x0, float), np.array(case.u0, float), np.zeros(3), np.zeros(3), fdata, idata,
                          model.dispersion[0], True, xdot, out, m_total, counts[0], seen[0], K.workspace(idata, 1)[0])
        results.append((status, xdot, out, m_total))
    assert results[1][0] == results[0][0] == 0
    for a, b in zip(results[0][1:], results[1][1:]):
        assert np.array_equal(a, b, equal_nan=True)
    assert np.any(results[0][1] != 0.0)


def test_a_part_whose_signature_does_not_fit_is_refused():
    @compiled.part("int64(float64)")
    def half(x):
        return x / 2.0                  # a float, not the int64 the signature says

    with pytest.raises(compiled.KernelCompileError, match="returns float64"):
        half(1.0)


def test_a_bound_call_checks_what_it_binds_once_and_computes_what_the_kernel_does():
    """bound_call skips numba's typing at each call, so the arrays it binds are checked when bound: a float32
    array (whose bytes the compiled function would read as float64) is refused naming its position; bound as
    declared, the call returns the kernel's result and updates the bound array in place."""
    import numba
    import numpy as np

    @numba.njit("float64(float64[::1], float64)")
    def scale_and_sum(values, factor):
        for i in range(values.size):
            values[i] *= factor
        return values.sum()

    with pytest.raises(TypeError, match="argument 0 is array\\(float32"):
        compiled.bound_call(scale_and_sum, np.ones(3, np.float32))
    values = np.array([1.0, 2.0, 3.0])
    call = compiled.bound_call(scale_and_sum, values)
    assert call(2.0) == 12.0 and values.tolist() == [2.0, 4.0, 6.0]
    assert call(0.5) == 6.0                       # the same array, updated by the first call

def _closure(path):
    seen, todo = set(), [path]
    while todo:
        p = todo.pop()
        if p not in seen:
            seen.add(p)
            todo.extend(compiled._imports(p))
    return {p.relative_to(PKG).as_posix() for p in seen}


def test_a_kernels_cache_follows_its_own_dependency_chain_only():
    model = _closure(PKG / "vehicle" / "model_kernel.py")
    assert {"vehicle/aero/refh.py", "vehicle/propulsion/kernels.py", "core/atmosphere.py"} <= model
    # A change to an aerodynamic model leaves the atmosphere, the Earth, the engines and turbulence cached.
    for leaf in ("core/atmosphere.py", "core/earth.py", "vehicle/propulsion/kernels.py", "core/turbulence.py"):
        assert "vehicle/aero/refh.py" not in _closure(PKG / leaf), leaf
    assert "sim/fixed_step.py" not in model


def test_the_cache_folder_names_module_and_chain_not_the_checkout():
    from hsct_sim.core import atmosphere
    locator = compiled._PackageCacheLocator(atmosphere.atmosphere_point.py_func, atmosphere.__file__)
    digest = compiled.chain_digest(Path(atmosphere.__file__).resolve())
    assert locator.get_cache_path() == str(Path(compiled.CACHE_ROOT, "core", "atmosphere", digest))
    assert locator.get_source_stamp() == digest           # not the file's time: a fresh clone loads the cache


def test_a_run_loads_no_scipy_linalg_and_numba_still_finds_blas():
    # numba's set-up for its first kernel imported all of scipy.linalg for its BLAS check (0.6-1.0 s, about
    # half a warm start, measured with bench_startup.py); the run now loads only the module that check needs.
    import subprocess
    import sys
    code = ("import dataclasses, sys\n"
            "from hsct_sim.sim.scenario import load_scenario, run_scenario\n"
            "s = load_scenario('yaw_doublet')\n"
            "th = run_scenario(dataclasses.replace(s, duration_s=s.dt_s))\n"
            "import numba.np.arraymath as am\n"
            "print(len(th.time_s), 'scipy.linalg' in sys.modules, 'scipy.linalg.cython_blas' in sys.modules, "
            "am._HAVE_BLAS)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=900,
                         cwd=PKG.parent, check=True).stdout.split()
    assert out == ["2", "False", "True", "True"]


def _parsed_imports(path: Path) -> frozenset:
    """The oracle: the package files ``path`` imports, from Python's own parser."""
    import ast
    package = path.relative_to(PKG.parent).with_suffix("").parts[:-1]
    found = set()
    for node in ast.walk(ast.parse(path.read_bytes(), str(path))):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = list(package[:len(package) - node.level + 1]) if node.level else []
            root = ".".join(base + ([node.module] if node.module else []))
            names = [root] + [f"{root}.{alias.name}" for alias in node.names]
        else:
            continue
        for name in names:
            for prefix in range(1, name.count(".") + 2):
                file = compiled._module_file(".".join(name.split(".")[:prefix]))
                if file is not None:
                    found.add(file)
    found.discard(path)
    return frozenset(found)


def test_the_import_scan_finds_what_the_parser_finds_in_every_module():
    # The chains' imports are scanned, not parsed (parsing every module took a quarter of a warm start): the
    # scan must find every package import the parser finds, function-level and parenthesised ones included.
    files = sorted(PKG.rglob("*.py"))
    assert len(files) > 100
    for path in files:
        assert compiled._imports(path) == _parsed_imports(path), path
    assert compiled.import_statements("def f():\n    from ..core import (a,\n        b as c)  # x\nimport d.e, f\n") == [
        (2, "core", ["a", "b"]), (0, "", ["d.e", "f"])]
