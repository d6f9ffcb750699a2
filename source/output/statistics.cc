#include <dilatant/output/statistics.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace dilatant
{
  namespace
  {
    constexpr unsigned int precision = 8;
  }

  void
  Statistics::add(const std::string &column, const unsigned long long value)
  {
    table.add_value(column, value);
  }



  void
  Statistics::add(const std::string &column,
                  const double       value,
                  const bool         scientific)
  {
    table.add_value(column, value);
    table.set_precision(column, precision);
    table.set_scientific(column, scientific);
  }



  void
  Statistics::add(const std::string &column, const std::string &value)
  {
    // One token per value, so that the columns split at white space.
    std::string token = value.empty() ? "-" : value;
    std::replace(token.begin(), token.end(), ' ', '_');
    table.add_value(column, token);
  }



  void
  Statistics::write(const std::string &filename) const
  {
    const std::string temporary = filename + ".tmp";
    {
      std::ofstream out(temporary);
      table.write_text(out,
                       dealii::TableHandler::table_with_separate_column_description);
      if (!out)
        throw std::runtime_error("Could not write the statistics file '" +
                                 temporary + "'.");
    }
    if (std::rename(temporary.c_str(), filename.c_str()) != 0)
      throw std::runtime_error("Could not rename '" + temporary + "' to '" +
                               filename + "'.");
  }
} // namespace dilatant
