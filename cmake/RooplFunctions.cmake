# add_roopl_program(): build a Turbo Pascal / ROOPL program with roopc and the ROOPL runtime.
#
#   add_roopl_program(<target> SOURCES main.pas [more.pas ...] [UNIT_PATH dir ...]
#                     [DEFINES NAME ...] [NATIVE_LAYOUT])
#
# NATIVE_LAYOUT translates with `roopc --native-layout`: C++'s data layout and plain double
# reals instead of Turbo Pascal's packed records and 6-byte reals (docs/codegen.md, "Data
# layout"); {$ROOPL NATIVELAYOUT} in the program does the same.
#
# The first .pas file of SOURCES is the program; further .pas files are units or include files
# it uses (listed only so IDEs show them: roopc finds units through UNIT_PATH, the program's
# folder and the runtime's units, and reports every file it read in a depfile, so editing any
# unit or include file rebuilds the program). Non-Pascal SOURCES (C++ files) are compiled into
# the executable as they are. DEFINES names conditional symbols defined for the program and
# every unit it uses, as {$DEFINE NAME} (roopc -D NAME) does. The executable lands where the
# project puts executables (build/bin in this tree).
#
# Works in the ROOPL tree itself (targets roopc and roopl_rt) and, after `cmake --install`, from
# any project through `find_package(roopl CONFIG)` (targets roopl::roopc and roopl::runtime).
include_guard(GLOBAL)

function(add_roopl_program target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "NATIVE_LAYOUT" "" "SOURCES;UNIT_PATH;DEFINES")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "add_roopl_program(${target}): unexpected arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  set(program "")
  set(extra_pascal "")
  set(extra_cxx "")
  foreach(src IN LISTS ARG_SOURCES)
    if(src MATCHES "\\.(pas|PAS|inc|INC|pp)$")
      if(program STREQUAL "")
        set(program "${src}")
      else()
        list(APPEND extra_pascal "${src}")
      endif()
    else()
      list(APPEND extra_cxx "${src}")
    endif()
  endforeach()
  if(program STREQUAL "")
    message(FATAL_ERROR "add_roopl_program(${target}): SOURCES names no .pas program")
  endif()

  if(TARGET roopl::roopc)
    set(roopc roopl::roopc)
  elseif(TARGET roopc)
    set(roopc roopc)
  else()
    message(FATAL_ERROR "add_roopl_program(${target}): no roopc target; use find_package(roopl CONFIG)")
  endif()
  if(TARGET roopl::runtime)
    set(runtime roopl::runtime)
  else()
    set(runtime roopl_rt)
  endif()
  # The roopl unit's C++ side (frames, controller link, built-in simulator): a static archive,
  # so a program that does not use roopl links none of it.
  set(unit "")
  if(TARGET roopl::unit)
    set(unit roopl::unit)
  elseif(TARGET roopl_unit)
    set(unit roopl_unit)
  endif()
  # The Graph unit's C++ side (drawing, PNG, window): the same, for programs that use Graph.
  if(TARGET roopl::graph)
    list(APPEND unit roopl::graph)
  elseif(TARGET roopl_graph)
    list(APPEND unit roopl_graph)
  endif()

  # roopc runs in the program's folder with a relative input name, so the #line directives in
  # the generated C++ stay relative (reproducible output, no absolute paths).
  get_filename_component(program_abs "${program}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  get_filename_component(program_dir "${program_abs}" DIRECTORY)
  get_filename_component(program_file "${program_abs}" NAME)
  get_filename_component(program_name "${program_abs}" NAME_WE)
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}.roopc")
  set(out_cpp "${out_dir}/${program_name}.cpp")
  set(out_units "${out_dir}/${program_name}.units.cpp")
  set(depfile "${out_dir}/${program_name}.d")

  set(roopc_args "")
  if(ARG_NATIVE_LAYOUT)
    list(APPEND roopc_args --native-layout)
  endif()
  set(pascal_deps "${program_abs}")
  foreach(dir IN LISTS ARG_UNIT_PATH)
    get_filename_component(dir_abs "${dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND roopc_args -I "${dir_abs}")
  endforeach()
  foreach(name IN LISTS ARG_DEFINES)
    list(APPEND roopc_args -D "${name}")
  endforeach()
  foreach(src IN LISTS extra_pascal)
    get_filename_component(src_abs "${src}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND pascal_deps "${src_abs}")
  endforeach()

  add_custom_command(
    OUTPUT "${out_cpp}" "${out_units}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${out_dir}"
    COMMAND ${roopc} --out-dir "${out_dir}" --depfile "${depfile}" ${roopc_args} "${program_file}"
    DEPENDS ${pascal_deps} ${roopc}
    DEPFILE "${depfile}"
    WORKING_DIRECTORY "${program_dir}"
    COMMENT "roopc: translating ${program_file}"
    VERBATIM)

  add_executable(${target} "${out_cpp}" "${out_units}" ${extra_cxx} ${extra_pascal})
  set_source_files_properties(${extra_pascal} PROPERTIES HEADER_FILE_ONLY ON)
  target_include_directories(${target} PRIVATE "${out_dir}")
  target_link_libraries(${target} PRIVATE ${unit} ${runtime})
  if(unit)
    target_link_options(${target} PRIVATE "LINKER:--as-needed") # no libfmt, libpng unused
  endif()
  target_compile_features(${target} PRIVATE cxx_std_20)
  # Translated code follows Turbo Pascal, not C++ idiom: wrapping arithmetic is intended.
  # -fno-optimize-sibling-calls: unbounded recursion ends in TP's error 202, never in a loop;
  # -g1: line tables, so that a fault's run-time error names its Pascal line
  target_compile_options(${target} PRIVATE -fwrapv -fno-strict-aliasing -fno-optimize-sibling-calls
    -g1)
  # A Pascal routine may ignore a parameter (an overriding virtual method often does); that is
  # no defect of the translated program, so the C++ compiler is not asked to warn about it.
  set_source_files_properties("${out_cpp}" "${out_units}" PROPERTIES
    COMPILE_OPTIONS "-Wno-unused-parameter")
endfunction()
