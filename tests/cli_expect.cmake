# Shared by the CLI test scripts: a bad scene must fail with exit code 2 and the expected message
# on stderr, and write nothing to its output directory.
function(expect_input_error verb scene out pattern what)
  execute_process(COMMAND ${ISPH} ${verb} ${scene} --out ${out} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "${pattern}" OR EXISTS ${out})
    message(FATAL_ERROR "${what}: expected exit code 2, '${pattern}' and no output, got ${rc}: ${err}")
  endif()
endfunction()

# The last diagnostics rows of two runs (directories a and b): the same step, particle count and,
# to 1e-4, kinetic energy (column 9).
function(expect_same_end a b what)
  execute_process(COMMAND awk -F, "FNR > 1 { last[FILENAME] = $0 } END {
      split(last[ARGV[1]], a); split(last[ARGV[2]], b);
      d = a[9] - b[9]; if (d < 0) d = -d;
      printf \"%s %s %g %g\", a[1], b[1], a[9], b[9];
      exit !(a[1] == b[1] && a[4] == b[4] && d <= 1e-4 * a[9]) }" ${a}/diagnostics.csv
                          ${b}/diagnostics.csv RESULT_VARIABLE rc OUTPUT_VARIABLE both)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} (steps, steps, kinetic energies): ${both}")
  endif()
  message(STATUS "${what}: steps and kinetic energies ${both}")
endfunction()

# `isph ARGS` on 2 ranks (into OUT/np2) and on one (OUT/np1); both must exit with code 0.
function(run_on_two_ranks_and_one what)
  execute_process(COMMAND ${MPIEXEC} -n 2 --oversubscribe ${ISPH} ${ARGN} --out ${OUT}/np2
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} on 2 ranks failed with exit code ${rc}")
  endif()
  execute_process(COMMAND ${ISPH} ${ARGN} --out ${OUT}/np1 RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} on 1 rank failed with exit code ${rc}")
  endif()
endfunction()
