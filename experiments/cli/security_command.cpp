// `evocpg security init|issue|check`: the CA, certificates and signed documents that DDS
// Security needs (README, Security), made with OpenSSL rather than by hand.
#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

#include "core/dds/openssl_handles.hpp"
#include "core/dds/security_authority.hpp"
#include "core/dds/security_check.hpp"
#include "core/dds/security_documents.hpp"
#include "core/dds/security_layout.hpp"
#include "experiments/cli/commands.hpp"

namespace evocpg::cli {

namespace {

dds::SecurityRole role_named(const std::string& name) {
  return name == "master" ? dds::SecurityRole::master : dds::SecurityRole::worker;
}

void add_days(CLI::App& command, SecurityArgs& args) {
  command.add_option("--days", args.days, "How long the identities are valid")
      ->check(CLI::Range(1, 36500))
      ->capture_default_str();
}

// The domain the directory's (verified) governance names first.
int governed_domain(const std::filesystem::path& directory) {
  const dds::SecurityFiles files = dds::security_files(directory, dds::SecurityRole::worker);
  const dds::Certificate ca = dds::read_certificate(files.ca);
  const std::string governance = dds::verified_document(files.governance, *ca, files.ca);
  const auto domains = dds::element_texts(governance, "id");
  if (domains.empty()) {
    throw UsageError(files.governance.string() + ": names no domain; give --domain");
  }
  return std::stoi(domains.front());
}

int check(const SecurityArgs& args) {
  const int domain = args.domain_given ? args.domain : governed_domain(args.directory);
  int checked = 0;
  for (const dds::SecurityRole role : {dds::SecurityRole::master, dds::SecurityRole::worker}) {
    const dds::SecurityFiles files = dds::security_files(args.directory, role);
    if (!std::filesystem::exists(files.certificate.parent_path())) continue;
    dds::check_security_files(files, domain);
    const dds::Certificate certificate = dds::read_certificate(files.certificate);
    fmt::print("{}: {} identity {}, valid until {}, for DDS domain {}\n",
               files.certificate.parent_path().string(), to_string(role),
               dds::subject_of(*certificate), dds::not_after_of(*certificate), domain);
    ++checked;
  }
  if (checked == 0) {
    throw UsageError(args.directory + " holds no master/ or worker/ identity");
  }
  fmt::print("sound\n");
  return 0;
}

}  // namespace

void add_security(CLI::App& app, SecurityArgs& args) {
  CLI::App* security = app.add_subcommand(
      "security",
      "DDS Security: a CA, certificates and signed permissions for masters and workers");
  security->require_subcommand(1);

  CLI::App* init = security->add_subcommand(
      "init", "Make a new security directory: CA, governance, a master and a worker identity");
  init->add_option("directory", args.directory, "Directory to create")->required();
  init->add_option("--domain", args.domain, "The DDS domain the set is for")
      ->check(CLI::Range(0, 230))
      ->capture_default_str();
  add_days(*init, args);
  init->callback([&args] { args.name = "init"; });

  CLI::App* issue = security->add_subcommand(
      "issue", "Issue one more identity with a directory's CA: a security directory for a host");
  issue->add_option("directory", args.directory, "Security directory holding ca.key")->required();
  issue->add_option("--role", args.role, "What the host runs")
      ->check(CLI::IsMember({"master", "worker"}))
      ->capture_default_str();
  issue->add_option("--name", args.identity, "The identity's name (its certificate's CN)")
      ->required();
  issue->add_option("--out", args.out, "Directory to write the host's files to")->required();
  add_days(*issue, args);
  issue->callback([&args] { args.name = "issue"; });

  CLI::App* check = security->add_subcommand(
      "check",
      "Check a security directory's identities as masters and workers will (exit 2 if "
      "unusable)");
  check->add_option("directory", args.directory, "Security directory")->required();
  check
      ->add_option("--domain", args.domain,
                   "The DDS domain they must cover (default: the governance's)")
      ->check(CLI::Range(0, 230))
      ->each([&args](const std::string&) { args.domain_given = true; });
  check->callback([&args] { args.name = "check"; });
}

int security_command(const SecurityArgs& args) {
  const dds::Validity validity = dds::valid_for(std::chrono::days(args.days));
  if (args.name == "init") {
    dds::create_security_directory(args.directory, args.domain, validity);
    fmt::print(
        "{}: a CA, the governance of DDS domain {}, and the identities master/ and worker/ "
        "(valid {} days)\n"
        "masters: evaluator.security={}; workers: evocpg worker --security {}; keep ca.key on "
        "this host only\n",
        args.directory, args.domain, args.days, args.directory, args.directory);
    return 0;
  }
  if (args.name == "issue") {
    try {
      dds::issue_identity(args.directory, role_named(args.role), args.identity, args.out, validity);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    fmt::print("{}: the {} identity {} (valid {} days); copy the directory to its host\n", args.out,
               args.role, args.identity, args.days);
    return 0;
  }
  return check(args);
}

}  // namespace evocpg::cli
