// A helper process for liveliness_test: publishes the IdClaim of one robot
// (the one topic with liveliness)
// every 50 ms on the loopback profile until SIGTERM or SIGINT.
//   transport_test_peer DOMAIN_ID ROBOT_ID
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "umbra/transport/convert.h"
#include "umbra/transport/participant.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;

void OnSignal(int /*signal*/) { g_stop = 1; }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s DOMAIN_ID ROBOT_ID\n", argv[0]);
    return 2;
  }
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGINT, OnSignal);
  using namespace umbra::transport;
  ParticipantOptions options;
  options.domain_id = std::atoi(argv[1]);
  options.name = std::string("peer ") + argv[2];
  options.profile = kLocalProfile;
  Participant participant(options);
  auto writer = participant.CreateWriter<umbra::msg::IdClaim>();
  umbra::msg::IdClaim state;
  state.claimant("peer");
  state.id(std::atoi(argv[2]));
  while (!g_stop) {
    state.stamp_ns(NowNs());
    writer->Write(state);
    // The publishing rate, not synchronisation.
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}
