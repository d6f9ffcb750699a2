#include <dilatant/postprocess/probe_values.h>

#include <iomanip>

namespace dilatant
{
  template <int dim>
  void
  ProbeValues<dim>::execute(const StepRecord<dim>      &record,
                            Statistics                 &statistics,
                            dealii::ConditionalOStream &log)
  {
    const auto &dofs = record.flow_system.get_dof_handler();
    const std::vector<double> pressures  = probes.pore_pressure(dofs, record.flow);
    const std::vector<double> velocities = probes.solid_velocity(dofs, record.flow);
    for (unsigned int i = 0; i < pressures.size(); ++i)
      statistics.add(probes.pressure_column(i), pressures[i]);
    for (unsigned int i = 0; i < velocities.size(); ++i)
      statistics.add(probes.velocity_column(i / dim, i % dim), velocities[i]);

    if (pressures.empty() && velocities.empty())
      return;
    log << "      probes:" << std::scientific << std::setprecision(4);
    const auto &pressure_names = probes.pressure_probes().names;
    for (unsigned int i = 0; i < pressures.size(); ++i)
      log << (i > 0 ? "," : "") << " p = " << pressures[i] << " Pa at " << pressure_names[i];
    const auto &velocity_names = probes.velocity_probes().names;
    for (unsigned int i = 0; i < velocity_names.size(); ++i)
      {
        log << (i > 0 || !pressures.empty() ? "," : "") << " u_s = (";
        for (unsigned int d = 0; d < dim; ++d)
          log << (d > 0 ? ", " : "") << velocities[i * dim + d];
        log << ") m/s at " << velocity_names[i];
      }
    log << std::defaultfloat << std::endl;
  }

  template class ProbeValues<2>;
} // namespace dilatant
