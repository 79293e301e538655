// SIGINT and SIGTERM as a request to stop: the first is noted for the command to stop where it
// safely can, a second ends the process.
#pragma once

namespace shadecheck {

/// Installs the handlers for SIGINT and SIGTERM: the first such signal makes Interrupted() true,
/// a second one ends the process by that signal.
void CatchInterrupts();

/// Whether SIGINT or SIGTERM arrived since CatchInterrupts(). Safe to call from any thread.
bool Interrupted();

}  // namespace shadecheck
