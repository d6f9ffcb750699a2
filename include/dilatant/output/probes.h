#ifndef dilatant_output_probes_h
#define dilatant_output_probes_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <string>
#include <vector>

namespace dilatant
{
  /**
   * Point probes of the excess pore pressure, e.g. the basal pressure
   * sensors of an experiment: subsection "Probes". Each probe becomes a
   * column of the statistics.
   */
  template <int dim>
  class Probes
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    const std::vector<dealii::Point<dim>> &
    points() const
    {
      return pressure_points;
    }

    /** Where probe @p i is, as written in the entry, e.g. "(0.02, 0)". */
    const std::string &
    location(const unsigned int i) const
    {
      return names[i];
    }

    /** Column name of probe @p i, e.g. "Pore pressure at (0.02, 0) (Pa)". */
    std::string
    column(const unsigned int i) const;

    /**
     * The pore pressure (component 2 dim of the ghosted @p solution) at
     * every probe, the same on all ranks.
     */
    std::vector<double>
    pore_pressure(const dealii::DoFHandler<dim>             &dof_handler,
                  const dealii::TrilinosWrappers::MPI::Vector &solution) const;

  private:
    std::vector<dealii::Point<dim>> pressure_points;
    std::vector<std::string>        names;
  };
} // namespace dilatant

#endif
