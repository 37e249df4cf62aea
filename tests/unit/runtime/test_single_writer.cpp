// unit.runtime.single_writer: the check that a topic of the run has at most one writer.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "heli/runtime/single_writer.hpp"

namespace heli::runtime {
namespace {

void match(dds::ReaderCounters& c, const std::vector<std::string>& guids) {
  for (const std::string& g : guids) c.writer_matched(g, true);
  c.matched.store(static_cast<std::int32_t>(guids.size()));
}

TEST(SingleWriter, OneWriterPerTopicIsNoFinding) {
  // GIVEN two topics with one matched writer each and one with none
  dds::ReaderCounters a, b, none;
  match(a, {"01.0f.aa|0.0.1.3"});
  match(b, {"01.0f.bb|0.0.2.3"});
  const std::vector<SingleWriterTopic> topics = {{"heli/a", &a}, {"heli/b", &b}, {"heli/c", &none}};
  // WHEN checked THEN nothing is found and nothing described
  EXPECT_FALSE(has_second_writer(topics));
  EXPECT_EQ(describe_second_writers(topics), "");
}

TEST(SingleWriter, ASecondWriterIsFoundAndNamedWithItsTopic) {
  // GIVEN a topic with two matched writers next to one with a single writer
  dds::ReaderCounters one, two;
  match(one, {"01.0f.aa|0.0.1.3"});
  match(two, {"01.0f.bb|0.0.2.3", "01.0f.cc|0.0.2.3"});
  const std::vector<SingleWriterTopic> topics = {{"heli/one", &one}, {"heli/two", &two}};
  // WHEN checked
  const std::string what = describe_second_writers(topics);
  // THEN it is found, and only the topic with two writers is named, with both GUIDs
  EXPECT_TRUE(has_second_writer(topics));
  EXPECT_EQ(what, "heli/two: 2 writers (01.0f.bb|0.0.2.3, 01.0f.cc|0.0.2.3)");
}

TEST(SingleWriter, AWriterThatLeftIsNoLongerCounted) {
  // GIVEN a topic that had two writers, one of which unmatched (a stale process stopped)
  dds::ReaderCounters c;
  match(c, {"01.0f.aa|0.0.1.3", "01.0f.bb|0.0.1.3"});
  c.writer_matched("01.0f.bb|0.0.1.3", false);
  c.matched.store(1);
  const std::vector<SingleWriterTopic> topics = {{"heli/t", &c}};
  // WHEN checked THEN there is no second writer any more
  EXPECT_FALSE(has_second_writer(topics));
  EXPECT_EQ(describe_second_writers(topics), "");
}

}  // namespace
}  // namespace heli::runtime
