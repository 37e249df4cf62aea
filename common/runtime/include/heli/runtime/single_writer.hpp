#pragma once
// One writer per topic in a run. Every loop and lifecycle topic has exactly one writing process
// in the run's partition; a second one is a stale process, a second run started with the same
// run id or, with --security off, anybody on the domain. Its samples would interleave with the
// real ones, so a process that reads such a topic stops instead of flying on them.
#include <string>
#include <vector>

#include "heli/dds/endpoint.hpp"

namespace heli::runtime {

/// A topic a process reads whose writer must be unique in the run.
struct SingleWriterTopic {
  const char* topic;                    ///< DDS topic name, e.g. "heli/plant_state"
  const dds::ReaderCounters* counters;  ///< the reader's counters (matched writers)
};

/// True when a topic has more than one matched writer. Atomics only: fit for the loop.
bool has_second_writer(const std::vector<SingleWriterTopic>& topics) noexcept;

/// Each topic with more than one writer, "; "-separated, e.g.
/// "heli/plant_state: 2 writers (GUID, GUID)"; "" when there is none. Allocates (call it only
/// once has_second_writer() said so).
std::string describe_second_writers(const std::vector<SingleWriterTopic>& topics);

}  // namespace heli::runtime
