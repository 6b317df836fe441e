#pragma once
/// Test faults: named points in the code where a crash could leave state torn, and a way for
/// tests to kill the process exactly there (docs/RELIABILITY.md).
///
/// Code marks such a place with `gin::fault::point("checkpoint.tmp_renamed")` (names are
/// `component.event`). Nothing happens unless the environment asks for it:
///
///   GIN_FAULT_KILL_AT=NAME:N   the N-th time (N >= 1) the point NAME is reached, the process
///                              raises SIGKILL on itself: no destructor, no flush, no handler
///                              runs, as with a power cut or the OOM killer
///   GIN_FAULT_SIGNAL_AT=NAME:N:SIGNAL   the N-th time the point NAME is reached, the process
///                              raises SIGNAL on itself with its default action restored
///                              (SIGNAL: a name such as ABRT, SEGV, KILL, or SIGABRT, or a
///                              number): an abort() or a segmentation fault as a crashing
///                              library gives them, at a chosen place
///   GIN_FAULT_TRACE=FILE       every point reached appends one line `NAME` to FILE (written
///                              with O_APPEND, one write per line, so it survives the kill);
///                              tests read it to learn which points a run reaches, in order
///
/// A program that starts a helper process again after it died (the environment's simulator
/// worker, envs/worker_process.h) passes GIN_FAULT_KILL_AT and GIN_FAULT_SIGNAL_AT to the first
/// helper it starts only, so that a fault fires once per run, not once per helper.
///
/// The variables are read once, at the first point reached; unset, a point costs one load of a
/// cached flag. This is the one place for test faults; it is never used to handle real errors.
///
/// Test faults that are not a point (the training runner's, experiments/training_faults.h) are
/// settings read here too, with setting():
///   GIN_FAULT_SUMO_STEP=k      episode step k fails like SUMO raising
///   GIN_FAULT_SUMO_KIND=throw  ... with step() throwing instead (default: "error")
///   GIN_FAULT_LOSS_STEP=k      from env step k on rewards are 1e38 (the critic loss overflows)
///   GIN_FAULT_ABORT_STEP=k     the learner aborts at env step k (first attempt only)
///   GIN_FAULT_SEED=s           the settings above apply only to the run with root seed s
#include <string>

namespace gin::fault {

/// Name of the variable that selects the kill point ("NAME:N").
inline constexpr const char* kKillAtVariable = "GIN_FAULT_KILL_AT";
/// Name of the variable that selects the signal point ("NAME:N:SIGNAL").
inline constexpr const char* kSignalAtVariable = "GIN_FAULT_SIGNAL_AT";
/// Name of the variable that names the trace file.
inline constexpr const char* kTraceVariable = "GIN_FAULT_TRACE";

/// Reaches the named point: appends it to the trace and counts it; raises SIGKILL on the
/// N-th hit of the point named by GIN_FAULT_KILL_AT, the chosen signal on the N-th hit of the
/// point named by GIN_FAULT_SIGNAL_AT. Throws gin::Error naming the variable when one is
/// malformed or the trace file cannot be opened.
void point(const char* name);

/// How often the point named by GIN_FAULT_KILL_AT has been reached (0 when none is named).
long kill_point_hits();

/// The signal number of a name ("ABRT", "SIGSEGV") or number ("6"); -1 when unknown.
int signal_from_name(const std::string& name);

/// The test-fault setting GIN_FAULT_<NAME> ("SUMO_STEP", ...) as a number >= 0; -1 when unset
/// or empty. Throws gin::Error naming the variable when it is not a non-negative integer.
long setting(const char* name);
/// The same setting as text ("" when unset).
std::string text_setting(const char* name);

/// Reads the variables again and resets the hit count, for tests that change the environment
/// after a point was reached. Not thread-safe: call it while no other thread reaches a point.
void reload_from_environment();

}  // namespace gin::fault
