// usv launch FILE.yaml [name:=value ...]: starts a graph of nodes as processes.
#include <unistd.h>

#include <climits>
#include <iostream>

#include "commands.hpp"
#include "usv/cli/args.hpp"
#include "usv/launch/launcher.hpp"

namespace usv::tools {

namespace {
std::string own_bin_dir() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  buf[n] = '\0';
  return std::filesystem::path(buf).parent_path().string();
}

int resolve_domain(const std::optional<std::string>& cli) {
  std::string text =
      cli ? *cli : (std::getenv("ROS_DOMAIN_ID") ? std::getenv("ROS_DOMAIN_ID") : "0");
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end || v < 0 || v > 232) {
    throw cli::UsageError(std::string(cli ? "--domain" : "ROS_DOMAIN_ID") +
                          ": expected 0..232, got \"" + text + "\"");
  }
  return static_cast<int>(v);
}
}  // namespace

int run_launch(const Args& argv) {
  cli::ArgParser args(
      "usv launch",
      "Starts the nodes of a launch file as separate processes; stops them together.");
  args.positional("FILE.yaml", "launch file");
  args.rest("name:=value", "launch argument overrides");
  args.option("--domain", "ID", "DDS domain for every node (default: ROS_DOMAIN_ID, else 0)");
  args.option("--out", "DIR", "output folder for $(out)", "runs/latest");
  args.option("--grace-ms", "MS", "how long nodes get to stop before SIGTERM, then SIGKILL",
              "5000");
  args.parse(argv);

  launch::SubstitutionContext ctx;
  ctx.share_dir = USV_SOURCE_DIR;
  ctx.bin_dir = own_bin_dir();
  // std::filesystem::absolute throws filesystem_error for an empty path.
  if (args.get("--out").empty()) args.fail("--out: expected a folder, got an empty path");
  // A file there failed only in the logger, which was respawned three times before the graph gave
  // up.
  if (std::error_code ec; std::filesystem::exists(args.get("--out"), ec) &&
                          !std::filesystem::is_directory(args.get("--out"), ec))
    args.fail("--out: " + args.get("--out") + " is a file; expected a folder");
  ctx.out_dir = std::filesystem::absolute(args.get("--out")).string();
  ctx.domain_id = resolve_domain(args.get_optional("--domain"));
  for (const auto& kv : args.rest_values()) {
    const auto pos = kv.find(":=");
    if (pos == std::string::npos || pos == 0) args.fail("expected name:=value, got \"" + kv + "\"");
    ctx.argument_overrides[kv.substr(0, pos)] = kv.substr(pos + 2);
  }
  auto description = launch::load_launch_file(args.get("FILE.yaml"), ctx);
  launch::resolve_executables(description, ctx.bin_dir);

  launch::LauncherOptions options;
  options.domain_id = ctx.domain_id;
  // At most a day: compared in nanoseconds, 9e18 ms overflowed and every node was sent SIGTERM at
  // once.
  options.grace = std::chrono::milliseconds(args.get_int_between("--grace-ms", 100, 86'400'000));
  launch::Launcher launcher(std::move(description), options);
  const int rc = launcher.run();
  for (const auto& e : launcher.exits()) {
    if (!e.ok()) std::cout << "[launch] node " << e.name << " failed: " << e.how() << "\n";
  }
  std::cout << "[launch] " << (rc == 0 ? "graph finished" : "graph failed") << "\n";
  return rc;
}

}  // namespace usv::tools
