add_subdirectory(classic)
if(TIDE_WITH_IPOPT AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fowt/CMakeLists.txt)
  add_subdirectory(fowt)
endif()
