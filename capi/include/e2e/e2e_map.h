/* Road networks: loading, generating, querying, routes. */
#ifndef E2E_E2E_MAP_H
#define E2E_E2E_MAP_H

#include "e2e/e2e_base.h"

#ifdef __cplusplus
extern "C" {
#endif

#ifdef __cplusplus
}
#endif

#endif
