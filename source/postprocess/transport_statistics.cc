#include <dilatant/postprocess/transport_statistics.h>

#include <deal.II/base/mpi.h>

#include <iomanip>

namespace dilatant
{
  template <int dim>
  void
  TransportStatistics<dim>::execute(const StepRecord<dim>      &record,
                                    Statistics                 &statistics,
                                    dealii::ConditionalOStream &log)
  {
    const auto &phi  = record.transport_system.solid_fraction();
    const auto &dofs = record.transport_system.get_dof_handler();
    if (initial_solid_fraction.size() == 0)
      initial_solid_fraction = phi;
    double change = 0;
    for (const auto i : dofs.locally_owned_dofs())
      change = std::max(change, std::abs(phi[i] - initial_solid_fraction[i]));
    const double phi_change = dealii::Utilities::MPI::max(change, dofs.get_communicator());

    const TransportReport &transport = record.transport;
    statistics.add("Largest change of phi since t = 0", phi_change);
    statistics.add("Step size limited by", record.step_limit);
    statistics.add("Courant number", transport.courant_number);
    statistics.add("Cells with phi set back to its bounds",
                   static_cast<unsigned long long>(transport.limited_cells));
    statistics.add("Solid volume added by setting back (m^2)", transport.limiter_volume);

    if (record.step == 0)
      return;
    log << "      transport: Courant number " << std::setprecision(3) << transport.courant_number
        << " (step limited by " << record.step_limit << "), phi set back in "
        << transport.limited_cells << " cells";
    if (transport.limited_cells > 0)
      log << " (solid volume " << transport.limiter_volume << " m^2)";
    if (contact_pressure)
      log << "; phi changed by at most " << std::scientific << std::setprecision(2) << phi_change
          << " since t = 0" << std::defaultfloat;
    log << std::setprecision(6) << std::endl;
  }

  template class TransportStatistics<2>;
} // namespace dilatant
