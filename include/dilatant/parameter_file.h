#ifndef dilatant_parameter_file_h
#define dilatant_parameter_file_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace dilatant
{
  /**
   * Read @p filename (.prm or .json) into @p prm, whose entries must all be
   * declared already. Every failure (missing or unreadable file, unknown
   * subsection or entry, a value that does not match its pattern) becomes an
   * InputError whose message names the file, the line and the entry.
   */
  void
  read_parameter_file(dealii::ParameterHandler &prm,
                      const std::string        &filename);

  /**
   * The text of a deal.II exception without its source-location header, or
   * what() for any other exception.
   */
  std::string
  exception_message(const std::exception &exc);
} // namespace dilatant

#endif
