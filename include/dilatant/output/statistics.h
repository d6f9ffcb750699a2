#ifndef dilatant_output_statistics_h
#define dilatant_output_statistics_h

#include <deal.II/base/table_handler.h>

#include <string>

namespace dilatant
{
  /**
   * The statistics table: one row per time step, one column per quantity,
   * written as a text file whose header is a numbered column legend (ASPECT
   * style). Every value in it is a global quantity, so a run on any number of
   * MPI ranks writes the same table.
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

  private:
    dealii::TableHandler table;
  };
} // namespace dilatant

#endif
