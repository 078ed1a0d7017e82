# The distributed network solve on PETSc (DESIGN.md section 2: its own
# folder): Debian's PETSc (which deal.II is built with) and OpenMPI.
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET petsc)
swellcheck_add_library(swellcheck_distributed
  SOURCES
  elastic_solve.cc
  PUBLIC swellcheck_dem PkgConfig::PETSC MPI::MPI_CXX)
