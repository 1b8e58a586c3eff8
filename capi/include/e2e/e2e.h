/* e2edrive C ABI. The only header a user includes; C99 and C++.
 * Rules (DESIGN.md): opaque handles, every function returns e2e_status_t, results through
 * out-parameters, parameter structs start with struct_size and come from e2e_<x>_default_params(),
 * bulk data goes into caller-owned buffers (pass NULL to learn the size).
 *
 * e2e_<x>_default_params(&p) is a macro over e2e_<x>_default_params_sized(&p, sizeof p): the
 * library writes only the caller's sizeof bytes, so a program built against older headers (a
 * shorter struct: fields are only ever appended) is never overrun by a newer library, and a
 * newer struct than the library knows is E2E_ERR_ABI_MISMATCH. The plain exported symbol
 * e2e_<x>_default_params (for FFI callers, e.g. Python's ctypes) writes the library's own size. */
#ifndef E2E_E2E_H
#define E2E_E2E_H

#include "e2e/e2e_base.h"
#include "e2e/e2e_map.h"
#include "e2e/e2e_model.h"
#include "e2e/e2e_train.h"
#include "e2e/e2e_world.h"
#include "e2e/e2e_data.h"
#include "e2e/e2e_render.h"
#include "e2e/e2e_eval.h"

#endif
