#pragma once
/// SIGINT and SIGTERM ask a run to stop: the handler only records the signal,
/// the runner finishes the step it is in, writes a checkpoint and a run.json
/// marked "interrupted", and the scene exits with 128 + the signal (130 for
/// Ctrl-C, 143 for SIGTERM). A second signal stops at once (default action).

#include <string>

namespace sph::scenes {

/// Installs the handlers for SIGINT and SIGTERM (idempotent).
void catchStopSignals();

/// The signal that asked the run to stop, 0 if none has.
int stopSignal();

/// "SIGINT", "SIGTERM", or "signal N".
std::string signalName(int signal);

}  // namespace sph::scenes
