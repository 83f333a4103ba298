#pragma once
// Process exit codes of gap8sim besides the simulated program's own.
namespace gap8::cli {
inline constexpr int kExitUsage = 2;     ///< bad command line, configuration or input file
inline constexpr int kExitFault = 3;     ///< the program stopped on an unhandled trap
inline constexpr int kExitMaxCycles = 4; ///< --max-cycles reached before the program ended
inline constexpr int kExitDeadlock = 5;  ///< every core sleeps and nothing is pending that could wake one
} // namespace gap8::cli
