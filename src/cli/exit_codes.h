// The process exit codes shared by every wiresim command (README "Commands", each `--help`).
#pragma once

namespace wiresim {

inline constexpr int kExitOk = 0;
inline constexpr int kExitLimitViolated = 1;  // a limit or an acceptance bound is violated
inline constexpr int kExitBadInput = 2;       // bad job, arguments or results file; nothing written
inline constexpr int kExitSolverFailure = 3;  // a step did not converge; converged steps are kept
inline constexpr int kExitOutputError = 4;  // the output cannot be written (path and reason named)

}  // namespace wiresim
