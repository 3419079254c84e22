# The README's key reference is the table `isph keys --markdown` prints from the settings'
# declarations: a key added, renamed or re-bounded in the code and not in the README (or the
# other way round) fails here.
execute_process(COMMAND ${ISPH} keys --markdown RESULT_VARIABLE rc OUTPUT_VARIABLE printed)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "isph keys --markdown failed with exit code ${rc}")
endif()
file(READ ${SOURCE}/README.md readme)
set(begin "<!-- isph keys --markdown: begin -->\n")
set(end "<!-- isph keys --markdown: end -->")
string(FIND "${readme}" "${begin}" from)
string(FIND "${readme}" "${end}" to)
if(from LESS 0 OR to LESS 0)
  message(FATAL_ERROR "README.md lacks the markers of the key reference (${begin} ... ${end})")
endif()
string(LENGTH "${begin}" skip)
math(EXPR from "${from} + ${skip}")
math(EXPR length "${to} - ${from}")
string(SUBSTRING "${readme}" ${from} ${length} table)
if(NOT table STREQUAL printed)
  file(WRITE ${OUT}/printed.md "${printed}")
  file(WRITE ${OUT}/readme.md "${table}")
  message(FATAL_ERROR "README.md's key reference differs from `isph keys --markdown` (diff "
                      "${OUT}/readme.md ${OUT}/printed.md): paste the printed table between the "
                      "markers")
endif()
