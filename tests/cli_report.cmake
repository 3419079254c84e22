# `isph report`: the validation report from the tests' CSVs, with the error of a known profile;
# a directory without any of them is an input error.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/results)
# A Poiseuille profile 2 % above the exact one at its peak.
# What it is, beside it (as the tests write their results: the CSV begins with its header).
file(WRITE ${OUT}/results/poiseuille_quintic_h1_explicit.csv.about "plane Poiseuille, made up\n")
file(WRITE ${OUT}/results/poiseuille_quintic_h1_explicit.csv "y,u_sim,u_exact
0,0,0
0.25,0.75,0.75
0.5,1.02,1
0.75,0.75,0.75
1,0,0
")
execute_process(COMMAND ${ISPH} report ${OUT}/results --out ${OUT}/docs RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/docs/validation/poiseuille_quintic_h1_explicit.png)
  message(FATAL_ERROR "isph report: exit code ${rc}: ${err}")
endif()
file(READ ${OUT}/docs/validation.md md)
foreach(pattern "Largest error 2.00 % of the peak velocity" "plane Poiseuille, made up"
                "## Not in this report"
                "dry dam break \\(ctest -L validation\\): no CSV")
  if(NOT md MATCHES "${pattern}")
    message(FATAL_ERROR "validation.md lacks '${pattern}':\n${md}")
  endif()
endforeach()
execute_process(COMMAND ${ISPH} report ${OUT}/empty --out ${OUT}/bad RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "holds none of the validation CSVs")
  message(FATAL_ERROR "empty results: expected exit code 2 and a message, got ${rc}: ${err}")
endif()
# A CSV of another layout is a message and exit 1, not a crash (a dam-break table without its
# 'error' column crashed the report once).
file(WRITE ${OUT}/odd/dam_break_measured.csv "T,Z,tau,H\n0,1,0,1\n")
file(WRITE ${OUT}/odd/dam_break_vs_martin_moyce.csv "quantity,T_or_tau,experiment,simulation\nfront,1,1,1\n")
execute_process(COMMAND ${ISPH} report ${OUT}/odd --out ${OUT}/odd_docs RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "no column 'error'")
  message(FATAL_ERROR "odd CSV: expected exit code 1 naming the column, got ${rc}: ${err}")
endif()
