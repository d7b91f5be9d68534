# Shared helper: a library found by header and name (pkg-config hints where the
# package ships a .pc file), exposed as an imported target.
include(FindPackageHandleStandardArgs)
find_package(PkgConfig QUIET)

function(qwell_find_library pkg header libname target)
  if(PkgConfig_FOUND)
    pkg_check_modules(PC_${pkg} QUIET ${libname})
  endif()
  find_path(${pkg}_INCLUDE_DIR NAMES ${header} HINTS ${PC_${pkg}_INCLUDE_DIRS})
  find_library(${pkg}_LIBRARY NAMES ${libname} HINTS ${PC_${pkg}_LIBRARY_DIRS})
  find_package_handle_standard_args(${pkg} REQUIRED_VARS ${pkg}_LIBRARY ${pkg}_INCLUDE_DIR)
  if(${pkg}_FOUND AND NOT TARGET ${target})
    add_library(${target} UNKNOWN IMPORTED)
    set_target_properties(${target} PROPERTIES
      IMPORTED_LOCATION "${${pkg}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${${pkg}_INCLUDE_DIR}")
  endif()
  set(${pkg}_FOUND ${${pkg}_FOUND} PARENT_SCOPE)
endfunction()
