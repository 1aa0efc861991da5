#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/dds/security_layout.hpp"

namespace evocpg::dds {

// The XML documents of DDS Security's access control (OMG DDS Security 1.1, sections 9.4.1.2
// and 9.4.1.3), before the CA signs them.
//
// The governance of `domain`: only authenticated participants of the CA join; discovery and
// liveliness are encrypted; every topic's samples are encrypted and its submessages signed,
// and only participants whose permissions allow it may read or write it.
std::string governance_document(int domain);

// What an identity of `role` may do on `domain` from `not_before` to `not_after`, granted to
// its certificate's subject (RFC 2253): a master publishes the pool and run announcements and
// the tasks, and reads worker states, start notices and results; a worker the other way
// round. Each in its partitions of the protocol (protocol.hpp); nothing else.
std::string permissions_document(SecurityRole role, std::string_view subject, int domain,
                                 std::chrono::system_clock::time_point not_before,
                                 std::chrono::system_clock::time_point not_after);

// What the checks read back from a document: the text of every <tag> element in order.
std::vector<std::string> element_texts(std::string_view xml, std::string_view tag);
// Whether the document's <domains> (ids and id ranges) include `domain`, and their list
// ("0, 5-9") for a message.
bool covers_domain(std::string_view xml, int domain);
std::string covered_domains(std::string_view xml);

// The dateTime the documents use (UTC, "2025-01-31T12:00:00Z").
std::string xml_date(std::chrono::system_clock::time_point time);
std::optional<std::chrono::system_clock::time_point> parse_xml_date(std::string_view text);

}  // namespace evocpg::dds
