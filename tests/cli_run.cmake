# Runs `isph run` briefly and checks its outputs and exit codes; then a bad scene and a bad flag.
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
file(REMOVE_RECURSE ${OUT})
# A directory an earlier run blew up in: a fresh run that finishes must not leave its diagnosis.
file(WRITE ${OUT}/blowup.txt "step 1, t = 0.001 s: an earlier run's blow-up\n")
execute_process(COMMAND ${ISPH} run ${SCENE} --out ${OUT} --end-time 0.01 --set time.output_interval=0.005 --quiet
                RESULT_VARIABLE rc)
if(EXISTS ${OUT}/blowup.txt)
  message(FATAL_ERROR "a fresh run left the earlier run's blowup.txt in ${OUT}")
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "isph run failed with exit code ${rc}")
endif()
foreach(f particles.h5 particles.xmf diagnostics.csv scene.yaml run.json)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "isph run did not write ${f}")
  endif()
endforeach()
file(READ ${OUT}/particles.xmf xmf)
string(REGEX MATCHALL "<Grid Name=\"frame_" frames "${xmf}")
list(LENGTH frames n)
if(NOT n EQUAL 3)
  message(FATAL_ERROR "expected 3 frames (t = 0, 0.005, 0.01) in particles.xmf, found ${n}")
endif()
# What wrote the run: `isph --version`, the frames' attributes and the scene's first line agree.
execute_process(COMMAND ${ISPH} --version RESULT_VARIABLE rc OUTPUT_VARIABLE version
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0 OR NOT version MATCHES "^isph [0-9]+\\.[0-9]+\\.[0-9]+ \\((.+)\\)$")
  message(FATAL_ERROR "isph --version: expected 'isph X.Y.Z (REVISION)', got ${rc}: ${version}")
endif()
set(revision ${CMAKE_MATCH_1})
execute_process(COMMAND h5dump -a /isph_revision ${OUT}/particles.h5 OUTPUT_VARIABLE attribute)
if(NOT attribute MATCHES "\"${revision}\"")
  message(FATAL_ERROR "particles.h5 lacks isph_revision = ${revision}: ${attribute}")
endif()
file(STRINGS ${OUT}/scene.yaml first LIMIT_COUNT 1)
string(FIND "${first}" "by ${version}," at)
if(at LESS 0)
  message(FATAL_ERROR "scene.yaml's first line does not name ${version}: ${first}")
endif()
# run.json too (CMake reads JSON), and every CSV's first line is its header.
file(READ ${OUT}/run.json json)
string(JSON json_revision GET "${json}" isph_revision)
string(JSON diagnostics_units GET "${json}" csv diagnostics.csv units)
string(JSON time_unit GET "${diagnostics_units}" time)
if(NOT json_revision STREQUAL revision OR NOT time_unit STREQUAL "s")
  message(FATAL_ERROR "run.json: revision '${json_revision}' (expected ${revision}), "
                      "diagnostics' time in '${time_unit}': ${json}")
endif()
file(STRINGS ${OUT}/diagnostics.csv header LIMIT_COUNT 1)
if(NOT header MATCHES "^step,time,dt,")
  message(FATAL_ERROR "diagnostics.csv's first line is not its header: ${header}")
endif()
file(WRITE ${OUT}/bad.yaml "dimension: 2\ndx: 0.01\nbodies: []\ntime: {end: 1, bogus: 3}\n")
expect_input_error(run ${OUT}/bad.yaml ${OUT}/bad "bad.yaml:4:[0-9]+: key 'time.bogus': unknown key"
  "bad scene")
# A bad number on the command line: exit code 2 and the option, its bound in words and the value.
foreach(bad "--threads;0;--threads: must be a whole number of at least 1, not '0'"
            "--threads;-3;--threads: must be a whole number of at least 1, not '-3'"
            "--threads;1.5;--threads: must be a whole number of at least 1, not '1.5'"
            "--end-time;-1;--end-time: must be a number above zero \\[s\\], not '-1'"
            "--end-time;abc;--end-time: must be a number above zero \\[s\\], not 'abc'")
  list(GET bad 0 flag)
  list(GET bad 1 value)
  list(GET bad 2 pattern)
  execute_process(COMMAND ${ISPH} run ${SCENE} ${flag} ${value} RESULT_VARIABLE rc
                  ERROR_VARIABLE err OUTPUT_VARIABLE out)
  if(NOT rc EQUAL 2 OR NOT "${err}${out}" MATCHES "${pattern}")
    message(FATAL_ERROR "${flag} ${value}: expected exit code 2 and '${pattern}', got ${rc}: "
                        "${err}${out}")
  endif()
endforeach()
