#include "umbra/app/flags.h"

namespace umbra::app {

void AddDdsFlags(CLI::App& command, transport::DdsFlags& flags) {
  command.add_option("--domain", flags.domain, "DDS domain id (default: env UMBRA_DOMAIN, else 0)");
  command.add_option("--transport", flags.transport,
                     "local (loopback + shared memory, default) or network, or a profile name");
  command.add_option("--profiles", flags.profiles, "Fast DDS XML profiles file");
  command.add_option(
      "--secure", flags.secure,
      "DDS Security: a keystore or bundle of `umbra keys` (default: env UMBRA_SECURE, else plain)");
}

}  // namespace umbra::app
