#pragma once
// The subcommands of gap8sim; each parses its own options and returns the exit code.
namespace gap8::cli {
int exec_command(int argc, char** argv);
int print_config_command(int argc, char** argv);
int plan_command(int argc, char** argv);
int infer_command(int argc, char** argv);
int run_command(int argc, char** argv);
/// gap8sim regress record|check (sim/cli/regress_command.cpp), dispatching to the two below.
int regress_command(int argc, char** argv);
int regress_record(int argc, char** argv); ///< sim/cli/regress_record.cpp
int regress_check(int argc, char** argv);  ///< sim/cli/regress_check.cpp
/// gap8sim sweep, sweep merge, sweep plot (sim/cli/sweep_command.cpp).
int sweep_command(int argc, char** argv);
int trace_command(int argc, char** argv);
/// gap8sim trace compare (sim/cli/trace_compare_command.cpp), dispatched by trace_command.
int trace_compare_command(int argc, char** argv);
} // namespace gap8::cli
