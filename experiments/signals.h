#pragma once
/// SIGINT/SIGTERM handling for long commands: the first signal asks the loop to stop at the
/// next safe point (the end of the current episode, then a checkpoint); a second one asks it to
/// stop now (checkpoint at once).
namespace gin::experiments {

enum class StopRequest { kNone = 0, kAtEpisodeEnd = 1, kNow = 2 };

/// Installs the handlers (idempotent). Safe to call from any command.
void install_stop_handlers();
/// What has been asked so far.
StopRequest stop_requested();
/// For tests and for restoring state: forget earlier signals.
void clear_stop_request();

}  // namespace gin::experiments
