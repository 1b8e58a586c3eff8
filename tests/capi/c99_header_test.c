/* Compiled as strict C99: the public header must be plain C, and the basic calls must work
 * through the shared library. */
#include <stdio.h>
#include <string.h>

#include "e2e/e2e.h"

int main(void) {
  if (e2e_abi_version() != E2E_ABI_VERSION) {
    fprintf(stderr, "ABI version %u, header says %u\n", e2e_abi_version(), E2E_ABI_VERSION);
    return 1;
  }
  if (strcmp(e2e_status_string(E2E_ERR_FORMAT), "E2E_ERR_FORMAT") != 0) return 1;
  if (strcmp(e2e_status_string((e2e_status_t)12345), "E2E_ERR_UNKNOWN") != 0) return 1;
  if (e2e_last_error() == NULL) return 1;
  printf("e2edrive %s, ABI %u\n", e2e_version_string(), e2e_abi_version());
  return 0;
}
