/* e2edrive C ABI. The only header a user includes; C99 and C++.
 * Rules (DESIGN.md): opaque handles, every function returns e2e_status_t, results through
 * out-parameters, parameter structs start with struct_size and come from e2e_<x>_default_params(),
 * bulk data goes into caller-owned buffers (pass NULL to learn the size). */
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
