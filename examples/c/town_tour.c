/* A C99 program on e2edrive's C ABI alone: load a town, print its figures, plan its default
 * evaluation route and follow it point by point, printing each high-level command as it starts.
 *   build/examples/example_town_tour [town]      (town1, town2, gen:<seed> or a .xodr path) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "e2e/e2e.h"

static int fail(const char* what, e2e_status_t status) {
  fprintf(stderr, "%s: %s: %s\n", what, e2e_status_string(status), e2e_last_error());
  return 1;
}

int main(int argc, char** argv) {
  const char* town = argc > 1 ? argv[1] : "town2";
  static const char* names[] = {"follow lane", "left", "right", "straight"};
  e2e_map_t* map = NULL;
  e2e_route_t* route = NULL;
  e2e_route_follower_t* follower = NULL;
  e2e_map_info_t info;
  e2e_route_state_t state;
  double length = 0, *points = NULL;
  size_t n = 0, i;
  int last = -1, rc = 0;
  e2e_status_t s;

  if ((s = e2e_map_load(town, &map)) != E2E_OK) return fail("load", s);
  info.struct_size = sizeof info;
  if ((s = e2e_map_get_info(map, &info)) != E2E_OK) {
    rc = fail("info", s);
    goto done;
  }
  printf("%s: %u roads, %u junctions, %u driving lanes (%.0f m), %u lights, %u speed signs\n", town,
         info.roads, info.junctions, info.driving_lanes, info.lane_length_m, info.traffic_lights,
         info.speed_signs);

  if ((s = e2e_route_default(map, &route)) != E2E_OK) {
    rc = fail("route", s);
    goto done;
  }
  e2e_route_length(route, &length);
  printf("default route: %.0f m\n", length);
  /* Size query first, then the caller-owned buffer. */
  if ((s = e2e_route_polyline(route, 1.0, NULL, 0, &n)) != E2E_OK) {
    rc = fail("polyline", s);
    goto done;
  }
  points = malloc(2 * n * sizeof *points);
  if (!points) {
    rc = 1;
    goto done;
  }
  if ((s = e2e_route_polyline(route, 1.0, points, n, &n)) != E2E_OK) {
    rc = fail("polyline", s);
    goto done;
  }
  if ((s = e2e_route_follower_create(route, NULL, &follower)) != E2E_OK) {
    rc = fail("follower", s);
    goto done;
  }
  state.struct_size = sizeof state;
  for (i = 0; i + 1 < n; ++i) {
    const double* p = points + 2 * i;
    double dx = p[2] - p[0], dy = p[3] - p[1];
    double yaw = (dx == 0 && dy == 0) ? 0 : atan2(dy, dx);
    if ((s = e2e_route_follower_update(follower, p[0], p[1], yaw, &state)) != E2E_OK) {
      rc = fail("update", s);
      goto done;
    }
    if (state.command != last) {
      printf("%7.1f m  %s\n", state.progress_m, names[state.command]);
      last = state.command;
    }
  }
  printf("progress %.1f%%\n", 100.0 * state.progress);

done:
  free(points);
  e2e_route_follower_destroy(follower);
  e2e_route_destroy(route);
  e2e_map_destroy(map);
  return rc;
}
