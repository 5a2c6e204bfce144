"""Same input, same area: the tracer under other BLAS kernels, thread counts and SIMD paths.

Another machine of this class differs from this one in the BLAS/LAPACK kernels numpy's
OpenBLAS picks for its CPU (``det``, ``lstsq``, ``eigvals``, ``@`` round differently), in
the SIMD paths of numpy's own functions (``exp``, ``log``, ``arctan2``, ``power`` differ
without AVX-512) and in the thread count.  ``OPENBLAS_CORETYPE`` forces a kernel family and
``NPY_DISABLE_CPU_FEATURES`` switches SIMD paths off, so each configuration stands for
another machine.  :func:`compare` traces the robustness harness's cases
(:func:`cdpr_design.testing.cases.cases`) in a fresh process per configuration
(``python -m cdpr_design.testing.determinism CASES.pickle`` prints their areas as JSON).
"""

from __future__ import annotations

import json
import os
import pickle
import subprocess
import sys
import tempfile

__all__ = ["CONFIGS", "REL", "areas", "run_config", "compare"]

#: (threads, OpenBLAS core type, numpy SIMD features disabled): this machine's default,
#: 2 threads, three older BLAS kernel families, and numpy without AVX-512 (an AVX2 CPU).
CONFIGS = (
    ("1", None, None),
    ("2", None, None),
    ("1", "Haswell", None),
    ("1", "Sandybridge", None),
    ("1", "Nehalem", None),
    ("1", None, "X86_V4 AVX512_ICL AVX512_SPR"),
)
#: Largest relative area difference between configurations (of the bounds' area for empty
#: or tiny cross-sections).
REL = 1e-12


def areas(path: str) -> list[tuple[float, float]]:
    """(area [m^2], bounds area [m^2]) of the pickled cases, traced in this process."""
    from cdpr_design import rpy, trace_slice

    with open(path, "rb") as fh:
        cases = pickle.load(fh)
    out = []
    for c in cases:
        s = trace_slice(c.robot, c.z, rpy(*c.rpy), exhaustive=True)
        b = s.bounds
        out.append((s.area, (b[1] - b[0]) * (b[3] - b[2])))
    return out


def run_config(config, path: str) -> list:
    """:func:`areas` of the pickled cases in a fresh
    process under ``config`` (see :data:`CONFIGS`)."""
    threads, core, disabled = config
    env = dict(os.environ, OPENBLAS_NUM_THREADS=threads, OMP_NUM_THREADS=threads)
    for key, value in (("OPENBLAS_CORETYPE", core), ("NPY_DISABLE_CPU_FEATURES", disabled)):
        env.pop(key, None)
        if value:
            env[key] = value
    cmd = [sys.executable, "-m", "cdpr_design.testing.determinism", path]
    done = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


def compare(n: int, seed: int, configs=CONFIGS) -> tuple[float, list]:
    """Largest relative area difference over the configurations, and the cases beyond :data:`REL`.

    Parameters
    ----------
    n, seed : int
        The cases: :func:`cdpr_design.testing.cases.cases` ``(n, seed)``.
    configs : sequence of (str, str or None, str or None)
        See :data:`CONFIGS`.

    Returns
    -------
    (float, list of (int, list of float))
        The largest difference, and (case index, areas per configuration) beyond REL.
    """
    from .cases import cases

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "cases.pickle")
        with open(path, "wb") as fh:
            pickle.dump(cases(n, seed), fh)
        results = [run_config(c, path) for c in configs]
    worst, bad = 0.0, []
    for k in range(len(results[0])):
        vals = [r[k][0] for r in results]
        scale = max(max(abs(v) for v in vals), REL * results[0][k][1])
        diff = (max(vals) - min(vals)) / scale if scale > 0 else 0.0
        worst = max(worst, diff)
        if diff > REL:
            bad.append((k, vals))
    return worst, bad


if __name__ == "__main__":
    print(json.dumps(areas(sys.argv[1])))
