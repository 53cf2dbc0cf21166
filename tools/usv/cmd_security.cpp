// usv security: SROS2-style keystores for DDS Security (`ros2 security create_keystore`,
// `create_enclave`), made with libcrypto (common/keystore). Nodes use them with
// ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE=DIR (common/dds/include/usv/dds/security.hpp).
#include <iostream>

#include "commands.hpp"
#include "usv/cli/args.hpp"
#include "usv/dds/security.hpp"
#include "usv/keystore/keystore.hpp"

namespace usv::tools {

namespace {

int create_keystore(const Args& argv) {
  cli::ArgParser args(
      "usv security create-keystore",
      "Creates a keystore: a CA (identity and permissions), the governance signed by it.");
  args.positional("DIR", "keystore folder (created if missing; must not hold a keystore)");
  args.parse(argv);
  keystore::create_keystore(args.get("DIR"));
  std::cout << "created keystore " << args.get("DIR") << "\n";
  return 0;
}

int create_enclave(const Args& argv) {
  cli::ArgParser args(
      "usv security create-enclave",
      "Creates enclaves in a keystore: key, certificate and signed permissions of each.");
  args.positional("DIR", "keystore folder (usv security create-keystore)");
  args.positional("NAME", "enclave, e.g. /usv/chart_node (usv security list-enclaves)");
  args.rest("NAME...", "more enclaves");
  args.parse(argv);
  std::vector<std::string> names{args.get("NAME")};
  names.insert(names.end(), args.rest_values().begin(), args.rest_values().end());
  for (const auto& name : names) {
    keystore::create_enclave(args.get("DIR"), name);
    std::cout << "created enclave " << name << " in " << args.get("DIR") << "\n";
  }
  return 0;
}

int list_enclaves(const Args& argv) {
  cli::ArgParser args("usv security list-enclaves",
                      "Lists the enclaves and the topics each may publish and subscribe.");
  args.parse(argv);
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& t : v) s += (s.empty() ? "" : " ") + t;
    return s.empty() ? std::string("-") : s;
  };
  for (const auto& p : dds::enclave_policies()) {
    std::cout << p.enclave << "\n  publish:   " << join(p.publish)
              << "\n  subscribe: " << join(p.subscribe) << "\n";
  }
  return 0;
}

}  // namespace

int run_security(const Args& args) {
  static const char* usage =
      "usage: usv security SUBVERB [options]   (usv security SUBVERB --help for each)\n\n"
      "subverbs:\n"
      "  create-keystore DIR         a CA and the signed governance\n"
      "  create-enclave DIR NAME...  an enclave's key, certificate and signed permissions\n"
      "  list-enclaves               who may publish and subscribe what\n";
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  const Args rest(args.begin() + 1, args.end());
  if (args[0] == "create-keystore") return create_keystore(rest);
  if (args[0] == "create-enclave") return create_enclave(rest);
  if (args[0] == "list-enclaves") return list_enclaves(rest);
  std::cerr << "usv security: unknown subverb \"" << args[0] << "\"\n" << usage;
  return 2;
}

}  // namespace usv::tools
