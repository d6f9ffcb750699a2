#ifndef dilatant_input_error_h
#define dilatant_input_error_h

#include <stdexcept>
#include <string>

namespace dilatant
{
  /**
   * Bad user input: a parameter file that cannot be read or parsed, an entry
   * out of range, or entries that contradict each other. The message names
   * the entry and what is allowed; the command line adds the file name.
   * Thrown before anything is written, so a rejected run leaves no output.
   */
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /**
   * Throw an InputError unless @p condition holds. @p entry is the full path
   * of the entry ("Geometry/Column length"), @p value its value as read and
   * @p requirement what is allowed, in words.
   */
  void
  require_entry(const bool         condition,
                const std::string &entry,
                const std::string &value,
                const std::string &requirement);

  /** A number as a user would write it: shortest form, 6 digits. */
  std::string
  format_number(const double value);
} // namespace dilatant

#endif
