"""e2edrive: end-to-end learning of urban driving on one fast C++ engine.

The engine lives in libe2edrive.so; this package is a thin ctypes layer over its C ABI."""
from ._lib import load as _load
from .errors import E2EError

__all__ = ['E2EError', 'version', 'World', 'Env', 'VecEnv', 'Model', 'Map', 'train', 'test_loss']

# Imported on first use: Env and VecEnv need numpy, `import e2edrive` alone does not.
_LAZY = {'World': ('.world', 'World'), 'Env': ('.env', 'Env'), 'VecEnv': ('.vec_env', 'VecEnv'),
         'Model': ('.model', 'Model'), 'Map': ('.map', 'Map'),
         'train': ('.train', 'train'), 'test_loss': ('.train', 'test_loss')}


def __getattr__(name):
    if name in _LAZY:
        import importlib
        module, attr = _LAZY[name]
        return getattr(importlib.import_module(module, __name__), attr)
    raise AttributeError('module %r has no attribute %r' % (__name__, name))


def nn_isa():
    """The instruction set the network kernels run on here: 'avx512', 'avx2' or 'portable'."""
    return _load().e2e_model_isa_name().decode()


def cpu_name():
    """The CPU's model name (Linux: /proc/cpuinfo), for benchmark reports."""
    try:
        with open('/proc/cpuinfo') as f:
            for line in f:
                if line.startswith('model name'):
                    return line.split(':', 1)[1].strip()
    except OSError:
        pass
    import platform
    return platform.processor() or 'unknown'


def version():
    """The engine's version string, e.g. '0.2.0'."""
    return _load().e2e_version_string().decode()
