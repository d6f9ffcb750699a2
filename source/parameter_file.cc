#include <dilatant/input_error.h>
#include <dilatant/parameter_file.h>

#include <deal.II/base/exceptions.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace dilatant
{
  void
  require_entry(const bool         condition,
                const std::string &entry,
                const std::string &value,
                const std::string &requirement)
  {
    if (!condition)
      throw InputError("The entry '" + entry + "' has the value " + value +
                       ", but " + requirement + ".");
  }



  std::string
  format_number(const double value)
  {
    std::ostringstream text;
    text << value;
    return text.str();
  }



  std::string
  exception_message(const std::exception &exc)
  {
    if (const auto *deal_exc = dynamic_cast<const dealii::ExceptionBase *>(&exc))
      {
        std::ostringstream text;
        deal_exc->print_info(text);
        std::string message = text.str();
        // deal.II indents its messages and ends them with blank lines.
        const auto first = message.find_first_not_of(" \n\t");
        const auto last  = message.find_last_not_of(" \n\t");
        return first == std::string::npos ?
                 std::string(deal_exc->get_exc_name()) :
                 message.substr(first, last - first + 1);
      }
    return exc.what();
  }



  void
  read_parameter_file(dealii::ParameterHandler &prm,
                      const std::string        &filename)
  {
    namespace fs = std::filesystem;
    std::error_code error;
    if (!fs::exists(filename, error))
      throw InputError("The parameter file '" + filename +
                       "' does not exist.");
    if (!fs::is_regular_file(filename, error))
      throw InputError("The parameter file '" + filename +
                       "' is not a regular file.");
    if (!std::ifstream(filename))
      throw InputError("The parameter file '" + filename +
                       "' cannot be opened for reading.");

    try
      {
        prm.parse_input(filename, "", false, true);
      }
    catch (const std::exception &exc)
      {
        std::string message = exception_message(exc);
        // deal.II 9.4 drops the '>' after the file name in one message.
        const std::string broken = "of file <" + filename + ":";
        if (const auto at = message.find(broken); at != std::string::npos)
          message.replace(at, broken.size(), "of file <" + filename + ">:");
        throw InputError(message);
      }
  }
} // namespace dilatant
