#pragma once
// What heli-bench compares: the ping-pong baselines' transports, and the system runs' DDS
// settings, each named after the baseline it is compared with.
#include "heli/dds/topics.hpp"

namespace heli::bench {

/// A baseline transport: how the two processes talk.
struct Transport {
  const char* name;         ///< run and CSV name
  const char* label;        ///< for people
  const char* participant;  ///< profiles.xml participant profile ("" = plain UDP sockets)
  const char* qos;          ///< profiles.xml loop QoS profile
  const char* security;     ///< DDS-Security level (heli/dds/security.hpp): off, auth, sign, ...
};

// The secure rows are the levels `--security auto` picks (auth on SHM, sign on UDP loopback)
// plus encrypt on SHM, the price of keeping local users from reading the samples.
constexpr Transport kTransports[] = {
    {"udp_socket", "plain UDP socket, 127.0.0.1", "", "", "off"},
    {"dds_shm_datasharing", "Fast DDS, SHM transport, data-sharing", heli::dds::kProfileShm,
     heli::dds::kQosLoopStream, "off"},
    {"dds_shm_copy", "Fast DDS, SHM transport, no data-sharing", heli::dds::kProfileShm,
     heli::dds::kQosLoopStreamCopy, "off"},
    {"dds_udp_loopback", "Fast DDS, UDPv4 on 127.0.0.1", heli::dds::kProfileUdpLoopback,
     heli::dds::kQosLoopStreamCopy, "off"},
    {"dds_shm_datasharing_auth", "Fast DDS, SHM + data-sharing, security auth",
     heli::dds::kProfileShm, heli::dds::kQosLoopStream, "auth"},
    {"dds_shm_encrypt", "Fast DDS, SHM, security encrypt", heli::dds::kProfileShm,
     heli::dds::kQosLoopStream, "encrypt"},
    {"dds_udp_loopback_sign", "Fast DDS, UDPv4 on 127.0.0.1, security sign",
     heli::dds::kProfileUdpLoopback, heli::dds::kQosLoopStreamCopy, "sign"},
};

/// The system runs' transports: a participant profile and loop QoS per DDS baseline.
struct SystemTransport {
  const char* name;  ///< the DDS baseline it is compared with
  const char* participant;
  const char* qos;
  const char* security;
};
constexpr SystemTransport kSystemTransports[] = {
    {"dds_shm_datasharing", heli::dds::kProfileShm, heli::dds::kQosLoopStream, "off"},
    {"dds_shm_copy", heli::dds::kProfileShm, heli::dds::kQosLoopStreamCopy, "off"},
    {"dds_udp_loopback", heli::dds::kProfileUdpLoopback, heli::dds::kQosLoopStreamCopy, "off"},
    {"dds_shm_datasharing_auth", heli::dds::kProfileShm, heli::dds::kQosLoopStream, "auth"},
    {"dds_shm_encrypt", heli::dds::kProfileShm, heli::dds::kQosLoopStream, "encrypt"},
    {"dds_udp_loopback_sign", heli::dds::kProfileUdpLoopback, heli::dds::kQosLoopStreamCopy,
     "sign"},
};

}  // namespace heli::bench
