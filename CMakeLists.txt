# USER-SPHGRAN: a custom lmp with this package compiled in, built from the
# pinned LAMMPS source without patching or copying files into its tree.
cmake_minimum_required(VERSION 3.16)
project(sphgran CXX C)
# C++17 for every target, as LAMMPS picks for its own (the physics tests include
# lmptype.h, which stops older standards; clang++ 14 defaults to C++14)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(LAMMPS_SOURCE "${CMAKE_CURRENT_SOURCE_DIR}/.cache/lammps-src" CACHE PATH
    "unpacked LAMMPS 4 Feb 2025 source (cmake/fetch-lammps.sh puts it here)")
if(NOT EXISTS "${LAMMPS_SOURCE}/.verified" OR NOT EXISTS "${LAMMPS_SOURCE}/cmake/CMakeLists.txt")
  message(FATAL_ERROR "No verified LAMMPS source at ${LAMMPS_SOURCE}. "
                      "Run 'bash cmake/fetch-lammps.sh' (tools/setup.sh does it) and configure again.")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}" CACHE STRING "")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}" CACHE STRING "")
endif()

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# LAMMPS options this package relies on.
set(BUILD_MPI ON CACHE BOOL "")
set(BUILD_OMP OFF CACHE BOOL "")
set(LAMMPS_EXCEPTIONS ON CACHE BOOL "")
set(PKG_GRANULAR ON CACHE BOOL "LAMMPS DEM, the twin of the SPH runs")
set(PKG_MOLECULE ON CACHE BOOL "")
set(PKG_EXTRA-FIX ON CACHE BOOL "")
option(SPHGRAN_PEERS "also build LAMMPS MACHDYN (smd/ulsph, smd/tlsph), the benchmarks' peers" OFF)
if(SPHGRAN_PEERS)
  set(PKG_MACHDYN ON CACHE BOOL "" FORCE)
endif()
set(DOWNLOAD_EIGEN3 OFF CACHE BOOL "")
set(WITH_JPEG OFF CACHE BOOL "")
set(WITH_PNG OFF CACHE BOOL "")
set(WITH_FFMPEG OFF CACHE BOOL "")

find_package(MPI REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Register our style headers before LAMMPS generates its style lists.
set(SPHGRAN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/src/USER-SPHGRAN")
include("${LAMMPS_SOURCE}/cmake/Modules/StyleHeaderUtils.cmake")
RegisterStyles("${SPHGRAN_DIR}")
add_subdirectory("${LAMMPS_SOURCE}/cmake" lammps)

file(GLOB SPHGRAN_SOURCES CONFIGURE_DEPENDS "${SPHGRAN_DIR}/*.cpp")
file(GLOB SPHGRAN_HEADERS CONFIGURE_DEPENDS "${SPHGRAN_DIR}/*.h")
target_sources(lammps PRIVATE ${SPHGRAN_SOURCES})
# sqrt need not set errno (its arguments are squared distances), so that the
# pair loops' square roots vectorise; results are unchanged
set_source_files_properties(${SPHGRAN_SOURCES} TARGET_DIRECTORY lammps PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
target_include_directories(lammps PRIVATE "${SPHGRAN_DIR}")
target_link_libraries(lammps PRIVATE Eigen3::Eigen)

enable_testing()
add_subdirectory(unittest)
