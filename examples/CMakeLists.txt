add_subdirectory(classic)
if(TIDE_WITH_IPOPT)
  add_subdirectory(fowt)
endif()
