#include <dilatant/postprocess/postprocessor.h>
#include <dilatant/postprocess/deposit_statistics.h>
#include <dilatant/postprocess/flow_statistics.h>
#include <dilatant/postprocess/granular_statistics.h>
#include <dilatant/postprocess/power_budget_statistics.h>
#include <dilatant/postprocess/probe_values.h>
#include <dilatant/postprocess/reference_error_statistics.h>
#include <dilatant/postprocess/transport_statistics.h>
#include <dilatant/scene/two_phase_flow.h>

namespace dilatant
{
  template <int dim>
  std::vector<std::unique_ptr<Postprocessor<dim>>>
  create_postprocessors(const TwoPhaseFlow<dim>      &flow,
                        const GranularState<dim>     &granular,
                        const Probes<dim>            &probes,
                        const ReferenceSolution<dim> &reference,
                        const double                  initial_plastic_fraction,
                        const DepositSettings        &deposit,
                        const std::string            &output_directory)
  {
    std::vector<std::unique_ptr<Postprocessor<dim>>> postprocessors;
    const bool contact_pressure = flow.uses_contact_pressure();
    postprocessors.push_back(
      std::make_unique<FlowStatistics<dim>>(flow.nonlinear_scheme(), flow.iterated_coupling));
    if (flow.report_power_budget)
      postprocessors.push_back(std::make_unique<PowerBudgetStatistics<dim>>());
    if (flow.transport)
      postprocessors.push_back(std::make_unique<TransportStatistics<dim>>(contact_pressure));
    if (!probes.pressure_probes().points.empty() || !probes.velocity_probes().points.empty())
      postprocessors.push_back(std::make_unique<ProbeValues<dim>>(probes));
    if (granular.dilatancy || granular.shear_induced_pressure || contact_pressure)
      postprocessors.push_back(
        std::make_unique<GranularStatistics<dim>>(initial_plastic_fraction, contact_pressure));
    if (reference.enabled())
      postprocessors.push_back(std::make_unique<ReferenceErrorStatistics<dim>>(reference));
    if (deposit.enabled() && flow.transport)
      postprocessors.push_back(
        std::make_unique<DepositStatistics<dim>>(deposit, output_directory));
    return postprocessors;
  }

  template std::vector<std::unique_ptr<Postprocessor<2>>>
  create_postprocessors(const TwoPhaseFlow<2> &,
                        const GranularState<2> &,
                        const Probes<2> &,
                        const ReferenceSolution<2> &,
                        const double,
                        const DepositSettings &,
                        const std::string &);
} // namespace dilatant
