"""Every job of the C ABI (collect, prepare, data stats, train, test_loss, evaluation) keeps its
whole result as JSON, the thread's last result (e2e_base.h): one way to read any job's result."""
import ctypes as C
import json

from ._lib import load
from .errors import check


def last_result():
    """The last job's result on this thread, parsed (a dict)."""
    lib = load()
    needed = C.c_size_t()
    check(lib.e2e_last_result(None, 0, C.byref(needed)))
    buf = C.create_string_buffer(needed.value)
    check(lib.e2e_last_result(buf, len(buf), C.byref(needed)))
    text = buf.value.decode()
    if not text:
        raise RuntimeError('no job result on this thread (the last job failed or none ran)')
    return json.loads(text)
