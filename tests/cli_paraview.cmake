# ParaView reads what `isph run` writes: a short run of SCENE (at DX where given), then pvpython
# opens its particles.xmf (tests/paraview_check.py: time steps, points, every array).
file(REMOVE_RECURSE ${OUT})
set(coarser)
if(DX)
  set(coarser --set dx=${DX})
endif()
execute_process(COMMAND ${ISPH} run ${SCENE} --out ${OUT} --end-time 0.02 ${coarser}
                        --set time.output_interval=0.01 --set "profiles.times=[0.02]"
                        --set render.enabled=false --quiet
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "isph run failed with exit code ${rc}")
endif()
execute_process(COMMAND h5dump -H -d /frame_00000/id ${OUT}/particles.h5 OUTPUT_VARIABLE header)
string(REGEX MATCH "SIMPLE { \\( ([0-9]+) \\)" found "${header}")
set(points ${CMAKE_MATCH_1})
execute_process(COMMAND ${PVPYTHON} ${CMAKE_CURRENT_LIST_DIR}/paraview_check.py ${OUT} 3 ${points}
                RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE err)
message(STATUS "${log}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ParaView did not read ${OUT}/particles.xmf as expected: ${log} ${err}")
endif()
