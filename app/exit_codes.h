// The occsim command's exit codes (docs/exit-codes.md lists them for users).
#pragma once

namespace occsim::app {

inline constexpr int kExitOk = 0;
// occsim plot only: the plots could not be drawn (matplotlib missing or failing); the run or
// sweep they were for is untouched.
inline constexpr int kExitNoPlots = 1;
inline constexpr int kExitBadInput = 2;  // bad command line, scene or anthropometry: no output
// The simulation became unstable (a NaN or a runaway speed): the outputs up to that instant are
// written and summary.json says "complete": false.
inline constexpr int kExitUnstable = 3;
// An output could not be written (a path under a regular file, a folder that cannot be written,
// a full disk, a file-size limit, a folder removed meanwhile): the unfinished outputs are
// removed, an earlier complete run in the folder is kept.
inline constexpr int kExitOutputFailed = 4;
// The program could not go on: memory ran out, no OpenGL context could be made, or an internal
// error (a bug: the message says which). Unfinished outputs are removed as for 4.
inline constexpr int kExitFailed = 5;
// 128 + N: stopped by signal N (SIGINT 130, SIGTERM 143); unfinished outputs removed.
inline constexpr int kExitSignalBase = 128;

}  // namespace occsim::app
