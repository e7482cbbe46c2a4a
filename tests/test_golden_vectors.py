"""The model reproduces the golden derivative vectors of tests/data/golden_vectors.npz to 1e-12 relative.

The vectors (see tests/golden_vectors.py for the cases) were written by the
NumPy implementation; every implementation of the model that follows must give
the same state derivatives and outputs, for every vehicle and every flag
combination that changes a code path.  Relative to each quantity's largest
magnitude in its case, so a value that happens to be near zero does not
demand more than the others.
"""
import re

import numpy as np
import pytest
from golden_vectors import PATH, build_model, case_key, cases, evaluate

RTOL = 1e-12
GOLDEN = np.load(PATH)
CASES = cases()


def test_golden_file_holds_every_case():
    assert [str(GOLDEN[f"{i}/key"]) for i in range(len(CASES))] == [case_key(c) for c in CASES]
    assert {k.split("/")[0] for k in GOLDEN.files} == {str(i) for i in range(len(CASES))}


def _assert_close(actual, expected, names, what):
    scale = np.max(np.abs(expected), axis=0, keepdims=True)
    err = np.abs(actual - expected)
    bad = err > RTOL * np.maximum(np.abs(expected), scale)
    assert not bad.any(), f"{what}: {[names[j] for j in np.unique(np.nonzero(bad)[1])]} differ, " \
                          f"worst relative {np.max(err / np.maximum(scale, 1e-300)):.3g}"


@pytest.mark.parametrize("i", range(len(CASES)), ids=[case_key(c) for c in CASES])
def test_model_reproduces_golden_vectors(i):
    model = build_model(CASES[i])
    g = {k.split("/", 1)[1]: GOLDEN[k] for k in GOLDEN.files if k.startswith(f"{i}/")}
    xdot, names, outputs = evaluate(model, g["x"], g["u"], g.get("wind"), g.get("gust"))
    golden = [str(n) for n in g["output_names"]]
    # Every golden output is still there; the only outputs added since are the engines' thrust ranges.
    added = set(names) - set(golden)
    assert set(golden) <= set(names) and all(re.fullmatch(r"(max|min)_thrust\d+_lbf", n) for n in added), added
    _assert_close(xdot, g["xdot"], model.state_names, "xdot")
    _assert_close(outputs[:, [names.index(n) for n in golden]], g["outputs"], golden, "outputs")
    np.testing.assert_array_equal(np.isfinite(xdot), True)
