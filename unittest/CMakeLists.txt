find_package(GTest REQUIRED)

# pure physics: no LAMMPS instance
add_executable(test_physics test_physics.cpp)
# the physics headers take only lmptype.h (its _noalias) from LAMMPS
target_include_directories(test_physics PRIVATE ${SPHGRAN_DIR} ${CMAKE_CURRENT_SOURCE_DIR} ${LAMMPS_SOURCE}/src)
target_link_libraries(test_physics PRIVATE GTest::gtest_main Eigen3::Eigen)
add_test(NAME physics COMMAND test_physics)

# tests that drive LAMMPS through its C++ API
function(sphgran_lammps_test name)
  add_executable(${name} ${ARGN} test_main.cpp)
  target_include_directories(${name} PRIVATE ${SPHGRAN_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SPHGRAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE lammps GTest::gtest MPI::MPI_CXX)
endfunction()

sphgran_lammps_test(test_elastic test_elastic.cpp)
add_test(NAME elastic COMMAND test_elastic)

# the custom lmp lists and runs this package's styles
add_test(NAME lmp_lists_styles
         COMMAND sh -c "$<TARGET_FILE:lmp> -h | grep -q 'sphgran/elastic' && $<TARGET_FILE:lmp> -h | grep -q 'sphgran/integrate'")

sphgran_lammps_test(test_parallel test_parallel.cpp)
add_test(NAME parallel_2_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe $<TARGET_FILE:test_parallel>)
set_tests_properties(parallel_2_ranks PROPERTIES
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
add_test(NAME restart_newton_1_rank COMMAND test_parallel --gtest_filter=Restart.*:Newton.*)

sphgran_lammps_test(test_errors test_errors.cpp)
add_test(NAME bad_input COMMAND test_errors)

sphgran_lammps_test(test_contact test_contact.cpp)
add_test(NAME contact COMMAND test_contact)
add_test(NAME contact_2_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe $<TARGET_FILE:test_contact> --gtest_filter=Collision.OneRank*:Wall.RimPointsOnOneRank*)
set_tests_properties(contact_2_ranks PROPERTIES
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# the jamming decks and their figure tool run end to end
add_test(NAME jamming_decks_smoke
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/smoke_jamming.sh $<TARGET_FILE:lmp> ${CMAKE_CURRENT_BINARY_DIR}/smoke_jamming)

# the annotated deck of examples/tutorial, as a user copies it
add_test(NAME tutorial_deck
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/tutorial_smoke.sh $<TARGET_FILE:lmp> ${CMAKE_CURRENT_BINARY_DIR}/tutorial)

# the packing generator for other sizes, seeds and packing fractions, and its
# ERROR where a packing fraction is out of reach
add_test(NAME prepare_sweep
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/prepare_sweep.sh $<TARGET_FILE:lmp> ${CMAKE_CURRENT_BINARY_DIR}/prepare_sweep)

# same seed, same output; 1 and 2 ranks, the same curves (SPH and the DEM twin)
add_test(NAME jamming_reproducible
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/reproduce_jamming.sh $<TARGET_FILE:lmp> ${CMAKE_CURRENT_BINARY_DIR}/reproduce_jamming)

# a jamming run in three pieces (restart files, 1 and 2 ranks) gives the run done at once
add_test(NAME restart_chain
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/restart_chain.sh $<TARGET_FILE:lmp> ${CMAKE_CURRENT_BINARY_DIR}/restart_chain)

# a seconds-long subset of the benchmark suite (bench/ itself is not part of the tests)
add_test(NAME bench_smoke
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/smoke_bench.sh $<TARGET_FILE:lmp> ${CMAKE_CURRENT_BINARY_DIR}/smoke_bench)

# the package's C++ in LAMMPS' style (skipped where clang-format is absent)
add_test(NAME clang_format COMMAND bash ${CMAKE_SOURCE_DIR}/tools/check_format.sh ${LAMMPS_SOURCE})
set_tests_properties(clang_format PROPERTIES SKIP_RETURN_CODE 77)

# a hang (ranks that disagree on a collective, say) fails its test instead of
# stalling the suite; the longest test takes about 20 s
get_property(sphgran_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${sphgran_tests} PROPERTIES TIMEOUT 300)
