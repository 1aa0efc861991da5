#include "core/dds/security_documents.hpp"

#include <fmt/format.h>

#include <charconv>
#include <ctime>

#include "core/dds/protocol.hpp"

namespace evocpg::dds {

namespace {

struct TopicGrant {
  std::vector<std::string_view> topics;
  std::string partition;
};

// The protocol's topics and partitions as each role uses them (protocol.hpp, design.md).
void role_grants(SecurityRole role, std::vector<TopicGrant>& publish,
                 std::vector<TopicGrant>& subscribe) {
  const TopicGrant announcements{{topic_name::pool, topic_name::announcement},
                                 discovery_partition()};
  const TopicGrant tasks{{topic_name::task}, worker_partition("*", "*")};
  const TopicGrant reports{{topic_name::worker_state, topic_name::task_started, topic_name::result},
                           pool_partition("*")};
  std::vector<TopicGrant>& from_master = role == SecurityRole::master ? publish : subscribe;
  std::vector<TopicGrant>& from_workers = role == SecurityRole::master ? subscribe : publish;
  from_master = {announcements, tasks};
  from_workers = {reports};
}

std::string criteria(std::string_view kind, const std::vector<TopicGrant>& grants) {
  std::string text;
  for (const TopicGrant& grant : grants) {
    text += fmt::format("        <{}>\n          <topics>\n", kind);
    for (const std::string_view topic : grant.topics) {
      text += fmt::format("            <topic>{}</topic>\n", topic);
    }
    text += fmt::format(
        "          </topics>\n          <partitions><partition>{}</partition></partitions>\n"
        "        </{}>\n",
        grant.partition, kind);
  }
  return text;
}

std::string_view trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

std::optional<int> number(std::string_view text) {
  text = trimmed(text);
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

struct DomainRange {
  int min = 0;
  int max = 0;
};

std::vector<DomainRange> domain_ranges(std::string_view xml) {
  std::vector<DomainRange> ranges;
  for (const std::string& domains : element_texts(xml, "domains")) {
    for (const std::string& id : element_texts(domains, "id")) {
      if (const auto value = number(id)) ranges.push_back({*value, *value});
    }
    for (const std::string& range : element_texts(domains, "id_range")) {
      const auto min = element_texts(range, "min");
      const auto max = element_texts(range, "max");
      const auto low = min.empty() ? std::optional<int>(0) : number(min.front());
      const auto high = max.empty() ? std::optional<int>(230) : number(max.front());
      if (low && high) ranges.push_back({*low, *high});
    }
  }
  return ranges;
}

}  // namespace

std::string governance_document(int domain) {
  return fmt::format(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id>{}</id></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>SIGN</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)",
                     domain);
}

std::string permissions_document(SecurityRole role, std::string_view subject, int domain,
                                 std::chrono::system_clock::time_point not_before,
                                 std::chrono::system_clock::time_point not_after) {
  std::vector<TopicGrant> publish;
  std::vector<TopicGrant> subscribe;
  role_grants(role, publish, subscribe);
  return fmt::format(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="evocpg_{}">
      <subject_name>{}</subject_name>
      <validity>
        <not_before>{}</not_before>
        <not_after>{}</not_after>
      </validity>
      <allow_rule>
        <domains><id>{}</id></domains>
{}{}      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)",
                     to_string(role), subject, xml_date(not_before), xml_date(not_after), domain,
                     criteria("publish", publish), criteria("subscribe", subscribe));
}

std::vector<std::string> element_texts(std::string_view xml, std::string_view tag) {
  std::vector<std::string> texts;
  const std::string open = fmt::format("<{}>", tag);
  const std::string close = fmt::format("</{}>", tag);
  for (auto start = xml.find(open); start != std::string_view::npos;
       start = xml.find(open, start)) {
    start += open.size();
    const auto end = xml.find(close, start);
    if (end == std::string_view::npos) break;
    texts.emplace_back(trimmed(xml.substr(start, end - start)));
    start = end + close.size();
  }
  return texts;
}

bool covers_domain(std::string_view xml, int domain) {
  for (const DomainRange& range : domain_ranges(xml)) {
    if (range.min <= domain && domain <= range.max) return true;
  }
  return false;
}

std::string covered_domains(std::string_view xml) {
  std::string list;
  for (const DomainRange& range : domain_ranges(xml)) {
    if (!list.empty()) list += ", ";
    list += range.min == range.max ? std::to_string(range.min)
                                   : fmt::format("{}-{}", range.min, range.max);
  }
  return list.empty() ? "none" : list;
}

std::string xml_date(std::chrono::system_clock::time_point time) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(time);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::optional<std::chrono::system_clock::time_point> parse_xml_date(std::string_view text) {
  const std::string date(trimmed(text));
  std::tm utc{};
  const char* end = strptime(date.c_str(), "%Y-%m-%dT%H:%M:%S", &utc);
  // Of the time zones DDS Security allows after the seconds, only UTC is written here.
  if (end == nullptr || (*end != '\0' && std::string_view(end) != "Z")) return std::nullopt;
  return std::chrono::system_clock::from_time_t(timegm(&utc));
}

}  // namespace evocpg::dds
