// libFuzzer target: any byte string through the OpenDRIVE loader and, when it loads, through the
// whole RoadNetwork construction and a few queries. The only acceptable failure is e2e::Error;
// anything else (a crash, a sanitizer report, another exception, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/base/error.hpp"
#include "core/map/opendrive_loader.hpp"
#include "core/map/road_network.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace e2e::map;
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  try {
    RoadNetwork net(parse_opendrive(xml, "fuzz.xodr"), "fuzz.xodr");
    const NetworkStats& st = net.stats();
    // Probe the corners and the middle of the town, and every lane's midpoint.
    const double xs[] = {st.bounds.min_x, (st.bounds.min_x + st.bounds.max_x) / 2, st.bounds.max_x};
    const double ys[] = {st.bounds.min_y, (st.bounds.min_y + st.bounds.max_y) / 2, st.bounds.max_y};
    for (double x : xs)
      for (double y : ys) {
        net.locate(x, y, 0.5);
        net.locate(x, y, LaneSet::kAll);
        net.junction_at(x, y);
      }
    for (const Lane& lane : net.lanes()) {
      const LanePoint p = net.lane_point(lane.id, lane.length / 2);
      net.locate(p.center.x, p.center.y, p.heading);
      net.lane_point_at_s(lane.id, (lane.s_begin + lane.s_end) / 2);
      net.speed_limit_kmh(lane.id, lane.length / 2);
      net.road_s(lane.id, lane.length);
    }
  } catch (const e2e::Error&) {
  }
  return 0;
}
