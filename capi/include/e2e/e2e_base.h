/* Versions, status codes, errors and progress: the part of the ABI every object uses. */
#ifndef E2E_E2E_BASE_H
#define E2E_E2E_BASE_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#define E2E_API __declspec(dllexport)
#else
#define E2E_API __attribute__((visibility("default")))
#endif

/* The ABI 1 names that ABI 2 renamed (one prefix per object, one verb per meaning) stay exported,
 * as aliases of the new names, for the whole of ABI 2; compilers warn where they are used. */
#if defined(__GNUC__) || defined(__clang__)
#define E2E_DEPRECATED(new_name) __attribute__((deprecated("renamed " #new_name " in ABI 2")))
#else
#define E2E_DEPRECATED(new_name)
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define E2E_VERSION_MAJOR 0
#define E2E_VERSION_MINOR 2
#define E2E_VERSION_PATCH 0
/* Bumped on any change that breaks binary compatibility; front ends refuse a different one. */
#define E2E_ABI_VERSION 2

/* Structs carry their size (struct_size, first) and only ever grow at the end, so that a caller
 * built against older headers keeps working:
 * - parameter structs: the library reads the caller's struct_size bytes and takes its defaults for
 *   the rest (fill them with e2e_*_default_params, whose _sized twin takes the caller's size);
 * - result and info structs: the caller sets struct_size; the library writes that many bytes at
 *   most and leaves struct_size as the caller set it, so the struct can be reused;
 * - arrays of structs: every element carries the same struct_size, which is also their stride;
 * - a struct_size larger than this library's is E2E_ERR_ABI_MISMATCH. */

/* Handles (e2e_world_t, e2e_map_t, e2e_route_t, e2e_route_follower_t, e2e_eval_t, e2e_model_t,
 * e2e_dataset_t) are made by their _create or _load (routes by e2e_route_plan / _default /
 * _random, evaluations by e2e_eval_run) and freed by their _destroy; destroying NULL is a no-op.
 * A handle's lifetime is the caller's responsibility: using a handle after its _destroy,
 * destroying it twice, or passing a pointer this library did not return is the caller's error.
 * - Builds with the CMake option E2E_CHECK_HANDLES (on by default for Debug and for the sanitizer
 *   build, E2E_SANITIZE) keep a registry of live handles: such a call is E2E_ERR_INVALID_ARG with
 *   a message naming the function, the argument and the type ("e2e_world_destroy: world 0x...
 *   is not a live e2e_world_t (destroyed already, or not made by this library)"), and nothing is
 *   touched or freed. Handles of different objects are still used from several threads at once.
 *   A stale handle whose address the allocator has since given to a new object of the same type
 *   cannot be told from that object.
 * - Release builds do not check (no call pays for it): there, as in MuJoCo and Box2D, such a call
 *   is undefined behaviour. */

typedef enum e2e_status {
  E2E_OK = 0,
  E2E_ERR_INVALID_ARG = -1,
  E2E_ERR_IO = -2,
  E2E_ERR_FORMAT = -3,
  E2E_ERR_BUFFER_TOO_SMALL = -4,
  E2E_ERR_BAD_STATE = -5,
  E2E_ERR_ABI_MISMATCH = -6,
  E2E_ERR_RENDER = -7,
  E2E_ERR_OUT_OF_MEMORY = -8,
  E2E_ERR_INTERNAL = -9
} e2e_status_t;

/* "E2E_OK", "E2E_ERR_FORMAT", ...; "E2E_ERR_UNKNOWN" for a value that is not a status. */
E2E_API const char* e2e_status_string(e2e_status_t status);

/* What went wrong in the last failed call on this thread ("" after a successful one). Valid until
 * the next e2e_ call on the same thread. */
E2E_API const char* e2e_last_error(void);

/* Every buffer a call fills (text, arrays of values or structs, pixels) follows one size-query
 * rule: the size it needs goes to its needed / n_out pointer (text counts its NUL); a NULL buffer
 * is a pure query (E2E_OK); a short one is E2E_ERR_BUFFER_TOO_SMALL and nothing is written to it. A
 * job that returns text (e2e_prepare_run, e2e_data_stats) does its work once whatever the buffer.
 *
 * Every job returns its whole result one way: as JSON text kept as this thread's last result,
 * which e2e_last_result copies out (same convention) until the next job on this thread (a failed
 * job leaves it empty). The jobs: e2e_collect_run, e2e_prepare_run, e2e_data_stats,
 * e2e_train_run, e2e_test_loss_run and e2e_eval_run (its {"runs", "summary"}, as `./e2e evaluate
 * --json` prints it). The typed out-parameters (a result struct, an e2e_eval_t for the getters
 * and drawing, a text buffer) carry the same figures; a caller whose text buffer was short reads
 * the text there instead of running the job again. */
E2E_API e2e_status_t e2e_last_result(char* buf, size_t cap, size_t* needed);

E2E_API const char* e2e_version_string(void);
E2E_API uint32_t e2e_abi_version(void);

/* Progress of long work. Returned by value into the callback; valid only during the call. */
typedef struct e2e_progress {
  uint32_t struct_size;
  const char* stage; /* "collect", "train", "evaluate", ... */
  uint64_t done;     /* units finished */
  uint64_t total;    /* units planned, 0 when unknown */
  double elapsed_s;
  const char* message; /* optional detail, never NULL */
} e2e_progress_t;

/* Return non-zero to cancel; the call then ends with E2E_ERR_BAD_STATE ("cancelled"). */
typedef int (*e2e_progress_fn)(void* user, const e2e_progress_t* progress);

#ifdef __cplusplus
}
#endif

#endif
