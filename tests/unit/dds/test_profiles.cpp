// unit.dds.profiles: deploy/dds/profiles.xml parses, every named profile exists with the QoS it
// documents, and the Participant refuses unknown profiles with the name in the message.
// Domain ids used here: 101 (default of these tests), 102 (HELI_DOMAIN_ID override).
#include <fastrtps/utils/IPLocator.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "error_message.hpp"
#include "heli/dds/endpoint.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/topics.hpp"
#include "plant_statePubSubTypes.h"

namespace heli::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

const std::string kProfilesFile = std::string(HELI_DEPLOY_DIR) + "/dds/profiles.xml";
constexpr int kDomain = 101;
constexpr int kEnvDomain = 102;

ParticipantOptions options(const std::string& profile, std::optional<int> domain = kDomain) {
  ParticipantOptions o;
  o.profiles_file = kProfilesFile;
  o.profile = profile;
  o.domain_id = domain;
  return o;
}

std::string message_of(const std::function<void()>& f) {
  return test::error_message([&] { f(); });
}

TEST(Profiles, GivenProfilesFile_WhenLoadedTwice_ThenNoError) {
  // GIVEN the deployed profiles file
  // WHEN loaded twice  THEN neither load throws (the second is skipped: 2.9 refuses reloads)
  EXPECT_NO_THROW(load_profiles_file(kProfilesFile));
  EXPECT_NO_THROW(load_profiles_file(kProfilesFile));
}

TEST(Profiles, GivenMissingFile_WhenLoaded_ThenThrowsNamingIt) {
  // GIVEN a path that does not exist  WHEN loaded  THEN the message names the path
  const std::string msg = message_of([] { load_profiles_file("/nonexistent/heli_profiles.xml"); });
  EXPECT_NE(msg.find("/nonexistent/heli_profiles.xml"), std::string::npos) << msg;
}

TEST(Profiles, GivenLoadedFile_WhenProfilesLookedUp_ThenEveryNamedProfileExists) {
  // GIVEN the loaded file
  load_profiles_file(kProfilesFile);
  // WHEN each documented profile is looked up  THEN it exists; an unknown one does not
  EXPECT_TRUE(participant_profile_exists(kProfileShm));
  EXPECT_TRUE(participant_profile_exists(kProfileUdpLoopback));
  for (const char* p : {kQosLoopStream, kQosLoopStreamCopy, kQosLatched, kQosHeartbeat}) {
    EXPECT_TRUE(writer_profile_exists(p)) << p;
    EXPECT_TRUE(reader_profile_exists(p)) << p;
  }
  EXPECT_FALSE(participant_profile_exists("no_such_profile"));
  EXPECT_FALSE(writer_profile_exists("no_such_profile"));
}

TEST(Profiles, GivenParticipantProfiles_WhenQosRead_ThenConfinedToTheHost) {
  // GIVEN the loaded file
  load_profiles_file(kProfilesFile);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  for (const char* name : {kProfileShm, kProfileUdpLoopback}) {
    fdds::DomainParticipantQos qos;
    // WHEN the participant QoS is read
    ASSERT_EQ(factory->get_participant_qos_from_profile(name, qos),
              eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
    // THEN built-in transports are off, one own transport, no multicast metatraffic locator
    EXPECT_FALSE(qos.transport().use_builtin_transports) << name;
    EXPECT_EQ(qos.transport().user_transports.size(), 1U) << name;
    EXPECT_TRUE(qos.wire_protocol().builtin.metatrafficMulticastLocatorList.empty()) << name;
  }
  fdds::DomainParticipantQos udp;
  factory->get_participant_qos_from_profile(kProfileUdpLoopback, udp);
  ASSERT_FALSE(udp.wire_protocol().builtin.initialPeersList.empty());
  for (const auto& loc : udp.wire_protocol().builtin.initialPeersList) {
    EXPECT_EQ(eprosima::fastrtps::rtps::IPLocator::toIPv4string(loc), "127.0.0.1");
  }
}

TEST(Profiles, GivenParticipant_WhenEndpointQosRead_ThenMatchesTheDocumentedProfiles) {
  // GIVEN a participant on the SHM profile
  Participant p(options(kProfileShm));
  fdds::DataWriterQos w;
  fdds::DataReaderQos r;
  // WHEN each profile's QoS is read  THEN it is what profiles.xml documents
  ASSERT_EQ(p.publisher().get_datawriter_qos_from_profile(kQosLoopStream, w),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(w.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(w.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  // the writer keeps 64: the pool a data-sharing recorder (heli_supervisor_record) reads from
  EXPECT_EQ(w.history().depth, 64);
  EXPECT_EQ(w.data_sharing().kind(), fdds::AUTO);
  ASSERT_EQ(p.subscriber().get_datareader_qos_from_profile(kQosLoopStream, r),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(r.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(r.history().depth, 1);
  // the supervisor's recorder: best effort, 64 deep, data-sharing (no transport copy per write)
  ASSERT_EQ(p.subscriber().get_datareader_qos_from_profile("heli_supervisor_record", r),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(r.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(r.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(r.history().depth, 64);
  EXPECT_EQ(r.data_sharing().kind(), fdds::AUTO);
  // loop_stream_copy: the same stream with data-sharing off (heli-bench's copy transports)
  ASSERT_EQ(p.publisher().get_datawriter_qos_from_profile(kQosLoopStreamCopy, w),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(w.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(w.history().depth, 1);
  EXPECT_EQ(w.data_sharing().kind(), fdds::OFF);
  ASSERT_EQ(p.subscriber().get_datareader_qos_from_profile(kQosLoopStreamCopy, r),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(r.data_sharing().kind(), fdds::OFF);

  ASSERT_EQ(p.publisher().get_datawriter_qos_from_profile(kQosLatched, w),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(w.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(w.history().depth, 1);
  // a sample the reader dropped before it knew the writer is repaired within 0.1 s, not 3 s
  EXPECT_EQ(w.reliable_writer_qos().times.heartbeatPeriod, eprosima::fastrtps::Duration_t(0.1));
  ASSERT_EQ(p.subscriber().get_datareader_qos_from_profile(kQosLatched, r),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(r.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(r.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);

  ASSERT_EQ(p.publisher().get_datawriter_qos_from_profile(kQosHeartbeat, w),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  // best effort: a reliable write allocates in the service loop (2.9), the lease covers a loss
  EXPECT_EQ(w.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(w.liveliness().kind, fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
  EXPECT_EQ(w.liveliness().lease_duration, eprosima::fastrtps::Duration_t(0.5));
  ASSERT_EQ(p.subscriber().get_datareader_qos_from_profile(kQosHeartbeat, r),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(r.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(r.liveliness().kind, fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
  EXPECT_EQ(r.liveliness().lease_duration, eprosima::fastrtps::Duration_t(0.5));
}

TEST(Participant, GivenUnknownProfile_WhenCreated_ThenThrowsWithTheName) {
  // GIVEN a profile name not in the file
  // WHEN a participant is created with it
  const std::string msg = message_of([] { Participant p(options("heli_no_such_profile")); });
  // THEN it throws and the message names the profile and the file
  EXPECT_NE(msg.find("heli_no_such_profile"), std::string::npos) << msg;
  EXPECT_NE(msg.find("profiles.xml"), std::string::npos) << msg;
}

TEST(Participant, GivenComposeProfileOutsideTheImage_WhenCreated_ThenRefusedNamingWhy) {
  // GIVEN a process not marked as the heli image
  ::unsetenv(kInContainerEnv);
  for (const char* name : {"compose_bridge", "compose_bridge_ds"}) {
    // the profile exists in the file ...
    load_profiles_file(kProfilesFile);
    ASSERT_TRUE(participant_profile_exists(name)) << name;
    // WHEN a participant is created with it
    const std::string msg = message_of([&] { Participant p(options(name)); });
    // THEN it is refused with the profile, the reason, the mark and what is accepted
    EXPECT_NE(msg.find(name), std::string::npos) << msg;
    EXPECT_NE(msg.find("containers"), std::string::npos) << msg;
    EXPECT_NE(msg.find("HELI_IN_CONTAINER=1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("accepted here: shm or udp_loopback"), std::string::npos) << msg;
  }
}

TEST(Participant, GivenContainerMark_WhenChecked_ThenOnlyOneCounts) {
  // GIVEN each value of the mark  WHEN checked  THEN only "1" marks the heli image (a
  // participant is not created here: on this machine it would use every interface)
  ::unsetenv(kInContainerEnv);
  EXPECT_FALSE(in_heli_container());
  ::setenv(kInContainerEnv, "0", 1);
  EXPECT_FALSE(in_heli_container());
  ::setenv(kInContainerEnv, "1", 1);
  EXPECT_TRUE(in_heli_container());
  ::unsetenv(kInContainerEnv);
}

TEST(Participant, GivenDomainArgument_WhenCreated_ThenThatDomain) {
  // GIVEN domain 101 as argument  WHEN created on each profile  THEN in domain 101
  for (const char* name : {kProfileShm, kProfileUdpLoopback}) {
    Participant p(options(name));
    EXPECT_EQ(p.domain_id(), kDomain) << name;
    EXPECT_EQ(p.profile(), name);
  }
}

TEST(Participant, GivenDomainEnv_WhenCreatedWithoutArgument_ThenEnvDomain) {
  // GIVEN HELI_DOMAIN_ID = 102 and no argument
  ASSERT_EQ(setenv(kDomainIdEnv, std::to_string(kEnvDomain).c_str(), 1), 0);
  // WHEN created
  const int got = Participant(options(kProfileShm, std::nullopt)).domain_id();
  // THEN the environment's domain is used; an argument still wins over it
  EXPECT_EQ(got, kEnvDomain);
  EXPECT_EQ(Participant(options(kProfileShm, kDomain)).domain_id(), kDomain);
  unsetenv(kDomainIdEnv);
}

TEST(Participant, GivenBadDomainEnv_WhenCreated_ThenThrowsNamingTheVariable) {
  // GIVEN HELI_DOMAIN_ID that is not a valid domain
  for (const char* bad : {"abc", "-1", "233", "12x"}) {
    ASSERT_EQ(setenv(kDomainIdEnv, bad, 1), 0);
    // WHEN created without a domain argument  THEN it throws naming the variable and the value
    const std::string msg = message_of([] { Participant p(options(kProfileShm, std::nullopt)); });
    EXPECT_NE(msg.find(kDomainIdEnv), std::string::npos) << msg;
    EXPECT_NE(msg.find(bad), std::string::npos) << msg;
  }
  unsetenv(kDomainIdEnv);
}

TEST(Endpoint, GivenUnknownQosProfileOrShortDeadline_WhenCreated_ThenThrows) {
  // GIVEN a participant
  Participant p(options(kProfileShm));
  using W = Writer<msg::PlantState, msg::PlantStatePubSubType>;
  using R = Reader<msg::PlantState, msg::PlantStatePubSubType>;
  // WHEN a writer uses an unknown profile  THEN the message names the profile
  const std::string msg = message_of([&] { W w(p, kTopicPlantState, "heli_no_such_qos"); });
  EXPECT_NE(msg.find("heli_no_such_qos"), std::string::npos) << msg;
  // WHEN a deadline below the 5 ms floor is asked  THEN it throws naming deadline_s
  const std::string msg2 = message_of([&] { R r(p, kTopicPlantState, kQosLoopStream, 0.002); });
  EXPECT_NE(msg2.find("deadline_s"), std::string::npos) << msg2;
  // WHEN a valid deadline is asked  THEN the entity carries it
  W w(p, kTopicPlantState, kQosLoopStream, deadline_for_rate(kPlantStateRateHz));
  EXPECT_EQ(w.native()->get_qos().deadline().period, eprosima::fastrtps::Duration_t(0.005));
}

TEST(Endpoint, GivenWriterOutlivingParticipant_WhenParticipantDestroyed_ThenWriteFailsSafely) {
  // GIVEN a writer whose participant is destroyed first
  auto p = std::make_unique<Participant>(options(kProfileShm));
  Writer<msg::PlantState, msg::PlantStatePubSubType> w(*p, kTopicPlantState, kQosLoopStream);
  p.reset();
  // WHEN written  THEN it refuses and counts, without touching freed entities
  EXPECT_FALSE(w.write(msg::PlantState{}));
  EXPECT_EQ(w.write_failures(), 1U);
}

TEST(Topics, GivenRates_WhenDeadlineComputed_ThenTwoPeriodsWithFiveMsFloor) {
  // GIVEN loop rates  WHEN deadline_for_rate  THEN max(2 periods, 5 ms)
  EXPECT_DOUBLE_EQ(deadline_for_rate(1000.0), 0.005);
  EXPECT_DOUBLE_EQ(deadline_for_rate(100.0), 0.02);
  EXPECT_DOUBLE_EQ(deadline_for_rate(kHeartbeatRateHz), 0.2);
  EXPECT_DOUBLE_EQ(deadline_for_rate(400.0), 0.005);
}

}  // namespace
}  // namespace heli::dds
