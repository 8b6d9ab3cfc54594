# emit: the C++ writer and the emitter that turns a checked program into C++ following
# docs/codegen.md.
add_library(roopc_emit STATIC
  cpp_writer.cpp
  emit_code_address.cpp
  emit_decl.cpp
  emit_dosmachine.cpp
  emit_expr.cpp
  emit_object.cpp
  emit_pchar.cpp
  emit_stmt.cpp
  emit_layout.cpp
)
target_include_directories(roopc_emit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roopc_emit PUBLIC roopc_sema)
