#include "common/config/security_keys.h"

namespace lsnav::common {

proto::SecurityOptions SecurityKeys(const std::string& dir, const std::string& role) {
  proto::SecurityOptions s;
  s.set_identity_ca(dir + "/ca.pem");
  s.set_certificate(dir + "/" + role + ".pem");
  s.set_private_key(dir + "/" + role + ".key");
  s.set_governance(dir + "/governance.p7s");
  s.set_permissions(dir + "/permissions.p7s");
  return s;
}

std::vector<std::pair<std::string, std::string>> SecurityFiles(const proto::SecurityOptions& s) {
  return {{"identity_ca", s.identity_ca()},
          {"certificate", s.certificate()},
          {"private_key", s.private_key()},
          {"governance", s.governance()},
          {"permissions", s.permissions()}};
}

std::vector<std::string> SecurityOverrides(const proto::SecurityOptions& s) {
  std::vector<std::string> flags;
  for (const auto& [field, path] : SecurityFiles(s)) {
    flags.push_back("--set");
    flags.push_back("transport.security." + field + "=" + path);
  }
  return flags;
}

}  // namespace lsnav::common
