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

std::vector<std::string> SecurityOverrides(const proto::SecurityOptions& s) {
  std::vector<std::string> flags;
  const std::pair<const char*, const std::string*> fields[] = {{"identity_ca", &s.identity_ca()},
                                                               {"certificate", &s.certificate()},
                                                               {"private_key", &s.private_key()},
                                                               {"governance", &s.governance()},
                                                               {"permissions", &s.permissions()}};
  for (const auto& [field, path] : fields) {
    flags.push_back("--set");
    flags.push_back(std::string("transport.security.") + field + "=" + *path);
  }
  return flags;
}

}  // namespace lsnav::common
