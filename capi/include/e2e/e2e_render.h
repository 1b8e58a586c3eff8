/* Camera images of a world: the cameras ride on the ego and see the town, the traffic and the
 * lights under the episode's weather, rendered headlessly through EGL (docs/RENDER.md). A world
 * renders when its last reset had params.cameras 1 (the centre camera) or 3 (the paper's left,
 * centre and right cameras), of params.camera_width x camera_height pixels and camera_fov_deg.
 *
 * A frame is the cameras' images one after the other in rig order (left, center, right; or center
 * alone), each height x width x 3 uint8 RGB with row 0 at the top: count x height x width x 3
 * bytes. Frames are begun and finished in order, so that the rasteriser draws and reads back one
 * while the caller steps the simulation:
 *
 *   e2e_world_render_begin(w);              // the state now; issues the draws and the readback
 *   e2e_world_step_expert(w, NULL, NULL);   // overlaps with the rendering
 *   e2e_world_render_finish(w, buf, cap, NULL);   // waits, then copies the begun frame
 *
 * At most E2E_MAX_FRAMES_IN_FLIGHT frames may be begun and not finished; a reset drops them.
 * e2e_world_step_many renders every world's frame in its own thread (params.images).
 *
 * Errors: E2E_ERR_RENDER when no EGL context can be made (the message says what was tried and
 * what to install; E2E_EGL_DEVICE and E2E_EGL_PLATFORM choose the device), raised by the reset
 * that creates the renderer; E2E_ERR_BAD_STATE for a world without cameras or out-of-order frames.
 */
#ifndef E2E_E2E_RENDER_H
#define E2E_E2E_RENDER_H

#include "e2e/e2e_base.h"
#include "e2e/e2e_world.h"

#ifdef __cplusplus
extern "C" {
#endif

#define E2E_MAX_FRAMES_IN_FLIGHT 2

/* The frame layout of the world's cameras; any output may be NULL. */
E2E_API e2e_status_t e2e_world_camera_layout(const e2e_world_t* world, int32_t* count,
                                             int32_t* height, int32_t* width, size_t* frame_bytes);

/* Begins a frame of the world's state now. E2E_ERR_BAD_STATE when E2E_MAX_FRAMES_IN_FLIGHT frames
 * are already begun. */
E2E_API e2e_status_t e2e_world_render_begin(e2e_world_t* world);

/* Waits for the oldest begun frame and writes it into buf (cap bytes). *needed gets the frame's
 * size; buf NULL is a size query that leaves the frame in flight. */
E2E_API e2e_status_t e2e_world_render_finish(e2e_world_t* world, uint8_t* buf, size_t cap,
                                             size_t* needed);

/* How many frames are begun and not finished. */
E2E_API e2e_status_t e2e_world_render_frames_in_flight(const e2e_world_t* world, int32_t* out);

/* A picture for people, rendered at once: a camera behind and above the ego, looking down at it,
 * its body drawn. height x width x 3 bytes (width, height in 1..4096); buf NULL: size query.
 * Frames in flight are not disturbed. */
E2E_API e2e_status_t e2e_world_render_chase(e2e_world_t* world, int32_t width, int32_t height,
                                            uint8_t* buf, size_t cap, size_t* needed);

/* Pictures of a chosen place: with enabled non-zero, frames begun afterwards (and chase pictures)
 * show the ego, and carry its cameras, at (x, y) heading yaw (radians, 0 = east, + left) on the
 * ground, while the simulation keeps the ego where it is. enabled 0 turns it off; a reset too. */
E2E_API e2e_status_t e2e_world_set_render_pose(e2e_world_t* world, int32_t enabled, double x,
                                               double y, double yaw);

/* The EGL device and OpenGL renderer in use, e.g. "EGL device 0 (EGL_MESA_device_software):
 * llvmpipe (...), OpenGL 4.5 (Core Profile) Mesa ...". *needed gets its size with the NUL; buf
 * NULL is a size query. */
E2E_API e2e_status_t e2e_world_render_device(const e2e_world_t* world, char* buf, size_t cap,
                                             size_t* needed);

#ifdef __cplusplus
}
#endif

#endif
