# `isph run` on 2 ranks under mpiexec against the same scene on one rank: it runs to its end,
# writes the same outputs (frames, diagnostics) and takes the same steps, with the kinetic energy
# equal to 1e-4 (the PPE's tolerance, 1e-6, and differently ordered sums); a scene with what does
# not run on several ranks yet is refused (exit code 2, a message, nothing written), and a rank
# that fails alone takes the run down.
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
file(REMOVE_RECURSE ${OUT})
set(args run ${SCENE} --end-time 0.02 --set time.output_interval=0.01 --quiet)
execute_process(COMMAND ${MPIEXEC} -n 2 --oversubscribe ${ISPH} ${args} --out ${OUT}/np2
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "isph run on 2 ranks failed with exit code ${rc}")
endif()
execute_process(COMMAND ${ISPH} ${args} --out ${OUT}/np1 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "isph run on 1 rank failed with exit code ${rc}")
endif()
foreach(f particles.h5 particles.xmf diagnostics.csv scene.yaml)
  if(NOT EXISTS ${OUT}/np2/${f})
    message(FATAL_ERROR "isph run on 2 ranks did not write ${f}")
  endif()
endforeach()
file(READ ${OUT}/np2/particles.xmf xmf)
string(REGEX MATCHALL "<Grid Name=\"frame_" frames "${xmf}")
list(LENGTH frames n)
if(NOT n EQUAL 3)
  message(FATAL_ERROR "expected 3 frames (t = 0, 0.01, 0.02) from 2 ranks, found ${n}")
endif()
# The last diagnostics row of each: step, then the kinetic energy (column 9).
execute_process(COMMAND awk -F, "FNR > 1 { last[FILENAME] = $0 } END {
    split(last[ARGV[1]], a); split(last[ARGV[2]], b);
    d = a[9] - b[9]; if (d < 0) d = -d;
    printf \"%s %s %g %g\", a[1], b[1], a[9], b[9];
    exit !(a[1] == b[1] && a[4] == b[4] && d <= 1e-4 * a[9]) }"
                        ${OUT}/np1/diagnostics.csv ${OUT}/np2/diagnostics.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE both)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "2 ranks against 1 (steps, steps, kinetic energies): ${both}")
endif()
message(STATUS "steps and kinetic energy on 1 and 2 ranks: ${both}")
execute_process(COMMAND ${MPIEXEC} -n 2 --oversubscribe ${ISPH} run ${REFUSED} --out ${OUT}/refused
                        --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "not yet on several MPI ranks" OR
   EXISTS ${OUT}/refused/particles.h5)
  message(FATAL_ERROR "a scene not yet distributed: expected exit code 2, the message and no "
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
