// build_connectivity: strongly-connected components of the drivable lane graph (Tarjan's
// algorithm, iterative so that long lane chains cannot overflow the stack).
#include <algorithm>

#include "core/map/road_network_data.hpp"

namespace e2e::map {

void build_connectivity(RoadNetwork::Data& d) {
  const std::size_t n = d.lanes.size();
  constexpr int kUnvisited = -1;
  std::vector<int> index(n, kUnvisited), low(n, 0);
  std::vector<bool> on_stack(n, false);
  std::vector<LaneId> stack;
  std::vector<std::vector<LaneId>> components;
  int counter = 0;
  struct Frame {
    LaneId lane;
    std::size_t next;
  };
  std::vector<Frame> calls;
  auto drivable = [&](LaneId id) { return d.lanes[static_cast<std::size_t>(id)].drivable; };
  for (std::size_t root = 0; root < n; ++root) {
    if (!d.lanes[root].drivable || index[root] != kUnvisited) continue;
    calls.push_back({static_cast<LaneId>(root), 0});
    index[root] = low[root] = counter++;
    stack.push_back(static_cast<LaneId>(root));
    on_stack[root] = true;
    while (!calls.empty()) {
      Frame& f = calls.back();
      const std::size_t v = static_cast<std::size_t>(f.lane);
      const std::vector<LaneId>& succ = d.lanes[v].successors;
      if (f.next < succ.size()) {
        const LaneId w = succ[f.next++];
        if (!drivable(w)) continue;
        const std::size_t wi = static_cast<std::size_t>(w);
        if (index[wi] == kUnvisited) {
          index[wi] = low[wi] = counter++;
          stack.push_back(w);
          on_stack[wi] = true;
          calls.push_back({w, 0});
        } else if (on_stack[wi]) {
          low[v] = std::min(low[v], index[wi]);
        }
        continue;
      }
      if (low[v] == index[v]) {
        std::vector<LaneId> comp;
        LaneId w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[static_cast<std::size_t>(w)] = false;
          comp.push_back(w);
        } while (w != f.lane);
        components.push_back(std::move(comp));
      }
      calls.pop_back();
      if (!calls.empty()) {
        const std::size_t parent = static_cast<std::size_t>(calls.back().lane);
        low[parent] = std::min(low[parent], low[v]);
      }
    }
  }
  Connectivity& c = d.connectivity;
  c.components = static_cast<int>(components.size());
  std::size_t main = 0;
  for (std::size_t i = 1; i < components.size(); ++i)
    if (components[i].size() > components[main].size()) main = i;
  for (std::size_t i = 0; i < components.size(); ++i) {
    std::vector<LaneId>& target = i == main ? c.main : c.outside_main;
    target.insert(target.end(), components[i].begin(), components[i].end());
  }
  std::sort(c.main.begin(), c.main.end());
  std::sort(c.outside_main.begin(), c.outside_main.end());
}

}  // namespace e2e::map
