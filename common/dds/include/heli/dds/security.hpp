#pragma once
// DDS-Security of a participant (OMG DDS-Security 1.1 with Fast DDS 2.9.1's builtin plugins:
// DDS:Auth:PKI-DH, DDS:Access:Permissions, DDS:Crypto:AES-GCM-GMAC), switched on through the
// participant's properties from the folder that deploy/security/make_pki.sh makes.
//
// A level names a governance document of that folder (governance_<level>.p7s):
//   auth     every participant authenticated (PKI-DH) and every endpoint checked against its
//            signed permissions; discovery and liveliness encrypted; user data in the clear.
//            Fast DDS keeps data-sharing (zero-copy on one host) only at this level.
//   sign     auth + every RTPS message signed: nothing forged or replayed on the wire.
//   encrypt  auth + every RTPS message encrypted and signed.
// An unauthenticated participant matches nothing at any level; "off" is plain DDS.
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>

#include "heli/util/enum_names.hpp"

namespace heli::dds {

enum class SecurityLevel { kOff, kAuth, kSign, kEncrypt };

/// Environment variable with the level (or "auto") when --security is not given.
constexpr const char* kSecurityEnv = "HELI_SECURITY";
/// Environment variable with the material's folder when --security-dir is not given.
constexpr const char* kSecurityDirEnv = "HELI_SECURITY_DIR";
/// Accepted level names, for messages.
constexpr const char* kSecurityLevels = "auto, off, auth, sign, encrypt";

struct SecurityOptions {
  SecurityLevel level{SecurityLevel::kOff};
  std::string dir;       ///< folder made by deploy/security/make_pki.sh
  std::string identity;  ///< its certificate DIR/<identity>.pem: plant, sensors, controller, ...
};

/// "off", "auth", "sign", "encrypt"; "auto" gives the level of the participant profile
/// (security_level_for_profile). Throws std::invalid_argument naming `option`, the value and the
/// accepted names.
SecurityLevel parse_security_level(const std::string& name, const std::string& profile,
                                   const std::string& option);
/// The names of the values (YAML, logs, CSV).
inline constexpr auto kSecurityLevelNames =
    util::enum_names<SecurityLevel>("off", "auth", "sign", "encrypt");
const char* to_string(SecurityLevel level) noexcept;

/// The level "auto" picks: auth on shared memory (a local process can neither join nor write;
/// the segments in /dev/shm stay readable to local users, README "Security"), sign on UDP
/// loopback (any local user can send UDP to 127.0.0.1), encrypt on every profile whose packets
/// leave the host (lan, compose_*).
SecurityLevel security_level_for_profile(const std::string& profile) noexcept;

/// The files a participant with these options reads, each checked to exist: throws
/// std::invalid_argument naming the missing file and the command that makes it.
void check_security_files(const SecurityOptions& s);

/// Adds the plugin properties of `s` to `qos` (nothing for kOff). Calls check_security_files.
void apply_security(const SecurityOptions& s, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace heli::dds
