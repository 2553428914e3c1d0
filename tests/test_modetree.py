"""The compiled node loop's numba cache follows the kernel it compiles in (mmps.solvers.modetree)."""

from pathlib import Path

from numba.core.registry import CPUDispatcher

from mmps.solvers import modetree


def test_a_cache_built_against_another_kernel_is_flushed(monkeypatch):
    marker = Path(modetree.run._cache.cache_path) / "modetree.kernel-stamp"
    flushed = []
    kernels = [f for f in vars(modetree).values() if isinstance(f, CPUDispatcher)]
    for f in kernels:  # recorded, not done: a real flush would make the next process compile again
        monkeypatch.setattr(f._cache, "flush", lambda name=f.__name__: flushed.append(name))
    modetree._drop_stale_cache()  # the stamp matches (written at import): nothing flushed
    assert flushed == []
    marker.write_text("a kernel file of another content")
    modetree._drop_stale_cache()
    assert sorted(flushed) == sorted(f.__name__ for f in kernels) and "run" in flushed
    assert marker.read_text() != "a kernel file of another content"  # the current kernel's stamp again
