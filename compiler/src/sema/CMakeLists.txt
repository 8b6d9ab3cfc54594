# sema: semantic analysis of the AST (scopes, symbols, TP types and rules, constant folding,
# standard routines), results kept in side tables beside the tree.
add_library(roopc_sema STATIC
  builtins.cpp
  check.cpp
  check_call.cpp
  check_code_address.cpp
  check_dosmachine.cpp
  check_expr.cpp
  check_labels.cpp
  check_filerec.cpp
  check_object.cpp
  check_observed.cpp
  check_pchar.cpp
  check_stmt.cpp
  check_system.cpp
  check_types.cpp
  const_value.cpp
  scope.cpp
  type_rules.cpp
  types.cpp
  layout.cpp
  observed.cpp
)
target_include_directories(roopc_sema PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(roopc_sema PUBLIC roopc_ast roopc_diag roopc_source)
