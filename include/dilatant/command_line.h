#ifndef dilatant_command_line_h
#define dilatant_command_line_h

#include <mpi.h>

#include <ostream>
#include <string>
#include <vector>

namespace dilatant
{
  /** Exit codes of the executable. */
  namespace ExitCode
  {
    constexpr int success     = 0;
    constexpr int run_failed  = 1;
    constexpr int bad_input   = 2;
  } // namespace ExitCode

  /**
   * The whole command line of the executable, without the program name:
   *   FILE.prm                  run the scene
   *   --validate FILE.prm       check every entry, write nothing
   *   --print-parameters [prm|json]   all entries with defaults and docs
   *   --help
   * MPI must be initialised. Messages go to @p out and @p err on rank 0 of
   * @p comm only. Returns the exit code.
   */
  int
  run_command_line(const std::vector<std::string> &arguments,
                   const MPI_Comm                  comm,
                   std::ostream                   &out,
                   std::ostream                   &err);
} // namespace dilatant

#endif
