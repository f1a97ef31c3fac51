# Runs the demo headless for every view (under xvfb-run when there is no
# display), then checks the frames and the dumped joints; also checks that bad
# command lines, unwritable folders and a missing display fail cleanly. The
# first run is at the default size; the others at 640x400 (the frames' PNG
# compression is most of a run's time, and the checks do not depend on the size).
function(run_expect expect_rc out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expect_rc)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "expected exit ${expect_rc}, got ${rc}: ${cmd}\n${out}\n${err}")
  endif()
  set(${out_var} "${out}${err}" PARENT_SCOPE)
endfunction()

set(prefix)
if(NOT DEFINED ENV{DISPLAY} OR "$ENV{DISPLAY}" STREQUAL "")
  find_program(XVFB_RUN xvfb-run)
  if(NOT XVFB_RUN)
    message(FATAL_ERROR "no display and no xvfb-run: install Debian's xvfb (scripts/test.sh does)")
  endif()
  set(prefix ${XVFB_RUN} -a -s "-screen 0 1280x1024x24")
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
# (12 frames at the default size, the others 24 at the small one: the
# checks are per frame, and a default-size frame costs five small ones)
run_expect(0 out ${prefix} ${DEMO} --headless --frames 12 --pose crouch --out ${WORK_DIR}/frames --dump ${WORK_DIR}/joints.txt)
message(STATUS "${out}")
run_expect(0 out ${CHECK} ${WORK_DIR}/frames ${WORK_DIR}/joints.txt 12 - crouch)
message(STATUS "${out}")

# a small window, overlaid, with the help shown: the HUD wraps and the help fits inside
run_expect(0 out ${prefix} ${DEMO} --headless --frames 24 --size 640x400 --pose sad --overlay --show-help
           --out ${WORK_DIR}/small --dump ${WORK_DIR}/small.txt)
run_expect(0 out ${CHECK} ${WORK_DIR}/small ${WORK_DIR}/small.txt 24 - sad)
message(STATUS "640x400: ${out}")

# the live layer on the engine's ground (T): stairs and a ramp under the figure, the feet on them
foreach(terrain stairs ramp)
  run_expect(0 out ${prefix} ${DEMO} --headless --frames 24 --size 640x400 --view 9 --pose crouch --terrain ${terrain}
             --out ${WORK_DIR}/${terrain} --dump ${WORK_DIR}/${terrain}.txt)
  run_expect(0 out ${CHECK} ${WORK_DIR}/${terrain} ${WORK_DIR}/${terrain}.txt 24 - crouch 9)
  message(STATUS "${terrain}: ${out}")
endforeach()
# and the checker sees feet that ignore it (the pass on the flat floor under the drawn stairs)
run_expect(0 out ${prefix} ${DEMO} --headless --frames 24 --size 640x400 --view 9 --pose crouch --terrain stairs --break ground
           --out ${WORK_DIR}/ignored --dump ${WORK_DIR}/ignored.txt)
run_expect(1 out ${CHECK} ${WORK_DIR}/ignored ${WORK_DIR}/ignored.txt 24 - crouch 9)
if(NOT out MATCHES "off the walk.s height over the stairs ground")
  message(FATAL_ERROR "the checker passed feet that ignore the stairs: ${out}")
endif()
# the gait by speed (view 10): three speeds over the span, the feet planted after the blend;
# and the checker sees planted feet that slide (the locks not carried from frame to frame)
run_expect(0 out ${prefix} ${DEMO} --headless --frames 24 --size 640x400 --view 10 --pose crouch --break gait
           --out ${WORK_DIR}/gait_broken --dump ${WORK_DIR}/gait_broken.txt)
run_expect(1 out ${CHECK} ${WORK_DIR}/gait_broken ${WORK_DIR}/gait_broken.txt 24 - crouch 10)
if(NOT out MATCHES "gait: a planted ankle slides")
  message(FATAL_ERROR "the checker passed a gait whose planted feet slide: ${out}")
endif()
run_expect(2 out ${DEMO} --terrain moon)
if(NOT out MATCHES "--terrain takes flat, ramp or stairs")
  message(FATAL_ERROR "no message for an unknown terrain: ${out}")
endif()

# the user's own motion: a CMU capture warped to a frame of another (Debian's assimp-testmodels)
if(NOT EXISTS /usr/share/assimp/models/BVH/01_01.bvh)
  message(FATAL_ERROR "/usr/share/assimp/models/BVH/01_01.bvh is missing: install Debian's assimp-testmodels (scripts/test.sh does)")
endif()
run_expect(0 out ${prefix} ${DEMO} --headless --frames 8 --size 640x400 --walk 01_01.bvh --pose 01_03.bvh@10.0
           --out ${WORK_DIR}/cmu --dump ${WORK_DIR}/cmu.txt)
run_expect(0 out ${CHECK} ${WORK_DIR}/cmu ${WORK_DIR}/cmu.txt 8 01_01.bvh 01_03.bvh@10.0)
message(STATUS "CMU 01_01 with a pose of 01_03: ${out}")

# the checker fails on frames that are deliberately wrong: the camera too
# close (framing), the HUD pushed off the frame, the feet pass off (a
# crouched walk floats and skates)
foreach(broken "framing;--break;framing" "HUD;--break;hud" "ground contact+foot skate;--no-feet")
  list(GET broken 0 expects)
  list(SUBLIST broken 1 -1 flags)
  string(MAKE_C_IDENTIFIER "${expects}" tag)
  run_expect(0 out ${prefix} ${DEMO} --headless --frames 24 --size 640x400 --pose crouch ${flags} --out ${WORK_DIR}/${tag}
             --dump ${WORK_DIR}/${tag}.txt)
  run_expect(1 out ${CHECK} ${WORK_DIR}/${tag} ${WORK_DIR}/${tag}.txt 24 - crouch)
  string(REPLACE "+" ";" expects "${expects}")
  foreach(expect ${expects})
    if(NOT out MATCHES "${expect}")
      message(FATAL_ERROR "the checker failed on ${flags} without saying ${expect}: ${out}")
    endif()
  endforeach()
  message(STATUS "broken on purpose (${flags}): the checker fails on ${expects}")
endforeach()

# bad input: a clear message and a non-zero exit, never a crash
run_expect(2 out ${DEMO} --frobnicate)
if(NOT out MATCHES "unknown option --frobnicate")
  message(FATAL_ERROR "no message for an unknown option: ${out}")
endif()
run_expect(2 out ${DEMO} --frames)
run_expect(2 out ${DEMO} --view 12)
run_expect(1 out ${DEMO} --headless --out /proc/no-such-folder)
if(NOT out MATCHES "cannot write to output folder")
  message(FATAL_ERROR "no message for an unwritable folder: ${out}")
endif()
run_expect(1 out ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${DEMO} --headless --out ${WORK_DIR}/nodisplay)
if(NOT out MATCHES "no display")
  message(FATAL_ERROR "no message without a display: ${out}")
endif()
message(STATUS "demo: frames, joints and bad input checked")
