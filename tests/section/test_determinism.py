"""Same input, same area on every machine of this class (benchmarks/determinism.py).

Each configuration runs the tracer in a fresh process with another OpenBLAS kernel
family, thread count, or numpy without AVX-512 paths; the areas of 30 robustness cases
(flat faces, z-extent ends, study designs, library robots) must agree to 1e-12.
"""

from cdpr_design.testing import determinism


def test_areas_agree_across_blas_kernels_threads_and_simd():
    configs = (
        ("1", None, None),
        ("2", "Sandybridge", None),
        ("1", "Nehalem", "X86_V4 AVX512_ICL AVX512_SPR"),
    )
    worst, bad = determinism.compare(30, seed=5, configs=configs)
    assert not bad, f"largest relative difference {worst:.3g}: {bad[:3]}"
