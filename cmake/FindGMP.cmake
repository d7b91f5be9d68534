include(${CMAKE_CURRENT_LIST_DIR}/FindQwellPkg.cmake)
qwell_find_library(GMP gmp.h gmp GMP::GMP)
