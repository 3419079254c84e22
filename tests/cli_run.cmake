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
foreach(f particles.h5 particles.xmf diagnostics.csv scene.yaml)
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
file(WRITE ${OUT}/bad.yaml "dimension: 2\ndx: 0.01\nbodies: []\ntime: {end: 1, bogus: 3}\n")
expect_input_error(run ${OUT}/bad.yaml ${OUT}/bad "bad.yaml:4:[0-9]+: key 'time.bogus': unknown key"
  "bad scene")
execute_process(COMMAND ${ISPH} run ${SCENE} --threads -3 RESULT_VARIABLE rc ERROR_QUIET OUTPUT_QUIET)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "bad flag: expected exit code 2, got ${rc}")
endif()
# Started by an MPI launcher on two ranks (its environment): refused, nothing written, until the
# step is distributed.
execute_process(COMMAND ${CMAKE_COMMAND} -E env OMPI_COMM_WORLD_SIZE=2
                ${ISPH} run ${SCENE} --out ${OUT}/ranks --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "2 MPI ranks; a run on several ranks is not supported" OR
   EXISTS ${OUT}/ranks)
  message(FATAL_ERROR "two ranks: expected exit code 2, the message and no output, got ${rc}: ${err}")
endif()
