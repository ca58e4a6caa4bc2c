#pragma once
// The `classmate eval` subcommands, one file each. argv[0] is the
// subcommand's name; each returns the exit code (0 success, 1 failure, 2 bad usage).

#include <cmath>

namespace classmate::cli {

int RunEvalRelations(int argc, char** argv);
int RunEvalAte(int argc, char** argv);
int RunEvalMap(int argc, char** argv);
int RunEvalRgbd(int argc, char** argv);
int RunEvalCamera(int argc, char** argv);

/// `v` rounded to 1 / per_unit (1e6: micrometres), as the double nearest the
/// rounded decimal, which JSON then prints short.
inline double Rounded(double v, double per_unit) { return std::round(v * per_unit) / per_unit; }

/// "start" or "world" (the value of --frame) as "anchored at the robot's
/// true start"; false for anything else, which the caller reports as bad usage.
bool ParseFrame(const char* value, bool* at_start);

}  // namespace classmate::cli
