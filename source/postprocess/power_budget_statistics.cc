#include <dilatant/postprocess/power_budget_statistics.h>

#include <iomanip>

namespace dilatant
{
  template <int dim>
  void
  PowerBudgetStatistics<dim>::execute(const StepRecord<dim>      &record,
                                      Statistics                 &statistics,
                                      dealii::ConditionalOStream &log)
  {
    const FlowPowerBudget &b = record.flow_report.power;
    statistics.add("Power of the weight (W/m)", b.weight);
    statistics.add("Power of the weight without face flux (W/m)", b.weight_without_face_flux);
    statistics.add("Power of the weight without face flux in cells without solid pressure (W/m)",
                   b.weight_without_face_flux_free);
    statistics.add("Inertia power (W/m)", b.inertia);
    statistics.add("Solid viscous dissipation (W/m)", b.solid_viscous);
    statistics.add("Fluid viscous dissipation (W/m)", b.fluid_viscous);
    statistics.add("Drag dissipation (W/m)", b.drag);
    statistics.add("Pore pressure power (W/m)", b.pore_pressure);
    statistics.add("Contact pressure power on face fluxes (W/m)", b.contact_face_flux);
    statistics.add("Contact pressure power without face flux (W/m)",
                   b.contact_without_face_flux);
    statistics.add("Power balance residual (W/m)", b.residual());
    statistics.add("Kinetic energy (J/m)", b.kinetic_energy);
    if (!record.flow_report.solved)
      return;
    log << std::scientific << std::setprecision(3) << "      power: weight " << b.weight
        << " W/m (without face flux " << b.weight_without_face_flux
        << "), dissipation " << b.solid_viscous + b.fluid_viscous + b.drag << ", inertia "
        << b.inertia << ", contact pressure "
        << b.contact_face_flux + b.contact_without_face_flux << ", residual " << b.residual()
        << "; kinetic energy " << b.kinetic_energy << " J/m" << std::defaultfloat << std::endl;
  }

  template class PowerBudgetStatistics<2>;
} // namespace dilatant
