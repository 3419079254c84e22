# What users read a run with, on every CSV a run and `isph compare` write (diagnostics, probes,
# metrics and their summary, profiles' series and heights, the comparison): pandas and numpy with
# their default options (tests/csv_readers.py); run.json says the version and each column's unit;
# scripts/read_frames.py (h5py) reads every frame's time and particle count, from another folder.
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/elsewhere)
# The two designs of the compare test, with profiles and probes.
write_block_designs("profiles: {times: [0.05, 0.1]}
probes:
  interval: 0.01
  pressure:
    - {name: wall_p1, at: [1.6, 0.2], size: 0.04, normal: [-1, 0]}
  gauges:
    - {name: level_x020, at: [0.2]}
  loads:
    - {name: block_load, body: 0, region: {lo: [0.7, 0.1], hi: [1.0, 0.4]}, about: [0.72, 0.12]}
")
execute_process(COMMAND ${ISPH} compare ${OUT}/narrow.yaml ${OUT}/wide.yaml --dx 0.04
                        --out ${OUT}/cmp RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "isph compare failed with exit code ${rc}: ${err}")
endif()
# Two runs' diagnostics, probes, metrics, summary, series and two heights, and comparison.csv.
execute_process(COMMAND ${PYTHON} ${CSV_READERS} 15 ${OUT}/cmp RESULT_VARIABLE rc
                OUTPUT_VARIABLE log ERROR_VARIABLE log)
message(STATUS "${log}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "a CSV is misread by pandas or numpy (exit code ${rc})")
endif()
set(run ${OUT}/cmp/dx_0.04/narrow)
execute_process(
  COMMAND ${PYTHON} -c "import json, sys
d = json.load(open(sys.argv[1]))
assert d['isph_version'] and d['isph_revision'], d
units = d['csv']['probes.csv']['units']
assert units['time'] == 's' and units['wall_p1'] == 'Pa' and units['level_x020'] == 'm', units
assert d['csv']['metrics.csv']['units']['max_force'] == 'N/m', d['csv']['metrics.csv']
assert d['csv']['diagnostics.csv']['units']['kinetic_energy'] == 'J/m'
header = open(sys.argv[2]).readline().strip().split(',')
assert header == list(d['csv']['diagnostics.csv']['units']), header
" ${run}/run.json ${run}/diagnostics.csv
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run.json does not describe the run's CSVs: ${err}")
endif()
execute_process(COMMAND ${PYTHON} ${READ_FRAMES} ${run} WORKING_DIRECTORY ${OUT}/elsewhere
                RESULT_VARIABLE rc OUTPUT_VARIABLE frames ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "scripts/read_frames.py failed (${rc}): ${err}")
endif()
message(STATUS "${frames}")
foreach(line "frame_00000: t = 0 s, [0-9]+ particles" "frame_00001: t = 0.05 s, [0-9]+ particles"
             "frame_00002: t = 0.1 s, [0-9]+ particles"
             "frames/frame_00002.h5: t = 0.1 s, [0-9]+ particles")
  if(NOT frames MATCHES "${line}")
    message(FATAL_ERROR "scripts/read_frames.py printed no '${line}':\n${frames}")
  endif()
endforeach()
