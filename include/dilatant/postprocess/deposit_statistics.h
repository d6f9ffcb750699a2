#ifndef dilatant_postprocess_deposit_statistics_h
#define dilatant_postprocess_deposit_statistics_h

#include <dilatant/postprocess/deposit_profile.h>
#include <dilatant/postprocess/postprocessor.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace dilatant
{
  /** Entries of subsection "Deposit" (DepositStatistics). */
  struct DepositSettings
  {
    bool                report_front    = false;
    double              solid_fraction  = 0.25;
    double              front_thickness = 1e-3;
    std::vector<double> profile_times;

    /** Whether a scene asks for any deposit measure. */
    bool
    enabled() const
    {
      return report_front || !profile_times.empty();
    }
  };

  /** One column of cells: its left and right edges and its deposit height (m). */
  struct DepositColumn
  {
    double x_left, x_right, height;
  };

  /**
   * The deposit of a collapsing column, per column of cells: its height, the
   * phi = 'Solid fraction threshold' isoline (phi interpolated linearly
   * between the centres of the cells of the column, the upper crossing; the
   * top of the highest cell where that cell is at or above the threshold).
   * From it the front, the right edge of the last column whose deposit is
   * thicker than 'Front thickness' (a statistics column and a log line),
   * and the deposit profile at the listed times (deposit_profiles.csv).
   * On a locally refined mesh the columns are those of the finest cells;
   * a coarser cell counts in each column it spans.
   */
  template <int dim>
  class DepositStatistics : public Postprocessor<dim>
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);
    static DepositSettings
    parse_parameters(dealii::ParameterHandler &prm);

    DepositStatistics(const DepositSettings &settings, const std::string &output_directory)
      : settings(settings)
      , profile_file(output_directory + "/deposit_profiles.csv")
    {}
    void
    execute(const StepRecord<dim> &, Statistics &, dealii::ConditionalOStream &) override;

  private:
    /** The deposit height of every column of cells, left to right. */
    std::vector<DepositColumn>
    profile(const TransportSystem<dim> &transport) const;
    /** Append the profile of @p time to the file (rank 0). */
    void
    write_profile(const double time, const std::vector<DepositColumn> &columns);

    const DepositSettings settings;
    const std::string     profile_file;
    unsigned int          profiles_written = 0;
    std::string           profile_rows;
  };
} // namespace dilatant

#endif
