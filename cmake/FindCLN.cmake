include(${CMAKE_CURRENT_LIST_DIR}/FindQwellPkg.cmake)
qwell_find_library(CLN cln/cln.h cln CLN::CLN)
