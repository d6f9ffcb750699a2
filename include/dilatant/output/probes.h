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
   * Point probes, subsection "Probes": the excess pore pressure (e.g. the
   * basal pressure sensors of an experiment) and the solid velocity (e.g.
   * the surface velocity of a layer). Each value becomes a column of the
   * statistics.
   */
  template <int dim>
  class Probes
  {
  public:
    /** One list of probe points of one field. */
    struct PointList
    {
      std::vector<dealii::Point<dim>> points;
      /** Each point as written in the entry, e.g. "(0.02, 0)". */
      std::vector<std::string> names;
    };

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    const PointList &
    pressure_probes() const
    {
      return pressure;
    }

    const PointList &
    velocity_probes() const
    {
      return velocity;
    }

    /** Column name of pressure probe @p i: "Pore pressure at (x, y) (Pa)". */
    std::string
    pressure_column(const unsigned int i) const;

    /**
     * Column name of component @p d of solid velocity probe @p i:
     * "Solid velocity x at (x, y) (m/s)".
     */
    std::string
    velocity_column(const unsigned int i, const unsigned int d) const;

    /**
     * The pore pressure (component 2 dim of the ghosted @p solution) at
     * every pressure probe, the same on all ranks.
     */
    std::vector<double>
    pore_pressure(const dealii::DoFHandler<dim>             &dof_handler,
                  const dealii::TrilinosWrappers::MPI::Vector &solution) const;

    /**
     * The solid velocity (components 0 ... dim-1) at every velocity probe,
     * component by component (dim values per probe), the same on all ranks.
     */
    std::vector<double>
    solid_velocity(const dealii::DoFHandler<dim>             &dof_handler,
                   const dealii::TrilinosWrappers::MPI::Vector &solution) const;

  private:
    PointList pressure;
    PointList velocity;
  };
} // namespace dilatant

#endif
