"""Finds and loads libe2edrive.so and checks that its ABI is the one this package was written for."""
import ctypes
import os

ABI_VERSION = 1  # must equal E2E_ABI_VERSION in capi/include/e2e/e2e_base.h

_here = os.path.dirname(os.path.abspath(__file__))
_repo = os.path.normpath(os.path.join(_here, '..', '..'))
_lib = None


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


def load():
    """The loaded library (once per process). Raises OSError naming the paths it tried, or
    ImportError when the library's ABI version differs from this package's."""
    global _lib
    if _lib is not None:
        return _lib
    _tune_llvmpipe()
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
