"""Handle: owns one opaque engine object and releases it exactly once (close(), `with`, or garbage
collection). Subclasses set _destroy to the name of the e2e_*_destroy function."""
import ctypes

from ._lib import load


class Handle:
    _destroy = None  # name of the C destroy function

    def __init__(self, ptr, keepalive=()):
        self._lib = load()
        self._ptr = ctypes.c_void_p(ptr) if not isinstance(ptr, ctypes.c_void_p) else ptr
        # Objects the C side refers to (callbacks, buffers) must live as long as the handle.
        self._keepalive = list(keepalive)

    @property
    def _as_parameter_(self):
        # A closed handle passes NULL: the engine answers E2E_ERR_INVALID_ARG ("... is NULL")
        # instead of touching freed memory. (ctypes would wrap an exception raised here.)
        return self._ptr

    @property
    def closed(self):
        return not self._ptr

    def close(self):
        if self._ptr:
            ptr, self._ptr = self._ptr, ctypes.c_void_p()
            getattr(self._lib, self._destroy)(ptr)
            self._keepalive.clear()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:  # interpreter shutdown may have torn down ctypes already
            pass
