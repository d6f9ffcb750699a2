// The dilatant executable: everything happens in the library.
#include <dilatant/command_line.h>

#include <deal.II/base/mpi.h>

#include <iostream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  return dilatant::run_command_line(
    std::vector<std::string>(argv + 1, argv + argc), MPI_COMM_WORLD, std::cout, std::cerr);
}
