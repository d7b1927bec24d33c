# The Debian packages evodyn builds against (scripts/install-deps.sh installs them). The
# installed package's evodynConfig.cmake finds the same ones for its users.
find_package(Threads REQUIRED)
find_package(mujoco REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
# Open MPI, optional: without it evodyn evaluates in one process (`evodyn info` says which).
# The installed package records whether it was built with it (EVODYN_WITH_MPI).
if(NOT DEFINED EVODYN_WITH_MPI)
  set(EVODYN_WITH_MPI OFF)
  if(EVODYN_MPI)
    find_package(MPI COMPONENTS CXX)
    set(EVODYN_WITH_MPI ${MPI_CXX_FOUND})
  endif()
elseif(EVODYN_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()
