# ctest port_program2: tests/port/program2.cpp built on the port kit (legacy
# mode) and on the transcription, its printouts compared row by row
# (tests/port/compare2.cpp, 1e-5). The divergences docs/PORTING.md states
# are passed as --known: counted, and failed when nothing differs there.
foreach(v KIT ORIG CMP MODELS WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "port_program2: ${v} is not set")
  endif()
endforeach()
set(CMU "${MODELS}/BVH/01_01.bvh")
if(NOT EXISTS "${CMU}")
  message(FATAL_ERROR "port_program2: ${CMU} is missing: install Debian's assimp-testmodels (scripts/test.sh does)")
endif()
file(MAKE_DIRECTORY "${WORK_DIR}")
# (no known divergence: every value within 1e-5)
set(KNOWN "")
foreach(side KIT ORIG)
  execute_process(COMMAND "${${side}}" "${CMU}" OUTPUT_FILE "${WORK_DIR}/${side}.txt" ERROR_VARIABLE err
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "port_program2: ${side} failed (${rc}): ${err}")
  endif()
endforeach()
execute_process(COMMAND "${CMP}" "${WORK_DIR}/KIT.txt" "${WORK_DIR}/ORIG.txt" ${KNOWN}
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
message(STATUS "port_program2:\n${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "port_program2: the kit and the transcription differ")
endif()
# the kit's clean mode is not the original's: the comparison must fail on it
execute_process(COMMAND "${KIT}" "${CMU}" --clean OUTPUT_FILE "${WORK_DIR}/KIT_clean.txt" ERROR_VARIABLE err
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "port_program2: the kit in the clean mode failed (${rc}): ${err}")
endif()
execute_process(COMMAND "${CMP}" "${WORK_DIR}/KIT_clean.txt" "${WORK_DIR}/ORIG.txt" ${KNOWN}
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(rc EQUAL 0)
  message(FATAL_ERROR "port_program2: the clean mode compared equal to the original: the comparison cannot fail")
endif()
string(REGEX MATCH "[0-9]+ differ outside the known divergences" differ "${out}")
message(STATUS "port_program2, the clean mode against the original (must differ): ${differ}")
