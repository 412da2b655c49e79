// despin topology launch|tables|write|governance|permissions: the texts made from
// deploy/topology/despin.topology (the launch description and the tables of docs/dds.md,
// printed or rewritten in a checkout; the DDS Security governance and a process's permissions
// document, printed for deploy/security/make-pki.sh to sign).
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_common.hpp"
#include "mission/outputs/mission_outputs.hpp"
#include "topology/topology_docs.hpp"
#include "topology/topology_security.hpp"

namespace despin::cli {

namespace {
struct TopologyArgs {
  std::string what;
  std::string checkout = ".";
  std::string process, subject, domains = "0-230";
  topology::GrantValidity validity;
};

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

int write_into(const std::string& checkout) {
  const std::string launch = checkout + "/deploy/launch/despin-distributed.launch";
  const std::string dds_md = checkout + "/docs/dds.md";
  std::string doc = read_file(dds_md);
  doc = topology::replace_marked_block(doc, "types", topology::types_table_markdown());
  doc = topology::replace_marked_block(doc, "profiles", topology::profiles_table_markdown());
  mission::write_file_atomically(dds_md, doc);
  mission::write_file_atomically(launch, topology::launch_file_text());
  std::cout << "wrote " << launch << " and the tables of " << dds_md << "\n";
  return 0;
}
}  // namespace

void add_topology_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<TopologyArgs>();
  auto* cmd = app.add_subcommand("topology", "texts made from deploy/topology/despin.topology");
  cmd->add_option("WHAT", a->what, "launch: the launch description; tables: docs/dds.md's tables; "
                                   "write: rewrite both in the checkout")
      ->required()->check(CLI::IsMember({"launch", "tables", "write", "governance", "permissions"}));
  cmd->add_option("--checkout", a->checkout, "source checkout for write")->capture_default_str();
  cmd->add_option("--process", a->process, "permissions: the topology process whose grants to print");
  cmd->add_option("--subject", a->subject, "permissions: its certificate's subject, e.g. CN=despin-twin,O=despin,C=NL");
  cmd->add_option("--domains", a->domains, "governance, permissions: DDS domain ids covered, MIN-MAX")
      ->capture_default_str();
  cmd->add_option("--not-before", a->validity.not_before, "permissions: grant valid from (UTC)")->capture_default_str();
  cmd->add_option("--not-after", a->validity.not_after, "permissions: grant valid until (UTC)")->capture_default_str();
  cmd->callback([&run, a] {
    run = [a] {
      return guarded("topology", [a] {
        if (a->what == "launch") std::cout << topology::launch_file_text();
        if (a->what == "tables")
          std::cout << topology::types_table_markdown() << "\n" << topology::profiles_table_markdown();
        if (a->what == "write") return write_into(a->checkout);
        if (a->what == "governance") std::cout << topology::governance_xml(topology::parse_domain_range(a->domains));
        if (a->what == "permissions") {
          if (a->process.empty() || a->subject.empty())
            throw std::invalid_argument("topology permissions needs --process NAME and --subject SUBJECT");
          std::cout << topology::permissions_xml(topology::process(a->process), a->subject,
                                                 topology::parse_domain_range(a->domains), a->validity);
        }
        return 0;
      });
    };
  });
}

}  // namespace despin::cli
