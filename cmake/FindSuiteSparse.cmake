# FindSuiteSparse.cmake: the SuiteSparse libraries of Debian's libsuitesparse-dev (5.x ships
# neither CMake configs nor pkg-config files, so they are found here by header and library).
#
#   find_package(SuiteSparse [REQUIRED] COMPONENTS UMFPACK CHOLMOD SPQR)
#
# Components: Config (SuiteSparse_config, always searched), AMD, COLAMD, CAMD, CCOLAMD,
# CHOLMOD, UMFPACK, SPQR. Each found component becomes the imported target
# SuiteSparse::<Component> (headers in <prefix>/include/suitesparse; the shared libraries
# carry their own dependencies, e.g. BLAS, so a consumer links only what it calls).
# Sets SuiteSparse_FOUND, SuiteSparse_<Component>_FOUND and SuiteSparse_INCLUDE_DIR.
include(FindPackageHandleStandardArgs)

find_path(SuiteSparse_INCLUDE_DIR NAMES SuiteSparse_config.h PATH_SUFFIXES suitesparse)

set(_tide_ss_all Config AMD COLAMD CAMD CCOLAMD CHOLMOD UMFPACK SPQR)
set(_tide_ss_lib_Config suitesparseconfig)
set(_tide_ss_header_Config SuiteSparse_config.h)
set(_tide_ss_header_AMD amd.h)
set(_tide_ss_header_COLAMD colamd.h)
set(_tide_ss_header_CAMD camd.h)
set(_tide_ss_header_CCOLAMD ccolamd.h)
set(_tide_ss_header_CHOLMOD cholmod.h)
set(_tide_ss_header_UMFPACK umfpack.h)
set(_tide_ss_header_SPQR SuiteSparseQR.hpp)

set(_tide_ss_components Config ${SuiteSparse_FIND_COMPONENTS})
list(REMOVE_DUPLICATES _tide_ss_components)
foreach(component ${_tide_ss_components})
  if(NOT component IN_LIST _tide_ss_all)
    message(FATAL_ERROR "FindSuiteSparse: unknown component '${component}' (known: ${_tide_ss_all})")
  endif()
  if(DEFINED _tide_ss_lib_${component})
    set(_lib ${_tide_ss_lib_${component}})
  else()
    string(TOLOWER ${component} _lib)
  endif()
  find_library(SuiteSparse_${component}_LIBRARY NAMES ${_lib})
  set(SuiteSparse_${component}_FOUND FALSE)
  if(SuiteSparse_INCLUDE_DIR AND SuiteSparse_${component}_LIBRARY
     AND EXISTS ${SuiteSparse_INCLUDE_DIR}/${_tide_ss_header_${component}})
    set(SuiteSparse_${component}_FOUND TRUE)
    if(NOT TARGET SuiteSparse::${component})
      add_library(SuiteSparse::${component} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${component} PROPERTIES
        IMPORTED_LOCATION ${SuiteSparse_${component}_LIBRARY}
        INTERFACE_INCLUDE_DIRECTORIES ${SuiteSparse_INCLUDE_DIR})
      if(NOT component STREQUAL "Config")
        set_property(TARGET SuiteSparse::${component} APPEND PROPERTY
                     INTERFACE_LINK_LIBRARIES SuiteSparse::Config)
      endif()
    endif()
  endif()
  mark_as_advanced(SuiteSparse_${component}_LIBRARY)
endforeach()
mark_as_advanced(SuiteSparse_INCLUDE_DIR)

# The version, from SuiteSparse_config.h (SUITESPARSE_MAIN_VERSION, _SUB_, _SUBSUB_).
if(SuiteSparse_INCLUDE_DIR AND EXISTS ${SuiteSparse_INCLUDE_DIR}/SuiteSparse_config.h)
  file(STRINGS ${SuiteSparse_INCLUDE_DIR}/SuiteSparse_config.h _tide_ss_version_lines
       REGEX "#define SUITESPARSE_(MAIN|SUB|SUBSUB)_VERSION")
  foreach(part MAIN SUB SUBSUB)
    string(REGEX MATCH "SUITESPARSE_${part}_VERSION +([0-9]+)" _ "${_tide_ss_version_lines}")
    set(_tide_ss_${part} ${CMAKE_MATCH_1})
  endforeach()
  set(SuiteSparse_VERSION ${_tide_ss_MAIN}.${_tide_ss_SUB}.${_tide_ss_SUBSUB})
endif()

find_package_handle_standard_args(SuiteSparse
  REQUIRED_VARS SuiteSparse_INCLUDE_DIR SuiteSparse_Config_LIBRARY
  VERSION_VAR SuiteSparse_VERSION
  HANDLE_COMPONENTS)
