# `isph compare` on two small designs at two resolutions: the tables, the plots and the image of
# the final states; a finished run is read back instead of run again; bad inputs fail cleanly.
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
write_block_designs("")
execute_process(COMMAND ${ISPH} compare ${OUT}/narrow.yaml ${OUT}/wide.yaml --dx 0.04 --dx 0.05
                        --out ${OUT}/cmp RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "isph compare failed with exit code ${rc}: ${err}")
endif()
foreach(f comparison.csv comparison.md final_states.png plots/scour_area.png plots/displacement.png
          dx_0.04/narrow/metrics.csv dx_0.05/wide/metrics_summary.csv
          dx_0.04/narrow/structures/body_0.obj)
  if(NOT EXISTS ${OUT}/cmp/${f})
    message(FATAL_ERROR "isph compare did not write ${f}")
  endif()
endforeach()
file(READ ${OUT}/cmp/comparison.md md)
foreach(pattern "## dx = 0.04 m" "## dx = 0.05 m" "\\| narrow \\|" "\\| wide \\|"
                "max_force \\[N/m\\]" "overtopping_volume \\[m\\^2/m\\]"
                "Least scour behind the structure" "- dx = 0.04 m: (narrow < wide|wide < narrow)")
  if(NOT md MATCHES "${pattern}")
    message(FATAL_ERROR "comparison.md lacks '${pattern}':\n${md}")
  endif()
endforeach()
file(STRINGS ${OUT}/cmp/comparison.csv rows)
list(LENGTH rows n)
if(NOT n EQUAL 5) # header and two designs at two resolutions
  message(FATAL_ERROR "comparison.csv: expected 5 lines, got ${n}")
endif()
# A montage of the two designs at the same times, the block drawn from its mesh.
execute_process(COMMAND ${ISPH} render ${OUT}/cmp/dx_0.04/narrow ${OUT}/cmp/dx_0.04/wide
                        --frames 2 --size 640x240 --out ${OUT}/montage RESULT_VARIABLE rc
                        ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/montage/montage_00002.png)
  message(FATAL_ERROR "isph render montage: exit code ${rc}: ${err}")
endif()
# Finished runs are read back, not run again (a second call only re-reads).
file(TIMESTAMP ${OUT}/cmp/dx_0.04/narrow/metrics_summary.csv before)
execute_process(COMMAND ${ISPH} compare ${OUT}/narrow.yaml ${OUT}/cmp/dx_0.05/wide --dx 0.04
                        --out ${OUT}/cmp RESULT_VARIABLE rc ERROR_VARIABLE err)
file(TIMESTAMP ${OUT}/cmp/dx_0.04/narrow/metrics_summary.csv after)
if(NOT rc EQUAL 0 OR NOT before STREQUAL after OR err MATCHES "running")
  message(FATAL_ERROR "re-reading finished runs: exit code ${rc}, ran again: ${err}")
endif()
execute_process(COMMAND ${ISPH} compare ${OUT}/missing.yaml --out ${OUT}/bad RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "missing.yaml: neither a scene file nor a run directory")
  message(FATAL_ERROR "missing input: expected exit code 2 and a message, got ${rc}: ${err}")
endif()
execute_process(COMMAND ${ISPH} compare ${OUT} --out ${OUT}/bad2 RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "not a finished run with metrics")
  message(FATAL_ERROR "unfinished run directory: expected exit code 2, got ${rc}: ${err}")
endif()
# A 3D design (the narrow one across a 0.24 m wide flume): its volumes in m^3, and a 2D and a 3D
# run are not compared.
file(WRITE ${OUT}/narrow3d.yaml "dimension: 3
dx: 0.06
domain: {lo: [-0.3, -0.3, -0.3], hi: [1.9, 0.54, 0.9]}
bodies:
  - {name: block, kind: structure, motion: free, box: {lo: [0.72, 0, 0.12], hi: [0.84, 0.24, 0.36]}}
  - {name: flume, kind: container, inner: {lo: [0, 0, 0], hi: [1.6, 0.24, 0.6]}, open_top: true}
  - {name: bed, kind: soil, box: {lo: [0, 0, 0], hi: [1.6, 0.24, 0.12]}}
  - {name: water, kind: water, box: {lo: [0, 0, 0.12], hi: [0.4, 0.24, 0.52]}}
gravity: [0, 0, -9.81]
time: {end: 0.06, output_interval: 0.06}
")
execute_process(COMMAND ${ISPH} compare ${OUT}/narrow3d.yaml --out ${OUT}/cmp3d RESULT_VARIABLE rc
                ERROR_VARIABLE err)
file(READ ${OUT}/cmp3d/comparison.md md)
if(NOT rc EQUAL 0 OR NOT md MATCHES "max_force \\[N\\]" OR NOT md MATCHES "overtopping_volume \\[m\\^3\\]")
  message(FATAL_ERROR "3D comparison: exit code ${rc}, ${err}\n${md}")
endif()
execute_process(COMMAND ${ISPH} compare ${OUT}/cmp/dx_0.04/narrow ${OUT}/cmp3d/dx_0.06/narrow3d
                        --out ${OUT}/bad3 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "is 2D and .* is 3D: compare designs of one dimension")
  message(FATAL_ERROR "2D against 3D: expected exit code 2 and a message, got ${rc}: ${err}")
endif()
