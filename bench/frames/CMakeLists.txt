# bench/frames: Create, RightMultiply, Invert and Homogeneous_to_Euler through the roopl unit
# (runtime/units/roopl.pas translated by roopc, as a program gets it) against raw
# Eigen::Matrix4d (frames_bench), and against fpc -O2 (frames_fpc.pas, run).
# Two builds of the same benchmark: bench_frames gets the unit as a program that never sees a
# matrix's bytes gets it (frames_held.pas: the matrix held as rounded doubles), and
# bench_frames_observed as a program with a `file of matrix` gets it (frames_observed.pas:
# TP's 6-byte reals).
if(NOT TARGET roopc)
  return()
endif()
foreach(variant held observed)
  set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated_${variant})
  add_custom_command(
    OUTPUT ${gen}/roopl.hpp ${gen}/roopl.cpp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
    COMMAND roopc --out-dir ${gen}
            ${CMAKE_CURRENT_SOURCE_DIR}/frames_${variant}.pas
    DEPENDS ${PROJECT_SOURCE_DIR}/runtime/units/roopl.pas
            ${PROJECT_SOURCE_DIR}/runtime/units/roopl_interface.inc
            ${CMAKE_CURRENT_SOURCE_DIR}/frames_${variant}.pas roopc
    COMMENT "roopc: translating the roopl unit for bench/frames (${variant} matrix)"
    VERBATIM)
  if(variant STREQUAL "held")
    set(exe bench_frames)
  else()
    set(exe bench_frames_observed)
  endif()
  add_executable(${exe} frames_bench.cpp ${gen}/roopl.cpp)
  target_include_directories(${exe} PRIVATE ${gen})
  target_link_libraries(${exe} PRIVATE roopl_unit Eigen3::Eigen benchmark::benchmark)
  # As `roopc build` compiles a program: -O2 (and TP's wrapping arithmetic).
  target_compile_options(${exe} PRIVATE -O2 -fwrapv)
endforeach()
