#ifndef dilatant_output_output_directory_h
#define dilatant_output_output_directory_h

#include <mpi.h>

#include <functional>
#include <ostream>
#include <string>

namespace dilatant
{
  /**
   * Throw an InputError naming the entry 'Output directory' unless
   * @p directory exists as a writable directory or can be created (its
   * nearest existing ancestor is a writable directory). Creates nothing.
   */
  void
  check_output_directory(const std::string &directory);

  /**
   * Create @p directory (and its parents) on rank 0 of @p comm; every rank
   * throws the same InputError if that failed.
   */
  void
  create_output_directory(const std::string &directory, const MPI_Comm comm);

  /**
   * Write @p filename whole: @p write fills a temporary file, which then
   * replaces it by a rename, so that the file on disk is always complete.
   * Throws std::runtime_error if either fails.
   */
  void
  write_whole_file(const std::string &filename, const std::function<void(std::ostream &)> &write);
} // namespace dilatant

#endif
