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

# Two small designs, OUT/narrow.yaml and OUT/wide.yaml: a column of water on a soil bed released
# against a block standing on it, the two differing in the block's width; `extra` (YAML) is
# appended to both.
function(write_block_designs extra)
  foreach(design narrow wide)
    if(design STREQUAL narrow)
      set(hi 0.84)
    else()
      set(hi 0.96)
    endif()
    file(WRITE ${OUT}/${design}.yaml "dimension: 2
dx: 0.04
domain: {lo: [-0.2, -0.2], hi: [1.8, 0.8]}
bodies:
  - {name: block, kind: structure, motion: free, box: {lo: [0.72, 0.12], hi: [${hi}, 0.36]}}
  - {name: flume, kind: container, inner: {lo: [0, 0], hi: [1.6, 0.6]}, open_top: true}
  - {name: bed, kind: soil, box: {lo: [0, 0], hi: [1.6, 0.12]}}
  - {name: water, kind: water, box: {lo: [0, 0.12], hi: [0.4, 0.52]}}
time: {end: 0.1, output_interval: 0.05}
${extra}")
  endforeach()
endfunction()
