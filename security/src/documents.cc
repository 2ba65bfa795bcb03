#include "umbra/security/documents.h"

#include <sstream>
#include <string>
#include <vector>

namespace umbra::security {
namespace {

// Fast DDS's port formula allows domain ids 0..232 (transport/options.h).
constexpr const char* kDomains =
    "<domains><id_range><min>0</min><max>232</max></id_range></domains>";

struct TopicAccess {
  std::vector<const char*> publish;
  std::vector<const char*> subscribe;
};

TopicAccess AccessOf(Role role) {
  switch (role) {
    case Role::kRobot:
      return {{"umbra_agent_state", "umbra_velocity_command", "umbra_id_claim"},
              {"umbra_mission", "umbra_pose", "umbra_agent_state", "umbra_supervisor_command",
               "umbra_id_claim"}};
    case Role::kBridge:
      return {{"umbra_pose"},
              {"umbra_mission", "umbra_velocity_command", "umbra_supervisor_command"}};
    case Role::kSupervisor:
      return {{"umbra_mission", "umbra_supervisor_command"},
              {"umbra_mission", "umbra_pose", "umbra_agent_state"}};
    case Role::kMonitor:
      return {{}, {"umbra_mission", "umbra_pose", "umbra_agent_state"}};
  }
  return {};
}

void TopicRule(std::ostringstream& xml, const char* expression, const char* metadata,
               const char* data) {
  xml << "      <topic_rule><topic_expression>" << expression << "</topic_expression>"
      << "<enable_discovery_protection>true</enable_discovery_protection>"
      << "<enable_liveliness_protection>true</enable_liveliness_protection>"
      << "<enable_read_access_control>true</enable_read_access_control>"
      << "<enable_write_access_control>true</enable_write_access_control>"
      << "<metadata_protection_kind>" << metadata << "</metadata_protection_kind>"
      << "<data_protection_kind>" << data << "</data_protection_kind></topic_rule>\n";
}

void Block(std::ostringstream& xml, const char* tag, const std::vector<const char*>& topics,
           const std::vector<std::string>& partitions) {
  if (topics.empty()) return;
  xml << "        <" << tag << "><topics>";
  for (const char* topic : topics) xml << "<topic>" << topic << "</topic>";
  xml << "</topics><partitions>";
  for (const std::string& partition : partitions)
    xml << "<partition>" << partition << "</partition>";
  xml << "</partitions></" << tag << ">\n";
}

// Where an identity may publish. A robot: its IdentityPartition, which every
// writer of it is in, and tiles (spatial_partitions.h); never another
// robot's identity partition. The others: anywhere (their topics are theirs).
std::vector<std::string> PublishPartitions(const IdentityName& name) {
  if (name.role != Role::kRobot) return {"*"};
  // (The tile names and the not-yet-placed writer's, agent/spatial_partitions.h.)
  return {IdentityPartition(name.robot_id), "umbra_tile_*", "umbra_unplaced"};
}

}  // namespace

std::string GovernanceXml() {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
         "omg_shared_ca_governance.xsd\">\n"
      << "  <domain_access_rules><domain_rule>" << kDomains << "\n"
      << "    <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
      << "    <enable_join_access_control>true</enable_join_access_control>\n"
      << "    <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
      << "    <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
      << "    <rtps_protection_kind>NONE</rtps_protection_kind>\n"
      << "    <topic_access_rules>\n";
  // Orders and missions: only the supervisor may write them, and a robot
  // that shares their session key must not be able to forge them.
  TopicRule(xml, "umbra_mission", "ENCRYPT_WITH_ORIGIN_AUTHENTICATION", "ENCRYPT");
  TopicRule(xml, "umbra_supervisor_command", "ENCRYPT_WITH_ORIGIN_AUTHENTICATION", "ENCRYPT");
  TopicRule(xml, "*", "ENCRYPT", "ENCRYPT");
  xml << "    </topic_access_rules>\n  </domain_rule></domain_access_rules>\n</dds>\n";
  return xml.str();
}

std::string PermissionsXml(const IdentityName& name, const std::string& not_before,
                           const std::string& not_after) {
  const TopicAccess access = AccessOf(name.role);
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
         "omg_shared_ca_permissions.xsd\">\n"
      << "  <permissions><grant name=\"" << name.ToString() << "\">\n"
      << "    <subject_name>" << name.Subject() << "</subject_name>\n"
      << "    <validity><not_before>" << not_before << "</not_before><not_after>" << not_after
      << "</not_after></validity>\n"
      << "      <allow_rule>" << kDomains << "\n";
  Block(xml, "publish", access.publish, PublishPartitions(name));
  // Readers: the default partition "" and "*" (every writer), and tiles.
  Block(xml, "subscribe", access.subscribe, {"*"});
  xml << "      </allow_rule>\n    <default>DENY</default>\n  </grant></permissions>\n</dds>\n";
  return xml.str();
}

}  // namespace umbra::security
