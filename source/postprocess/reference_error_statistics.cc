#include <dilatant/postprocess/reference_error_statistics.h>

#include <iomanip>

namespace dilatant
{
  template <int dim>
  void
  ReferenceErrorStatistics<dim>::execute(const StepRecord<dim>      &record,
                                         Statistics                 &statistics,
                                         dealii::ConditionalOStream &log)
  {
    const ReferenceErrors errors =
      reference.errors(record.flow_system.get_dof_handler(), record.flow, record.time);
    statistics.add("Solid velocity error (scaled)", errors.solid_velocity);
    statistics.add("Fluid velocity error (scaled)", errors.fluid_velocity);
    statistics.add("Pore pressure error (scaled)", errors.pore_pressure);

    log << "      reference: scaled errors u_s " << std::scientific << std::setprecision(2)
        << errors.solid_velocity << ", u_f " << errors.fluid_velocity << ", p "
        << errors.pore_pressure << std::defaultfloat
        << (errors.within_tolerance ? ", within" : ", ABOVE") << " tolerance "
        << reference.tolerance;
    if (reference.velocity_tolerance != reference.tolerance)
      log << " (velocities " << reference.velocity_tolerance << ")";
    log << std::endl;
  }

  template class ReferenceErrorStatistics<2>;
} // namespace dilatant
