// unit.dds.security: the DDS-Security options of a participant (heli/dds/security.hpp): level
// names, the level "auto" picks per profile, the files checked before Fast DDS sees them, and the
// plugin properties handed to Fast DDS. A secure participant really created from the build's
// material (domain 103) and one refused for a missing key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

#include "heli/dds/participant.hpp"
#include "heli/dds/security.hpp"

namespace heli::dds {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> properties_of(const SecurityOptions& s) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  apply_security(s, qos);
  std::map<std::string, std::string> out;
  for (const auto& p : qos.properties().properties()) out[p.name()] = p.value();
  return out;
}

SecurityOptions build_material(SecurityLevel level, const std::string& identity) {
  return SecurityOptions{level, HELI_SECURITY_DIR, identity};
}

TEST(SecurityLevel, NamesRoundTrip) {
  for (const SecurityLevel l :
       {SecurityLevel::kOff, SecurityLevel::kAuth, SecurityLevel::kSign, SecurityLevel::kEncrypt}) {
    EXPECT_EQ(parse_security_level(to_string(l), "shm", "--security"), l);
  }
}

TEST(SecurityLevel, AutoProtectsWhatLeavesTheHostMost) {
  EXPECT_EQ(parse_security_level("auto", "shm", "--security"), SecurityLevel::kAuth);
  EXPECT_EQ(parse_security_level("auto", "udp_loopback", "--security"), SecurityLevel::kSign);
  EXPECT_EQ(parse_security_level("auto", "lan", "--security"), SecurityLevel::kEncrypt);
  EXPECT_EQ(parse_security_level("auto", "compose_bridge", "--security"), SecurityLevel::kEncrypt);
}

TEST(SecurityLevel, AnUnknownNameIsRefusedNamingOptionValueAndAccepted) {
  try {
    parse_security_level("strong", "shm", "--security");
    FAIL() << "accepted 'strong'";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--security"), std::string::npos) << m;
    EXPECT_NE(m.find("strong"), std::string::npos) << m;
    EXPECT_NE(m.find("encrypt"), std::string::npos) << m;
  }
}

TEST(ApplySecurity, OffAddsNoProperty) {
  const eprosima::fastdds::dds::DomainParticipantQos plain;
  eprosima::fastdds::dds::DomainParticipantQos qos;
  apply_security(SecurityOptions{}, qos);
  EXPECT_EQ(qos.properties().properties().size(), plain.properties().properties().size());
  for (const auto& p : qos.properties().properties()) {
    EXPECT_EQ(p.name().rfind("dds.sec.", 0), std::string::npos) << p.name();
  }
}

TEST(ApplySecurity, EachLevelNamesTheThreePluginsAndItsOwnGovernance) {
  // GIVEN the build's material WHEN each level is applied for the plant
  for (const SecurityLevel l :
       {SecurityLevel::kAuth, SecurityLevel::kSign, SecurityLevel::kEncrypt}) {
    const auto p = properties_of(build_material(l, "plant"));
    // THEN the builtin plugins, the plant's own certificate and the level's governance are named
    EXPECT_EQ(p.at("dds.sec.auth.plugin"), "builtin.PKI-DH");
    EXPECT_EQ(p.at("dds.sec.access.plugin"), "builtin.Access-Permissions");
    EXPECT_EQ(p.at("dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
    EXPECT_EQ(p.at("dds.sec.auth.builtin.PKI-DH.identity_certificate"),
              "file://" + (fs::absolute(HELI_SECURITY_DIR) / "plant.pem").string());
    EXPECT_NE(p.at("dds.sec.access.builtin.Access-Permissions.governance")
                  .find(std::string("governance_") + to_string(l) + ".p7s"),
              std::string::npos);
    EXPECT_NE(
        p.at("dds.sec.access.builtin.Access-Permissions.permissions").find("plant.permissions.p7s"),
        std::string::npos);
    EXPECT_NE(p.at("dds.sec.auth.builtin.PKI-DH.identity_crl").find("identity_crl.pem"),
              std::string::npos);
  }
}

TEST(ApplySecurity, AMissingFileIsNamedWithTheCommandThatMakesIt) {
  // GIVEN an identity that the folder does not hold
  try {
    check_security_files(build_material(SecurityLevel::kAuth, "nobody_here"));
    FAIL() << "accepted a missing identity";
  } catch (const std::invalid_argument& e) {
    // THEN the message names the file and make_pki.sh
    const std::string m = e.what();
    EXPECT_NE(m.find("nobody_here.pem"), std::string::npos) << m;
    EXPECT_NE(m.find("make_pki.sh"), std::string::npos) << m;
  }
}

TEST(SecureParticipant, IsCreatedFromTheBuildsMaterial) {
  // GIVEN the shm profile with auth and the supervisor's identity
  ParticipantOptions o;
  o.profiles_file = std::string(HELI_DEPLOY_DIR) + "/dds/profiles.xml";
  o.profile = "shm";
  o.domain_id = 103;
  o.security = build_material(SecurityLevel::kAuth, "supervisor");
  // WHEN it is created THEN Fast DDS accepts certificate, key and signed documents
  const Participant p(o);
  EXPECT_EQ(p.security_level(), SecurityLevel::kAuth);
  EXPECT_EQ(p.refused_participants(), 0U);
}

TEST(SecureParticipant, AKeyThatDoesNotMatchItsCertificateIsRefusedByFastDds) {
  // GIVEN a copy of the material where the plant's key is the controller's
  const fs::path dir = fs::temp_directory_path() / "heli_unit_security_wrong_key";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(HELI_SECURITY_DIR)) {
    if (e.is_regular_file()) fs::copy_file(e.path(), dir / e.path().filename());
  }
  fs::copy_file(dir / "controller.key", dir / "plant.key", fs::copy_options::overwrite_existing);
  ParticipantOptions o;
  o.profiles_file = std::string(HELI_DEPLOY_DIR) + "/dds/profiles.xml";
  o.profile = "shm";
  o.domain_id = 103;
  o.security = SecurityOptions{SecurityLevel::kAuth, dir.string(), "plant"};
  // WHEN it is created THEN creation fails naming the identity
  try {
    const Participant p(o);
    FAIL() << "a participant with a foreign key was created";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("identity 'plant'"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(SecureParticipant, ADiscoveryServerClientIsRefusedWithSecurityAndCreatedWithout) {
  // GIVEN a loopback-only profile that discovers through a Discovery Server at 127.0.0.1:11811
  const fs::path xml = fs::temp_directory_path() / "heli_unit_security_ds_client.xml";
  std::ofstream(xml) << R"(<?xml version="1.0" encoding="UTF-8"?>
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors><transport_descriptor>
    <transport_id>heli_unit_loopback</transport_id><type>UDPv4</type>
    <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
  </transport_descriptor></transport_descriptors>
  <participant profile_name="heli_unit_ds_client"><rtps>
    <userTransports><transport_id>heli_unit_loopback</transport_id></userTransports>
    <useBuiltinTransports>false</useBuiltinTransports>
    <builtin><discovery_config><discoveryProtocol>CLIENT</discoveryProtocol>
      <discoveryServersList><RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
        <metatrafficUnicastLocatorList><locator><udpv4><address>127.0.0.1</address>
          <port>11811</port></udpv4></locator></metatrafficUnicastLocatorList>
      </RemoteServer></discoveryServersList>
    </discovery_config></builtin>
  </rtps></participant>
</profiles>
)";
  ParticipantOptions o;
  o.profiles_file = xml.string();
  o.profile = "heli_unit_ds_client";
  o.domain_id = 103;
  o.security = build_material(SecurityLevel::kEncrypt, "supervisor");
  // WHEN it is created with security THEN it is refused before Fast DDS sees it, saying why and
  // what is accepted
  try {
    const Participant p(o);
    FAIL() << "a secure Discovery Server client was created";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("Discovery Server"), std::string::npos) << m;
    EXPECT_NE(m.find("encrypt"), std::string::npos) << m;
    EXPECT_NE(m.find("accepted with this profile: off"), std::string::npos) << m;
  }
  // AND without security the same profile makes a participant
  o.security = SecurityOptions{};
  EXPECT_NO_THROW(const Participant p(o));
  fs::remove(xml);
}

}  // namespace
}  // namespace heli::dds
