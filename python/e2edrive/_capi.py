"""Every C function of capi/include/e2e/*.h, declared once (argtypes/restype), with its C
declaration beside it. Sections follow the headers: base, map, model."""
import ctypes as C

c_status = C.c_int
c_progress_fn = None  # set in declare(); CFUNCTYPE of the progress callback


class Progress(C.Structure):
    # typedef struct e2e_progress {...} e2e_progress_t;
    _fields_ = [('struct_size', C.c_uint32), ('stage', C.c_char_p), ('done', C.c_uint64),
                ('total', C.c_uint64), ('elapsed_s', C.c_double), ('message', C.c_char_p)]


# int (*e2e_progress_fn)(void* user, const e2e_progress_t* progress);
PROGRESS_FN = C.CFUNCTYPE(C.c_int, C.c_void_p, C.POINTER(Progress))


def _fn(lib, name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)


def declare(lib):
    # ---- base (e2e_base.h) ----
    _fn(lib, 'e2e_status_string', C.c_char_p, C.c_int)  # const char* e2e_status_string(e2e_status_t);
    _fn(lib, 'e2e_last_error', C.c_char_p)              # const char* e2e_last_error(void);
    _fn(lib, 'e2e_version_string', C.c_char_p)          # const char* e2e_version_string(void);
    _fn(lib, 'e2e_abi_version', C.c_uint32)             # uint32_t e2e_abi_version(void);
    # ---- map (e2e_map.h) ----
    _declare_map(lib)
    # ---- model (e2e_model.h) ----
    _declare_model(lib)


def _declare_map(lib):
    pass


def _declare_model(lib):
    pass
