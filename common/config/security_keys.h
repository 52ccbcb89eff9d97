#pragma once

#include <string>
#include <utility>
#include <vector>

#include "lsnav/proto/config.pb.h"

namespace lsnav::common {

// DDS Security credentials for `role` ("learner" or "actor") from a directory that
// deploy/security/make-keys.sh made: the CA, the role's certificate and key, and the two
// signed documents. The files are not checked here; the participant checks them.
proto::SecurityOptions SecurityKeys(const std::string& dir, const std::string& role);

// The five files as (field name, path), in SecurityOptions' order: identity_ca,
// certificate, private_key, governance, permissions.
std::vector<std::pair<std::string, std::string>> SecurityFiles(const proto::SecurityOptions& security);

// The same as `--set transport.security.FIELD=PATH` flags, for a child process.
std::vector<std::string> SecurityOverrides(const proto::SecurityOptions& security);

}  // namespace lsnav::common
