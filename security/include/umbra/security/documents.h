// The DDS Security documents (OMG DDS-Security 1.1, Sec. 9.4.1): governance
// for the whole domain range and per-role permissions.
#pragma once

#include <string>

#include "umbra/security/identity.h"

namespace umbra::security {

/// Governance: no unauthenticated participants, join access control,
/// discovery and liveliness encrypted, read and write access control on every
/// topic (so unknown topics are denied), payloads encrypted; Mission and
/// SupervisorCommand with origin authentication.
std::string GovernanceXml();

/// `name`'s grant, valid over [not_before, not_after] (ISO 8601, UTC): the
/// topics its role may publish and subscribe, everything else denied.
std::string PermissionsXml(const IdentityName& name, const std::string& not_before,
                           const std::string& not_after);

}  // namespace umbra::security
