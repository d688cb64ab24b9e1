#include "StopSignal.hpp"

#include <csignal>

namespace sph::scenes {

namespace {

volatile std::sig_atomic_t receivedStopSignal = 0;

extern "C" void recordStopSignal(int signal) {
  receivedStopSignal = signal;
  std::signal(signal, SIG_DFL);  // a second Ctrl-C ends the process at once
}

}  // namespace

void catchStopSignals() {
  std::signal(SIGINT, recordStopSignal);
  std::signal(SIGTERM, recordStopSignal);
}

int stopSignal() { return receivedStopSignal; }

std::string signalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace sph::scenes
