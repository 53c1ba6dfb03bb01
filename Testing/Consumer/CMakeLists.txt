# A project outside this tree that uses an installed CurviFlow: find_package(curviflow), the
# exported targets with their dependencies, and a program that resamples a synthetic grid.
cmake_minimum_required(VERSION 3.16)
project(CurviFlowConsumer LANGUAGES C CXX) # (C: Debian VTK's HDF5 and MPI lookups compile C tests)
set(CMAKE_CXX_STANDARD 17)
find_package(curviflow REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE CurviFlow::Filters)
