cmake_policy(VERSION 3.16)
# The shared library's ABI against what the repository commits (abi/):
#
# MODE symbols: libposewarp.so exports exactly the header's functions, each
#   with the symbol version POSEWARP_<series>, and nothing else; the list is
#   abi/posewarp.symbols.
# MODE gate: abidw's reading of libposewarp.so (types from the C ABI crate's
#   debug information) compared by abidiff with abi/posewarp-<series>.abi.gz,
#   the baseline of this release series. Any difference fails: functions
#   added (compatible) are blessed into the baseline; anything else (a
#   function removed or changed, a struct's size or fields) breaks binaries
#   built against the series, and blessing it is refused until the version
#   says so (a new minor version while 0.x, so a new soname and symbol
#   version). The opaque handles' insides (incomplete types in the header)
#   are not the ABI: changes there are suppressed. The gate also shows it
#   fails on a changed struct: pw_sample_window grown by one float in the
#   current reading must be reported.
#
# With the environment's POSEWARP_BLESS=1 the committed files are written
# (where the rules above allow it) instead of compared.
#
# Inputs: -DMODE -DLIB -DHEADER -DABI_DIR -DSERIES -DWORK_DIR -DNM -DABIDW -DABIDIFF -DGZIP

set(bless "$ENV{POSEWARP_BLESS}")
file(MAKE_DIRECTORY "${WORK_DIR}")
file(READ "${HEADER}" header)

if(MODE STREQUAL "symbols")
  execute_process(COMMAND "${NM}" -D --defined-only "${LIB}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm -D ${LIB} failed: ${err}")
  endif()
  string(REPLACE "\n" ";" lines "${out}")
  set(exported "")
  set(stray "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[0-9a-f]+ [TtWwDdBbRr] ([^ ]+)$")
      set(sym "${CMAKE_MATCH_1}")
      if(sym MATCHES "^pw_[a-z0-9_]+@@POSEWARP_${SERIES}$")
        list(APPEND exported "${sym}")
      else()
        list(APPEND stray "${sym}")
      endif()
    endif()
  endforeach()
  if(stray)
    message(FATAL_ERROR "libposewarp.so exports symbols that are not the C ABI's, or not versioned POSEWARP_${SERIES}: ${stray}")
  endif()
  list(SORT exported)
  # the header's functions: declarations start at a line's beginning, the
  # name before the parenthesis
  string(REGEX MATCHALL "\n[A-Za-z_][A-Za-z0-9_ ]*[ *](pw_[a-z0-9_]+)\\(" decls "${header}")
  set(declared "")
  foreach(d IN LISTS decls)
    string(REGEX REPLACE ".*[ *](pw_[a-z0-9_]+)\\($" "\\1@@POSEWARP_${SERIES}" d "${d}")
    list(APPEND declared "${d}")
  endforeach()
  list(REMOVE_DUPLICATES declared)
  list(SORT declared)
  if(NOT exported STREQUAL declared)
    set(missing ${declared})
    list(REMOVE_ITEM missing ${exported})
    set(extra ${exported})
    list(REMOVE_ITEM extra ${declared})
    message(FATAL_ERROR "libposewarp.so's exports are not the header's functions: declared, not exported: ${missing}; exported, not declared: ${extra}")
  endif()
  list(LENGTH exported n)
  string(REPLACE ";" "\n" text "${exported}")
  set(text "${text}\n")
  set(committed "${ABI_DIR}/posewarp.symbols")
  if(bless STREQUAL "1")
    file(WRITE "${committed}" "${text}")
    message(STATUS "wrote ${committed} (${n} symbols)")
    return()
  endif()
  if(NOT EXISTS "${committed}")
    message(FATAL_ERROR "${committed} is missing: POSEWARP_BLESS=1 ctest -R abi_symbols writes it")
  endif()
  file(READ "${committed}" listed)
  if(NOT listed STREQUAL text)
    file(WRITE "${WORK_DIR}/posewarp.symbols" "${text}")
    execute_process(COMMAND diff -u "${committed}" "${WORK_DIR}/posewarp.symbols" OUTPUT_VARIABLE d)
    message(FATAL_ERROR "the exported symbols are not abi/posewarp.symbols (bless with POSEWARP_BLESS=1 ctest -R abi_symbols, and commit):\n${d}")
  endif()
  message(STATUS "${n} symbols, each pw_*@@POSEWARP_${SERIES}, as abi/posewarp.symbols lists and the header declares")
  return()
endif()

if(NOT MODE STREQUAL "gate")
  message(FATAL_ERROR "MODE is symbols or gate, not '${MODE}'")
endif()
foreach(tool ABIDW ABIDIFF GZIP)
  if(NOT ${tool} OR NOT EXISTS "${${tool}}")
    message(FATAL_ERROR "the ABI gate needs ${tool} (abidw and abidiff: Debian's abigail-tools, which scripts/test.sh installs)")
  endif()
endforeach()

# the opaque handles, as the header declares them
string(REGEX MATCHALL "\ntypedef struct pw_[a-z0-9_]+ pw_[a-z0-9_]+;" opaque "${header}")
set(names "")
foreach(o IN LISTS opaque)
  string(REGEX REPLACE ".*typedef struct pw_([a-z0-9_]+) .*" "\\1" o "${o}")
  list(APPEND names "${o}")
endforeach()
list(JOIN names "|" alternatives)
set(suppressions "${WORK_DIR}/opaque_handles.ini")
file(WRITE "${suppressions}" "[suppress_type]\n  label = the opaque handles' insides (incomplete types in posewarp.h)\n  type_kind = struct\n  name_regexp = ^(.*::)?pw_(${alternatives})$\n")

set(current "${WORK_DIR}/current.abi")
execute_process(COMMAND "${ABIDW}" --no-show-locs --no-corpus-path --no-comp-dir-path --type-id-style hash "${LIB}"
  OUTPUT_FILE "${current}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "abidw ${LIB} failed (${rc}): ${err}")
endif()
file(READ "${current}" reading)
if(NOT reading MATCHES "<class-decl name='pw_sample_window' size-in-bits='([0-9]+)'")
  message(FATAL_ERROR "abidw found no type information for pw_sample_window in ${LIB}: the C ABI crate must be built with full debug information (Cargo.toml's profile.*.package.posewarp-ffi)")
endif()

function(abidiff old new out_rc out_report)
  execute_process(COMMAND "${ABIDIFF}" --suppressions "${suppressions}" "${old}" "${new}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE report ERROR_VARIABLE err)
  math(EXPR failed "${rc} & 3")  # ABIDIFF_ERROR, ABIDIFF_USAGE_ERROR
  if(NOT failed EQUAL 0)
    message(FATAL_ERROR "abidiff failed (${rc}): ${err}")
  endif()
  set(${out_rc} ${rc} PARENT_SCOPE)
  set(${out_report} "${report}" PARENT_SCOPE)
endfunction()

set(bits "${CMAKE_MATCH_1}")

# The gate sees a changed struct: pw_sample_window one float larger.
math(EXPR more "${bits} + 32")
string(REPLACE "<class-decl name='pw_sample_window' size-in-bits='${bits}'"
               "<class-decl name='pw_sample_window' size-in-bits='${more}'" changed "${reading}")
file(WRITE "${WORK_DIR}/changed_struct.abi" "${changed}")
abidiff("${current}" "${WORK_DIR}/changed_struct.abi" rc report)
if(rc EQUAL 0 OR NOT report MATCHES "pw_sample_window")
  message(FATAL_ERROR "the gate does not see pw_sample_window grow (abidiff ${rc}):\n${report}")
endif()
message(STATUS "a changed struct is caught (abidiff ${rc}): pw_sample_window ${bits} -> ${more} bits")

set(baseline "${ABI_DIR}/posewarp-${SERIES}.abi.gz")
function(write_baseline)
  execute_process(COMMAND "${GZIP}" -9 -n -c "${current}" OUTPUT_FILE "${baseline}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip failed writing ${baseline}")
  endif()
  # one baseline: the series before has served its turn
  file(GLOB old "${ABI_DIR}/posewarp-*.abi.gz")
  list(REMOVE_ITEM old "${baseline}")
  if(old)
    file(REMOVE ${old})
  endif()
  message(STATUS "wrote ${baseline}")
endfunction()

if(NOT EXISTS "${baseline}")
  if(bless STREQUAL "1")
    write_baseline()
    return()
  endif()
  file(GLOB others "${ABI_DIR}/posewarp-*.abi.gz")
  message(FATAL_ERROR "no ABI baseline for the series ${SERIES} (${baseline}; there is: ${others}): a new version starts its own with POSEWARP_BLESS=1 ctest -R abi_gate")
endif()
execute_process(COMMAND "${GZIP}" -dc "${baseline}" OUTPUT_FILE "${WORK_DIR}/baseline.abi" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip could not read ${baseline}")
endif()
abidiff("${WORK_DIR}/baseline.abi" "${current}" rc report)
if(rc EQUAL 0)
  message(STATUS "libposewarp.so's ABI is the baseline's (abi/posewarp-${SERIES}.abi.gz)")
  return()
endif()
# only added functions is a compatible change
set(only_added FALSE)
if(report MATCHES "Functions changes summary: 0 Removed, 0 Changed([^,]*), [0-9]+ Added" AND
   report MATCHES "Variables changes summary: 0 Removed, 0 Changed([^,]*), 0 Added")
  set(only_added TRUE)
endif()
if(bless STREQUAL "1")
  if(NOT only_added)
    message(FATAL_ERROR "not blessed: this change breaks binaries built against ${SERIES}; bump the version (the minor while 0.x: Cargo.toml and CMakeLists.txt) first:\n${report}")
  endif()
  write_baseline()
  return()
endif()
if(only_added)
  message(FATAL_ERROR "functions added to the ABI (compatible): bless the baseline with POSEWARP_BLESS=1 ctest -R abi_gate and commit it:\n${report}")
endif()
message(FATAL_ERROR "an incompatible ABI change against abi/posewarp-${SERIES}.abi.gz: binaries built against ${SERIES} would break. Undo it, or bump the version (the minor while 0.x) and bless a new baseline:\n${report}")
