"""Issue 23: the compiled closed loop of a law is cached on disk (it was built again in every process: 7.5 s of the
baseline FCS's first closed-loop run), and a change to the law's file is flown, never the loop compiled before it.

numba keys a function whose closure holds compiled functions by the closure's pickle, in which a dispatcher carries
a uuid new in each process: the loop never loaded what another process compiled.  It is now keyed by what the
law's functions compile from (hsct_sim.core.compiled.source_digest).

Found on the way: a law file's functions with cache=True failed their second process (ModuleNotFoundError:
'<dynamic>', measured on 3ce0095): load_law executed the file as a module absent from sys.modules, under a name
from Python's per-process string hash, and numba's cache imports a function's module by name to load it.
"""
from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import numba
import numpy as np
import pytest

from hsct_sim.core.compiled import keyed_jit, source_digest

LAW = textwrap.dedent('''
    import numba
    import numpy as np
    from hsct_sim.control.interface import CompiledLaw

    OFFSET_DEG = {offset}

    @numba.njit(cache=True)
    def init(t, y, u, params, state):
        state[0] = u[0]

    @numba.njit(cache=True)
    def step(t, y, params, state, cmd):
        cmd[0] = state[0] + OFFSET_DEG

    def law(setup):
        return CompiledLaw("offset_elevator", ("q_rps",), ("DELEV",), ("u0",), init, step)
''')

FLY = textwrap.dedent('''
    import json, sys
    from hsct_sim import load_scenario, simulate
    from hsct_sim.control.interface import load_law
    from hsct_sim.sim import closed_loop
    sc = load_scenario("yaw_doublet")
    law = load_law(sys.argv[1] + ":law", sc.law_setup())
    th = simulate(sc.model, sc.x0, sc.schedule(), 0.25, sc.dt_s, sc.method, controller=law)
    (kernel,) = closed_loop._BUILT.values()
    print(json.dumps({"delev": th["DELEV"][:-1, 0].tolist(), "u0": float(sc.u0[sc.model.input_index("DELEV")]),
                      "hits": sum(kernel.stats.cache_hits.values()), "theta": th.states[-1, 0].tolist()}))
''')


def _fly(law_file) -> dict:
    proc = subprocess.run([sys.executable, "-c", FLY, str(law_file)], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.splitlines()[-1])


@pytest.mark.slow
def test_the_loop_loads_in_another_process_and_a_changed_law_is_flown(tmp_path):
    law_file = tmp_path / "offset_law.py"
    law_file.write_text(LAW.format(offset=0.5))
    first = _fly(law_file)
    again = _fly(law_file)
    assert again["hits"] == 1                                         # loaded, not compiled again
    assert again["delev"] == first["delev"] and again["theta"] == first["theta"]      # the same run, to the bit
    assert first["delev"] == [first["u0"] + 0.5] * len(first["delev"])
    law_file.write_text(LAW.format(offset=1.5))                      # the same functions, another constant
    changed = _fly(law_file)
    assert changed["hits"] == 0 and changed["delev"] == [first["u0"] + 1.5] * len(first["delev"])


def test_a_law_numba_does_not_cache_gives_no_key():
    @numba.njit
    def uncached(x):
        return x

    @numba.njit(cache=True)
    def cached(x):
        return x

    assert source_digest(uncached) is None and source_digest(len) is None
    assert source_digest(cached) is not None and len(source_digest(cached)) == 16


def test_the_key_follows_the_closure_and_a_loop_without_one_is_not_on_disk():
    def make(k):
        def f(x):
            return x + k
        return f

    def digest(fn):
        d = numba.njit(cache=True)(fn)
        return source_digest(d)

    assert digest(make(1.0)) == digest(make(1.0)) != digest(make(2.0))
    assert digest(make(np.array([1.0, 2.0]))) == digest(make(np.array([1.0, 2.0]))) != digest(make(np.array([1.0, 3.0])))
    assert digest(make(object())) is None               # a closure holding what the digest cannot read
    assert type(keyed_jit(make(1.0), None)._cache).__name__ == "NullCache"
    assert type(keyed_jit(make(1.0), "k")._cache).__name__ == "_KeyedCache"
    # A key's own index file: two keys saved at once in one index can leave one naming the other's code.
    def index(key):
        return keyed_jit(make(1.0), key)._cache._cache_file._index_path
    assert index("k") != index("j")
