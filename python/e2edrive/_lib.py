"""Finds and loads libe2edrive.so and checks that its ABI is the one this package was written for."""
import ctypes
import os

ABI_VERSION = 2  # must equal E2E_ABI_VERSION in capi/include/e2e/e2e_base.h

_here = os.path.dirname(os.path.abspath(__file__))
_repo = os.path.normpath(os.path.join(_here, '..', '..'))
_lib = None
openmp_policy_defaulted = False  # OMP_WAIT_POLICY was set by _passive_openmp, not by the user


def _candidates():
    env = os.environ.get('E2E_LIB_PATH')
    if env:
        yield env
        return
    yield os.path.join(_here, 'libe2edrive.so')
    for build in ('build', 'build-asan'):
        yield os.path.join(_repo, build, 'capi', 'libe2edrive.so')


def _tune_llvmpipe():
    """Mesa's llvmpipe bins a frame's triangles on the calling thread and shades them on its
    rasteriser threads; with twice as many of those as cores the shading keeps both cores busy
    while a thread waits (docs/RENDER.md). Only a default: a user's LP_NUM_THREADS wins, and
    llvmpipe's output does not depend on its thread count."""
    os.environ.setdefault('LP_NUM_THREADS', str(2 * (os.cpu_count() or 1)))


def _passive_openmp():
    """OpenMP's threads (libgomp) wait between parallel regions by spinning for about 300,000
    rounds before they sleep. On a machine that is never idle a spinning thread burns the time
    slice another thread of ours needs: with one core busy elsewhere, VecEnv(4) stepped 7x
    slower spinning than sleeping (docs/BENCHMARKS.md, `./e2e bench vecenv --load 1`), while
    our regions are long enough (a layer of a batch, a world step) that waking a sleeping
    thread costs little. libgomp reads the policy once, when it is loaded, so it is set here,
    before the library is; a user's OMP_WAIT_POLICY or GOMP_SPINCOUNT wins."""
    global openmp_policy_defaulted
    if 'GOMP_SPINCOUNT' not in os.environ and 'OMP_WAIT_POLICY' not in os.environ:
        os.environ['OMP_WAIT_POLICY'] = 'passive'
        openmp_policy_defaulted = True


def load():
    """The loaded library (once per process). Raises OSError naming the paths it tried, or
    ImportError when the library's ABI version differs from this package's."""
    global _lib
    if _lib is not None:
        return _lib
    _tune_llvmpipe()
    _passive_openmp()
    tried = []
    for path in _candidates():
        tried.append(path)
        if os.path.exists(path):
            lib = ctypes.CDLL(path)
            break
    else:
        raise OSError('libe2edrive.so not found (tried: %s); build it with ./e2e setup or set '
                      'E2E_LIB_PATH' % ', '.join(tried))
    lib.e2e_abi_version.restype = ctypes.c_uint32
    lib.e2e_abi_version.argtypes = []
    found = lib.e2e_abi_version()
    if found != ABI_VERSION:
        raise ImportError('%s has ABI version %d, this e2edrive package needs %d: rebuild the '
                          'library or use the matching package' % (path, found, ABI_VERSION))
    from . import _capi
    _capi.declare(lib)
    _lib = lib
    return lib
