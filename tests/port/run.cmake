# ctest port_example1: the ported Example1 (examples/instinct_example1.cpp,
# on the port kit) against the transcription's Example1 in legacy mode, and
# against the C ABI's own output in the default mode, row by row
# (tests/port/compare.cpp: every bone, mode and frame within 1e-5 rad), on the
# built-in walk and on CMU 01_01, with and without init's time warp; then
# once more in the clean mode against the original, which must differ (so
# the comparison is seen to fail).
foreach(v EX1 ORIG CAPI CMP MODELS WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "port_example1: ${v} is not set")
  endif()
endforeach()
set(CMU "${MODELS}/BVH/01_01.bvh")
if(NOT EXISTS "${CMU}")
  message(FATAL_ERROR "port_example1: ${CMU} is missing: install Debian's assimp-testmodels (scripts/test.sh does)")
endif()
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run name out)
  execute_process(COMMAND ${ARGN} OUTPUT_FILE "${WORK_DIR}/${out}" ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "port_example1: ${name} failed (${rc}): ${err}")
  endif()
endfunction()

function(compare name a b expect)
  execute_process(COMMAND "${CMP}" "${WORK_DIR}/${a}" "${WORK_DIR}/${b}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  message(STATUS "${name}:\n${out}")
  if(expect STREQUAL "same" AND NOT rc EQUAL 0)
    message(FATAL_ERROR "port_example1: ${name}: the outputs differ")
  elseif(expect STREQUAL "differ" AND rc EQUAL 0)
    message(FATAL_ERROR "port_example1: ${name}: expected a difference, the comparison found none")
  endif()
endfunction()

set(builtin_args "")
set(cmu_args --walk "${CMU}" --range 0,9 --pose "${CMU}@10.0")
foreach(data builtin cmu)
  foreach(tw "" --timewarp)
    set(tag "${data}${tw}")
    run("kit legacy ${tag}" kit_legacy_${tag}.txt "${EX1}" ${tw} ${${data}_args})
    run("original ${tag}" original_${tag}.txt "${ORIG}" ${tw} ${${data}_args})
    compare("legacy mode, ${tag}: kit vs the transcription" kit_legacy_${tag}.txt original_${tag}.txt same)
    run("kit clean ${tag}" kit_clean_${tag}.txt "${EX1}" --clean ${tw} ${${data}_args})
    run("C ABI ${tag}" capi_${tag}.txt "${CAPI}" ${tw} ${${data}_args})
    compare("default mode, ${tag}: kit vs the C ABI" kit_clean_${tag}.txt capi_${tag}.txt same)
  endforeach()
endforeach()
compare("default mode vs the original (must differ)" kit_clean_cmu.txt original_cmu.txt differ)
