#ifndef dilatant_function_entry_h
#define dilatant_function_entry_h

#include <deal.II/base/function_parser.h>

#include <memory>
#include <string>

namespace dilatant
{
  /**
   * A parameter entry that holds a function: @p expression, @p n_components
   * expressions separated by ';' in x, y (and t if @p time_dependent; the
   * constant pi is known). Throws InputError naming @p entry if it does not
   * parse or names an unknown variable (muparser reports those only when
   * evaluating, so it is evaluated once at the origin).
   */
  template <int dim>
  std::unique_ptr<dealii::FunctionParser<dim>>
  parse_function_entry(const std::string &entry,
                       const std::string &expression,
                       const unsigned int n_components,
                       const bool         time_dependent);
} // namespace dilatant

#endif
