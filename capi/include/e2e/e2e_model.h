/* Neural network models: create, predict, train, save, load. */
#ifndef E2E_E2E_MODEL_H
#define E2E_E2E_MODEL_H

#include "e2e/e2e_base.h"

#ifdef __cplusplus
extern "C" {
#endif

#ifdef __cplusplus
}
#endif

#endif
