#ifndef dilatant_physics_strain_rate_h
#define dilatant_physics_strain_rate_h

#include <deal.II/base/symmetric_tensor.h>

#include <algorithm>
#include <cmath>

namespace dilatant
{
  namespace physics
  {
    /**
     * S : S of the deviatoric strain rate S = e - (tr e / 3) I of the
     * symmetric velocity gradient e: e : e - (tr e)^2 / 3. S is the 3-D
     * deviator, so in 2-D (plane strain) its out-of-plane part -tr e / 3
     * counts, as in the viscous stress 2 eta S of the flow system.
     */
    template <int dim>
    inline double
    deviatoric_square(const dealii::SymmetricTensor<2, dim> &e)
    {
      const double tr = dealii::trace(e);
      return e * e - tr * tr / 3;
    }

    /** |S| = sqrt(2 S:S), the shear rate gamma in simple shear (1/s). */
    template <int dim>
    inline double
    shear_rate(const dealii::SymmetricTensor<2, dim> &e)
    {
      return std::sqrt(std::max(2 * deviatoric_square(e), 0.));
    }
  } // namespace physics
} // namespace dilatant

#endif
