"""e2edrive: end-to-end learning of urban driving on one fast C++ engine.

The engine lives in libe2edrive.so; this package is a thin ctypes layer over its C ABI."""
from ._lib import load as _load
from .errors import E2EError

__all__ = ['E2EError', 'version']


def version():
    """The engine's version string, e.g. '0.1.0'."""
    return _load().e2e_version_string().decode()
