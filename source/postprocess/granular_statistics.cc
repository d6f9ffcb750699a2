#include <dilatant/postprocess/granular_statistics.h>

#include <deal.II/base/mpi.h>

#include <iomanip>

namespace dilatant
{
  template <int dim>
  void
  GranularStatistics<dim>::execute(const StepRecord<dim>      &record,
                                   Statistics                 &statistics,
                                   dealii::ConditionalOStream &log)
  {
    const GranularState<dim>   &granular = record.granular;
    const GranularSourceReport &sources  = record.sources;
    const bool                  started  = record.step > 0;
    if (granular.dilatancy)
      {
        statistics.add("Smallest phi_pl",
                       started ? sources.min_plastic_fraction : initial_plastic_fraction);
        statistics.add("Largest phi_pl",
                       started ? sources.max_plastic_fraction : initial_plastic_fraction);
        statistics.add("Largest dilatancy rate |delta| |S| (1/s)", sources.max_plastic_rate);
      }
    if (granular.shear_induced_pressure)
      statistics.add("Max shear-induced pressure (Pa)", sources.max_shear_pressure);
    if (contact_pressure)
      {
        const dealii::Vector<float> p_c =
          granular.cell_contact_pressure(record.transport_system, record.law);
        statistics.add("Max contact pressure (Pa)",
                       dealii::Utilities::MPI::max(double(p_c.linfty_norm()),
                                                   record.transport_system.get_dof_handler()
                                                     .get_communicator()));
      }

    if (!(granular.dilatancy || granular.shear_induced_pressure) || !started)
      return;
    log << "      granular:" << std::scientific << std::setprecision(4);
    if (granular.dilatancy)
      log << " phi_pl " << sources.min_plastic_fraction << " to " << sources.max_plastic_fraction
          << ", max |delta| |S| = " << sources.max_plastic_rate << " 1/s";
    if (granular.shear_induced_pressure)
      log << (granular.dilatancy ? "," : "") << " max p_ss = " << sources.max_shear_pressure
          << " Pa";
    log << std::defaultfloat << std::endl;
  }

  template class GranularStatistics<2>;
} // namespace dilatant
