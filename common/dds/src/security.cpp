#include "heli/dds/security.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace heli::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

constexpr const char* kMakePki = "deploy/security/make_pki.sh";

std::string file_uri(const std::string& path) {
  return "file://" + std::filesystem::absolute(path).string();
}

std::string governance_file(const SecurityOptions& s) {
  return (std::filesystem::path(s.dir) / ("governance_" + std::string(to_string(s.level)) + ".p7s"))
      .string();
}

std::string in_dir(const SecurityOptions& s, const std::string& name) {
  return (std::filesystem::path(s.dir) / name).string();
}

}  // namespace

const char* to_string(SecurityLevel level) noexcept {
  return util::name_of(kSecurityLevelNames, level);
}

SecurityLevel security_level_for_profile(const std::string& profile) noexcept {
  if (profile == "shm") return SecurityLevel::kAuth;
  if (profile == "udp_loopback") return SecurityLevel::kSign;
  return SecurityLevel::kEncrypt;
}

SecurityLevel parse_security_level(const std::string& name, const std::string& profile,
                                   const std::string& option) {
  if (name == "auto") return security_level_for_profile(profile);
  if (const std::optional<SecurityLevel> l = util::value_of(kSecurityLevelNames, name)) return *l;
  throw std::invalid_argument(option + ": got \"" + name + "\", accepted: " + kSecurityLevels);
}

void check_security_files(const SecurityOptions& s) {
  if (s.level == SecurityLevel::kOff) return;
  if (s.identity.empty()) {
    throw std::invalid_argument("DDS-Security: no identity given (a certificate name of " + s.dir +
                                ")");
  }
  const std::vector<std::string> files{in_dir(s, "identity_ca.pem"),
                                       in_dir(s, "permissions_ca.pem"),
                                       in_dir(s, "identity_crl.pem"),
                                       governance_file(s),
                                       in_dir(s, s.identity + ".pem"),
                                       in_dir(s, s.identity + ".key"),
                                       in_dir(s, s.identity + ".permissions.p7s")};
  for (const std::string& f : files) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(f, ec)) {
      throw std::invalid_argument("DDS-Security (" + std::string(to_string(s.level)) +
                                  ", identity '" + s.identity + "'): '" + f +
                                  "' is missing; make the material with " + kMakePki + " " + s.dir +
                                  " (or issue this identity: " + kMakePki + " issue " + s.dir +
                                  " " + s.identity + " ROLE), or run with --security off");
    }
  }
}

void apply_security(const SecurityOptions& s, fdds::DomainParticipantQos& qos) {
  if (s.level == SecurityLevel::kOff) return;
  check_security_files(s);
  auto& props = qos.properties().properties();
  const auto set = [&props](const std::string& name, const std::string& value) {
    props.emplace_back(name, value);
  };
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set(auth + "identity_ca", file_uri(in_dir(s, "identity_ca.pem")));
  set(auth + "identity_certificate", file_uri(in_dir(s, s.identity + ".pem")));
  set(auth + "private_key", file_uri(in_dir(s, s.identity + ".key")));
  set(auth + "identity_crl", file_uri(in_dir(s, "identity_crl.pem")));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set(access + "permissions_ca", file_uri(in_dir(s, "permissions_ca.pem")));
  set(access + "governance", file_uri(governance_file(s)));
  set(access + "permissions", file_uri(in_dir(s, s.identity + ".permissions.p7s")));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace heli::dds
