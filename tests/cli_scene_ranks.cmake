# A shipped scene run with `isph run` to END on 2 ranks and on one: the same steps and particle
# count, the kinetic energy equal to 1e-4 (the scene's own solver tolerances, differently ordered
# sums; before the flows part as chaotic ones do: docs/parallel.md), and a structure's metrics.
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
file(REMOVE_RECURSE ${OUT})
run_on_two_ranks_and_one(${SCENE} run ${SCENE} --end-time ${END} --set time.output_interval=${END}
                         --set "profiles.times=[${END}]" --quiet)
expect_same_end(${OUT}/np1 ${OUT}/np2 "${SCENE} to ${END} s on 2 ranks against 1")
# A structure's metrics at the end (scour, displacement, rotation, loads, overtopping): within 0.1 %
# or 1e-6 in their SI units.
if(EXISTS ${OUT}/np1/metrics.csv)
  execute_process(COMMAND awk -F, "FNR > 1 { last[FILENAME] = $0 } END {
      split(last[ARGV[1]], a); n = split(last[ARGV[2]], b); bad = 0;
      for (k = 1; k <= n; ++k) { d = a[k] - b[k]; if (d < 0) d = -d; m = a[k] < 0 ? -a[k] : a[k];
        if (d > 1e-3 * m && d > 1e-6) bad = 1; }
      printf \"%s | %s\", last[ARGV[1]], last[ARGV[2]]; exit bad }" ${OUT}/np1/metrics.csv
                          ${OUT}/np2/metrics.csv RESULT_VARIABLE rc OUTPUT_VARIABLE both)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${SCENE}: the metrics on 1 | 2 ranks differ: ${both}")
  endif()
  message(STATUS "metrics on 1 | 2 ranks: ${both}")
endif()
