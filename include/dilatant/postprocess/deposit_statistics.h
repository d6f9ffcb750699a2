#ifndef dilatant_postprocess_deposit_statistics_h
#define dilatant_postprocess_deposit_statistics_h

#include <dilatant/postprocess/postprocessor.h>

#include <deal.II/base/parameter_handler.h>

namespace dilatant
{
  /** Entries of subsection "Deposit" (DepositStatistics). */
  struct DepositSettings
  {
    bool   report_front    = false;
    double solid_fraction  = 0.25;
    double front_thickness = 1e-3;
  };

  /**
   * The deposit of a collapsing column: its thickness in every column of
   * cells (the cells with phi at least a threshold, stacked) and the front,
   * the right edge of the last column of cells thicker than a threshold.
   * Entries of subsection "Deposit". Uniform meshes (columns of cells
   * aligned in x).
   */
  template <int dim>
  class DepositStatistics : public Postprocessor<dim>
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);
    static DepositSettings
    parse_parameters(dealii::ParameterHandler &prm);

    explicit DepositStatistics(const DepositSettings &settings)
      : settings(settings)
    {}
    void
    execute(const StepRecord<dim> &, Statistics &, dealii::ConditionalOStream &) override;

  private:
    const DepositSettings settings;
  };
} // namespace dilatant

#endif
