# The installed package: `cmake --install` of this build into a prefix of its own, then the
# consumer project of tests/package_consumer configured against it (find_package(isph)), built
# and run (a hydrostatic tank; its own exit code says whether the pressure is hydrostatic).
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${OUT}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed with exit code ${rc}")
endif()
foreach(f lib/libisph_core.a lib/libisph_geom.a lib/libisph_lattice.a lib/cmake/isph/isphConfig.cmake
          include/isph/scheme/simulation.hpp include/geom/mesh.hpp bin/isph)
  if(NOT EXISTS ${OUT}/prefix/${f})
    message(FATAL_ERROR "cmake --install did not install ${f}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${OUT}/consumer
                        -DCMAKE_PREFIX_PATH=${OUT}/prefix -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer did not configure against the package: ${log}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${OUT}/consumer RESULT_VARIABLE rc
                OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer did not build against the package: ${log}")
endif()
execute_process(COMMAND ${OUT}/consumer/hydrostatic_tank RESULT_VARIABLE rc OUTPUT_VARIABLE log)
message(STATUS "${log}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer's hydrostatic tank failed (${rc}): ${log}")
endif()
