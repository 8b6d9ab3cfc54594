# The test suite: unit tests (GoogleTest), translation snapshots, Pascal programs with expected
# output, end-to-end runs against the simulator, and the differential run against fpc -Mtp.
foreach(part unit snapshot programs e2e diff val2 install external fuzz layout)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
