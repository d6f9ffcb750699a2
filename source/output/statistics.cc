#include <dilatant/output/output_directory.h>
#include <dilatant/output/statistics.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace dilatant
{
  namespace
  {
    constexpr unsigned int precision = 8;

    /** A CSV field: quoted when it holds a comma or a quote. */
    std::string
    csv_field(const std::string &text)
    {
      if (text.find_first_of(",\"") == std::string::npos)
        return text;
      std::string quoted = "\"";
      for (const char c : text)
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
      return quoted + '"';
    }

    void
    write_csv_rows(std::ostream &out, const std::vector<std::vector<std::string>> &rows,
                   const std::size_t first, const std::size_t columns)
    {
      for (std::size_t r = first; r < rows.size(); ++r)
        for (std::size_t c = 0; c < columns; ++c)
          out << (c < rows[r].size() ? rows[r][c] : std::string()) << (c + 1 < columns ? ',' : '\n');
    }
  }

  void
  Statistics::add(const std::string &column, const unsigned long long value)
  {
    table.add_value(column, value);
    set_csv_value(column, std::to_string(value));
  }



  void
  Statistics::add(const std::string &column,
                  const double       value,
                  const bool         scientific)
  {
    table.add_value(column, value);
    table.set_precision(column, precision);
    table.set_scientific(column, scientific);
    std::ostringstream text;
    if (scientific)
      text << std::scientific;
    text << std::setprecision(precision) << value;
    set_csv_value(column, text.str());
  }



  void
  Statistics::add(const std::string &column, const std::string &value)
  {
    // One token per value, so that the columns split at white space.
    std::string token = value.empty() ? "-" : value;
    std::replace(token.begin(), token.end(), ' ', '_');
    table.add_value(column, token);
    set_csv_value(column, csv_field(token));
  }



  void
  Statistics::set_csv_value(const std::string &column, const std::string &text)
  {
    const auto found = std::find(csv_columns.begin(), csv_columns.end(), column);
    const std::size_t index = found - csv_columns.begin();
    if (found == csv_columns.end())
      csv_columns.push_back(column);
    if (csv_rows.empty() || (index < csv_rows.back().size() && !csv_rows.back()[index].empty()))
      csv_rows.emplace_back();
    if (csv_rows.back().size() <= index)
      csv_rows.back().resize(index + 1);
    csv_rows.back()[index] = text;
  }



  void
  Statistics::write_csv(const std::string &filename)
  {
    if (csv_columns_written == csv_columns.size() && csv_rows_written > 0)
      {
        std::ofstream out(filename, std::ios::app);
        write_csv_rows(out, csv_rows, csv_rows_written, csv_columns.size());
        if (!out)
          throw std::runtime_error("Could not write the statistics file '" + filename + "'.");
      }
    else
      {
        write_whole_file(filename, [this](std::ostream &out) {
          for (std::size_t c = 0; c < csv_columns.size(); ++c)
            out << csv_field(csv_columns[c]) << (c + 1 < csv_columns.size() ? ',' : '\n');
          write_csv_rows(out, csv_rows, 0, csv_columns.size());
        });
        csv_columns_written = csv_columns.size();
      }
    csv_rows_written = csv_rows.size();
  }



  void
  Statistics::write(const std::string &filename) const
  {
    write_whole_file(filename, [this](std::ostream &out) {
      table.write_text(out, dealii::TableHandler::table_with_separate_column_description);
    });
  }
} // namespace dilatant
