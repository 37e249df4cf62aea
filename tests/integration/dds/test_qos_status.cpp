// integration.dds.qos_status: the DDS statuses the supervisor and the services count, produced
// for real by Fast DDS 2.9.1 through our Writer/Reader wrappers and their own listeners
// (domains 113-115, shm profile, one process). A silent loop writer must raise both the
// offered (writer) and the requested (reader) deadline miss; a reader asking for a tighter
// deadline than the writer offers must be refused on both sides; a heartbeat writer that stops
// must be seen as not alive (MANUAL_BY_TOPIC liveliness) and told it lost its liveliness.
//
// Nothing asserts on timing: each status is waited for with a generous safety timeout and only
// its count (>= 1, or == 0 where nothing may happen) is asserted.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include "dds_test.hpp"
#include "heartbeatPubSubTypes.h"
#include "heli/dds/conversions.hpp"
#include "heli/dds/endpoint.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/topics.hpp"
#include "plant_statePubSubTypes.h"

namespace heli::dds {
namespace {

using PlantWriter = Writer<msg::PlantState, msg::PlantStatePubSubType>;
using PlantReader = Reader<msg::PlantState, msg::PlantStatePubSubType>;
using BeatWriter = Writer<msg::Heartbeat, msg::HeartbeatPubSubType>;
using BeatReader = Reader<msg::Heartbeat, msg::HeartbeatPubSubType>;

// Safety nets only (see the header comment).
constexpr std::chrono::seconds kStatusTimeout{10};
constexpr std::chrono::milliseconds kPublishPeriod{1};
constexpr int kSamplesBeforeSilence = 50;
constexpr double kLoopDeadlineS = 0.005;  // deadline_for_rate(1 kHz), the loop topics' deadline

ParticipantOptions shm(int domain) {
  return test::participant_options("shm", domain);
}

bool wait_until(const std::function<bool()>& pred) {
  return test::wait_until(pred, kStatusTimeout);
}

TEST(QosStatus,
     GivenLoopWriterWithDeadline_WhenItFallsSilent_ThenOfferedAndRequestedMissesCounted) {
  // GIVEN a loop-stream writer and reader with the 5 ms deadline of a 1 kHz topic, matched
  Participant p(shm(113));
  PlantWriter w(p, kTopicPlantState, kQosLoopStream, kLoopDeadlineS);
  PlantReader r(p, kTopicPlantState, kQosLoopStream, kLoopDeadlineS);
  ASSERT_TRUE(wait_until([&] { return w.matched() > 0 && r.matched() > 0; }));
  // ... and samples flowing at 1 kHz (reader deadlines start with the first sample,
  // docs/fastdds-notes.md §3)
  msg::PlantState m;
  for (int i = 1; i <= kSamplesBeforeSilence; ++i) {
    stamp(m, static_cast<std::uint64_t>(i));
    w.write(m);
    std::this_thread::sleep_for(kPublishPeriod);
  }
  ASSERT_TRUE(wait_until([&] { return r.take_next(m) || r.taken() > 0; }));
  // WHEN the writer stops publishing
  // THEN both its own listener and the reader's count missed deadlines
  EXPECT_TRUE(wait_until([&] { return w.offered_deadline_missed() >= 1; }))
      << "offered " << w.offered_deadline_missed();
  EXPECT_TRUE(wait_until([&] { return r.requested_deadline_missed() >= 1; }))
      << "requested " << r.requested_deadline_missed();
  EXPECT_EQ(w.counters().incompatible_qos.load(), 0U);
}

TEST(QosStatus, GivenReaderAskingTighterDeadlineThanOffered_WhenDiscovered_ThenRefusedBothSides) {
  // GIVEN a writer offering 20 ms (a 100 Hz topic) and a reader requesting 5 ms
  Participant p(shm(114));
  PlantWriter w(p, kTopicPlantState, kQosLoopStream, deadline_for_rate(100.0));
  PlantReader r(p, kTopicPlantState, kQosLoopStream, kLoopDeadlineS);
  // WHEN they discover each other
  // THEN the match is refused (offered deadline must be <= requested) and counted on each side
  EXPECT_TRUE(wait_until([&] {
    return w.counters().incompatible_qos.load() >= 1 && r.counters().incompatible_qos.load() >= 1;
  })) << "writer "
      << w.counters().incompatible_qos.load() << ", reader "
      << r.counters().incompatible_qos.load();
  EXPECT_EQ(w.matched(), 0);
  EXPECT_EQ(r.matched(), 0);
}

TEST(QosStatus, GivenHeartbeatWriter_WhenItStopsWriting_ThenReaderSeesNotAliveAndWriterLostIt) {
  // GIVEN a heartbeat writer and reader (MANUAL_BY_TOPIC liveliness, profile "heartbeat")
  Participant p(shm(115));
  BeatWriter w(p, "heli/heartbeat/qos_status_test", kQosHeartbeat);
  BeatReader r(p, "heli/heartbeat/qos_status_test", kQosHeartbeat);
  ASSERT_TRUE(wait_until([&] { return w.matched() > 0 && r.matched() > 0; }));
  // ... alive: a few heartbeats written
  msg::Heartbeat h;
  for (int i = 1; i <= 5; ++i) {
    stamp(h, static_cast<std::uint64_t>(i));
    w.write(h);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(wait_until([&] { return r.alive_writers() >= 1; })) << "writer never seen alive";
  EXPECT_EQ(r.liveliness_not_alive(), 0U);
  // WHEN the writer stops writing (its process hung: the entity still exists)
  // THEN the lease expires: the reader counts the writer as not alive, the writer its loss
  EXPECT_TRUE(wait_until([&] { return r.liveliness_not_alive() >= 1; }));
  EXPECT_TRUE(wait_until([&] { return w.liveliness_lost() >= 1; }));
  EXPECT_EQ(r.alive_writers(), 0);
}

}  // namespace
}  // namespace heli::dds
