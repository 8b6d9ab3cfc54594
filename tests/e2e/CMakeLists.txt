# End-to-end tests of the examples: each example built by add_roopl_program() runs and its
# output is compared with examples/<name>/<name>.out (inputs: <name>.in = the sensor script,
# <name>.stdin = standard input). An example with <name>.facts drives the robot: its trace is
# checked by trace_check (final tool pose, motions, gripper events, no joint limit), and it
# also runs against val2sim as a separate process over TCP and over a 9600 baud
# pseudo-terminal, with the same output and the same trace facts; with <name>.faults also
# over a TCP line that val2sim damages on purpose (the link's retries must hide it).
if(TARGET val2_puma)
  add_executable(trace_check trace_check.cpp)
  target_link_libraries(trace_check PRIVATE val2_puma CLI11::CLI11 fmt::fmt)
endif()

if(TARGET roopc AND TARGET roopl_rt)
  file(GLOB outs ${PROJECT_SOURCE_DIR}/examples/*/*.out)
  foreach(out IN LISTS outs)
    get_filename_component(name ${out} NAME_WE)
    get_filename_component(dir ${out} DIRECTORY)
    if(NOT TARGET ${name})
      continue()
    endif()
    set(runner bash ${CMAKE_CURRENT_SOURCE_DIR}/run_example.sh $<TARGET_FILE:${name}> ${dir}/${name})
    if(EXISTS ${dir}/${name}.facts AND TARGET trace_check AND TARGET val2sim)
      add_test(NAME e2e.${name} COMMAND ${runner} sim "" $<TARGET_FILE:trace_check>)
      add_test(NAME e2e.${name}.tcp
        COMMAND ${runner} tcp $<TARGET_FILE:val2sim> $<TARGET_FILE:trace_check>)
      add_test(NAME e2e.${name}.pty
        COMMAND ${runner} pty $<TARGET_FILE:val2sim> $<TARGET_FILE:trace_check>)
      set_tests_properties(e2e.${name} e2e.${name}.tcp e2e.${name}.pty
        PROPERTIES LABELS e2e TIMEOUT 180)
      if(EXISTS ${dir}/${name}.faults)
        add_test(NAME e2e.${name}.faults
          COMMAND ${runner} faults $<TARGET_FILE:val2sim> $<TARGET_FILE:trace_check>)
        set_tests_properties(e2e.${name}.faults PROPERTIES LABELS e2e TIMEOUT 180)
      endif()
    else()
      add_test(NAME e2e.${name} COMMAND ${runner})
      set_tests_properties(e2e.${name} PROPERTIES LABELS e2e TIMEOUT 120)
    endif()
  endforeach()
endif()

# Ctrl-C during a motion over TCP to val2sim: the stop request reaches the controller (BRAKE in
# its trace) before the program exits with status 130.
if(TARGET roopc AND TARGET roopl_rt AND TARGET val2sim)
  add_test(NAME e2e.link.ctrl_c_tcp
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ctrl_c_tcp.sh $<TARGET_FILE:roopc>
            $<TARGET_FILE:val2sim> ${CMAKE_CURRENT_BINARY_DIR}/ctrl_c_tcp)
  set_tests_properties(e2e.link.ctrl_c_tcp PROPERTIES LABELS e2e TIMEOUT 600)
endif()

# The DOS machine's screen on a terminal: a program writing video memory and through Crt runs
# on a pseudo-terminal, and the escape sequences it sends must put the right characters in
# the right colours at the right cells (screen/NAME.expect, checked by screen_check).
if(TARGET roopc AND TARGET roopl_rt)
  add_executable(screen_check screen_check.cpp)
  file(GLOB screen_tests ${CMAKE_CURRENT_SOURCE_DIR}/screen/*.pas)
  foreach(pas IN LISTS screen_tests)
    get_filename_component(name ${pas} NAME_WE)
    add_test(NAME e2e.screen.${name}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/screen_test.sh $<TARGET_FILE:roopc>
              $<TARGET_FILE:screen_check> ${CMAKE_CURRENT_SOURCE_DIR}/screen/${name}
              ${CMAKE_CURRENT_BINARY_DIR}/screen/${name})
    set_tests_properties(e2e.screen.${name} PROPERTIES LABELS e2e TIMEOUT 600)
  endforeach()
endif()
