#pragma once
// Faults that real maps carry and that other loaders (libOpenDRIVE, esmini) read past: a lane
// link that names a lane the linked lane section or road does not have, and an id repeated among
// one road's signals or among its objects. check_document finds them (and refuses them unless it
// is given a list to put them in); repair_document mends the document the way those loaders read
// it and says what it did, one warning per fault. Everything else stays an error.
#include <cstddef>
#include <string>
#include <vector>

#include "core/map/odr_model.hpp"

namespace e2e::map {

struct ToleratedFault {
  enum class Kind {
    kLaneLink,          // a <lane>'s <predecessor> or <successor>: the link is dropped
    kJunctionLaneLink,  // a junction's <laneLink>: dropped
    kRepeatedSignal,    // a <signal> with the id of an earlier one of its road: dropped
    kRepeatedObject,    // an <object> with the id of an earlier one of its road: dropped
  };
  Kind kind = Kind::kLaneLink;
  std::size_t road = 0;        // kLaneLink, kRepeated*: index into doc.roads
  std::size_t section = 0;     // kLaneLink: the lane's section
  int lane = 0;                // kLaneLink: the lane's OpenDRIVE id
  bool predecessor = false;    // kLaneLink: its <predecessor> (else its <successor>)
  std::size_t junction = 0;    // kJunctionLaneLink: index into doc.junctions
  std::size_t connection = 0;  // kJunctionLaneLink: index into its connections
  std::size_t index = 0;       // the <laneLink>, <signal> or <object> in its list
  // "<source>[:<line>]: <what is wrong>": the error strict loading gives for it.
  std::string message;
};

// Applies the repair of every fault to `doc` (which check_document filled `faults` from) and
// returns one warning per fault, its message followed by what was done. Error(kFormat) when the
// lane links it drops were the last ones of every driving lane: nothing would be drivable from one
// lane into another, which no repair can make useful.
std::vector<std::string> repair_document(odr::Document& doc,
                                         const std::vector<ToleratedFault>& faults,
                                         const std::string& source_name);

}  // namespace e2e::map
