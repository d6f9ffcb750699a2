#ifndef dilatant_output_statistics_h
#define dilatant_output_statistics_h

#include <deal.II/base/table_handler.h>

#include <cstddef>
#include <string>
#include <vector>

namespace dilatant
{
  /**
   * The statistics table: one row per time step, one column per quantity,
   * written as a text file whose header is a numbered column legend (ASPECT
   * style) and as a CSV file with one header line of the column names (with
   * their units). Every value in it is a global quantity, so a run on any
   * number of MPI ranks writes the same table.
   */
  class Statistics
  {
  public:
    /**
     * Add a value to the current row; a column's first value declares it,
     * a row is complete when every column has a value.
     */
    void
    add(const std::string &column, const unsigned long long value);
    void
    add(const std::string &column, const double value, const bool scientific = true);
    /** A text value; blanks become '_' so that each value is one word. */
    void
    add(const std::string &column, const std::string &value);

    /**
     * Write the whole table to @p filename through a temporary file and a
     * rename, so that the file on disk is always a complete table.
     */
    void
    write(const std::string &filename) const;

    /**
     * Write the rows added since the last call to the CSV file @p filename
     * (all of it, through a temporary file, the first time and whenever a
     * column was added since).
     */
    void
    write_csv(const std::string &filename);

  private:
    /** Set @p column of the CSV row (a new row when it is set already). */
    void
    set_csv_value(const std::string &column, const std::string &text);

    dealii::TableHandler                  table;
    std::vector<std::string>              csv_columns;
    std::vector<std::vector<std::string>> csv_rows;
    std::size_t                           csv_rows_written    = 0;
    std::size_t                           csv_columns_written = 0;
  };
} // namespace dilatant

#endif
