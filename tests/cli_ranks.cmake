# `isph run` on 2 ranks under mpiexec against the same scene on one rank: it runs to its end,
# writes the same outputs (frames, diagnostics) and takes the same steps, with the kinetic energy
# equal to 1e-4 (the scene's PPE density error, 1e-10 a step, and differently ordered sums), also after its
# checkpoint is restarted on 3 ranks; a setting that does
# not run on several ranks yet is refused (exit code 2, a message, nothing written), and a rank
# that fails alone takes the run down.
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
file(REMOVE_RECURSE ${OUT})
run_on_two_ranks_and_one("isph run" run ${SCENE} --end-time 0.02 --set time.output_interval=0.01
                         --quiet)
foreach(f particles.h5 particles.xmf diagnostics.csv scene.yaml)
  if(NOT EXISTS ${OUT}/np2/${f})
    message(FATAL_ERROR "isph run on 2 ranks did not write ${f}")
  endif()
endforeach()
# The frames a run's particles.xmf lists.
function(expect_frames dir expected what)
  file(READ ${dir}/particles.xmf xmf)
  string(REGEX MATCHALL "<Grid Name=\"frame_" frames "${xmf}")
  list(LENGTH frames n)
  if(NOT n EQUAL expected)
    message(FATAL_ERROR "expected ${expected} frames ${what}, found ${n}")
  endif()
endfunction()
expect_frames(${OUT}/np2 3 "(t = 0, 0.01, 0.02) from 2 ranks")
expect_same_end(${OUT}/np1 ${OUT}/np2 "2 ranks against 1")
# The checkpoint of 2 ranks, restarted on 3 (partitioned anew), against one rank's run restarted.
execute_process(COMMAND ${MPIEXEC} -n 3 --oversubscribe ${ISPH} run --restart ${OUT}/np2
                        --end-time 0.03 --quiet RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "a restart of 2 ranks' checkpoint on 3 ranks failed with exit code ${rc}")
endif()
execute_process(COMMAND ${ISPH} run --restart ${OUT}/np1 --end-time 0.03 --quiet
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "a restart on 1 rank failed with exit code ${rc}")
endif()
expect_frames(${OUT}/np2 4 "after the restart on 3 ranks")
expect_same_end(${OUT}/np1 ${OUT}/np2 "restarted on 3 ranks against 1")
# A direct PPE solver (sparse Cholesky) is not distributed.
execute_process(COMMAND ${MPIEXEC} -n 2 --oversubscribe ${ISPH} run ${SCENE} --out ${OUT}/refused
                        --set pressure.solver=cholmod --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "not yet on several MPI ranks.*a pressure solver" OR
   EXISTS ${OUT}/refused/particles.h5)
  message(FATAL_ERROR "a setting not yet distributed: expected exit code 2, the message and no "
                      "frames, got ${rc}: ${err}")
endif()
# Rank 0 alone fails (it cannot make the output directory) while the other rank steps on: the run
# stops with rank 0's message and a non-zero exit code, not a hang (the test's timeout).
execute_process(COMMAND ${MPIEXEC} -n 2 --oversubscribe ${ISPH} run ${SCENE} --end-time 0.02
                        --out /proc/no-such-dir/out --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 120)
if(rc EQUAL 0 OR NOT err MATCHES "isph: rank 0: .*cannot create directories")
  message(FATAL_ERROR "one rank failing: expected a non-zero exit code and rank 0's message, "
                      "got ${rc}: ${err}")
endif()
