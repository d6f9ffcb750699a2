#include <dilatant/function_entry.h>
#include <dilatant/input_error.h>

#include <deal.II/lac/vector.h>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  std::unique_ptr<FunctionParser<dim>>
  parse_function_entry(const std::string &entry,
                       const std::string &expression,
                       const unsigned int n_components,
                       const bool         time_dependent)
  {
    auto        function = std::make_unique<FunctionParser<dim>>(n_components);
    std::string problem;
    try
      {
        function->initialize(FunctionParser<dim>::default_variable_names() +
                               (time_dependent ? ",t" : ""),
                             expression,
                             {{"pi", numbers::PI}},
                             time_dependent);
        Vector<double> values(n_components);
        function->vector_value(Point<dim>(), values);
      }
    catch (const std::exception &e)
      {
        problem = e.what();
      }
    require_entry(problem.empty(),
                  entry,
                  expression,
                  "it must be " + std::to_string(n_components) +
                    " expression(s) separated by ';' in x, y" +
                    (time_dependent ? ", t" : "") + " (and pi)");
    return function;
  }

  template std::unique_ptr<FunctionParser<2>>
  parse_function_entry<2>(const std::string &,
                          const std::string &,
                          const unsigned int,
                          const bool);
} // namespace dilatant
