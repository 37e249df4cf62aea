#include "heli/runtime/single_writer.hpp"

namespace heli::runtime {

bool has_second_writer(const std::vector<SingleWriterTopic>& topics) noexcept {
  for (const SingleWriterTopic& t : topics) {
    if (t.counters->matched.load() > 1) return true;
  }
  return false;
}

std::string describe_second_writers(const std::vector<SingleWriterTopic>& topics) {
  std::string all;
  for (const SingleWriterTopic& t : topics) {
    const std::int32_t n = t.counters->matched.load();
    if (n <= 1) continue;
    all += (all.empty() ? "" : "; ") + std::string(t.topic) + ": " + std::to_string(n) +
           " writers (" + t.counters->matched_writers() + ")";
  }
  return all;
}

}  // namespace heli::runtime
