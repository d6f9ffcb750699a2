// Time discretisation weights of the two-phase flow model against hand
// values: du/dt ~ (a0 u^{n+1} + a1 u^n + a2 u^{n-1}) / dt_n.

#include <dilatant/scene/two_phase_flow.h>

#include <iostream>

using namespace dilatant;

namespace
{
  void
  print(const char *what, const std::array<double, 3> &a)
  {
    std::cout << what << ": " << a[0] << ", " << a[1] << ", " << a[2]
              << "  (sum " << a[0] + a[1] + a[2] << ")\n";
  }
} // namespace

int
main()
{
  TwoPhaseFlow<2> flow;
  // Off: no time derivative at all.
  flow.inertia = Inertia::off;
  print("off", flow.bdf_weights(0.1, 0.1, 5));
  // BDF1: 1, -1, 0 on every step.
  flow.inertia = Inertia::bdf1;
  print("BDF1, step 5", flow.bdf_weights(0.1, 0.1, 5));
  // BDF2: BDF1 on the first step (no u^{n-1} yet).
  flow.inertia = Inertia::bdf2;
  print("BDF2, step 1", flow.bdf_weights(0.1, 0, 1));
  // Equal steps, omega = 1: 3/2, -2, 1/2.
  print("BDF2, equal steps", flow.bdf_weights(0.1, 0.1, 2));
  // omega = 2 (dt doubled): (1+4)/3 = 5/3, -3, 4/3.
  print("BDF2, step doubled", flow.bdf_weights(0.2, 0.1, 2));
  // omega = 1/2 (dt halved): 2/1.5 = 4/3, -1.5, 0.25/1.5 = 1/6.
  print("BDF2, step halved", flow.bdf_weights(0.05, 0.1, 2));
  // Consistency: the weights sum to 0 (a constant has no derivative, see
  // the sums above), and u = t gets du/dt = 1 exactly with unequal steps.
  const auto   a  = flow.bdf_weights(0.2, 0.1, 2);
  const double t1 = 0.3, t0 = 0.1, tm = 0; // t^{n+1}, t^n, t^{n-1}
  std::cout << "BDF2 on u = t, step doubled: " << (a[0] * t1 + a[1] * t0 + a[2] * tm) / 0.2
            << '\n';
}
