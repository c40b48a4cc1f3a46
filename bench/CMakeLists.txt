# Benchmarks: each bench/*.cpp is a program printing a table (run through scripts/bench).
file(GLOB SPHEREMORPH_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# bench_cholesky compares with CHOLMOD (libsuitesparse-dev, installed by scripts/setup); it is
# skipped where CHOLMOD is missing.
find_library(SPHEREMORPH_CHOLMOD_LIBRARY cholmod)
find_path(SPHEREMORPH_CHOLMOD_INCLUDE cholmod.h PATH_SUFFIXES suitesparse)
foreach(src ${SPHEREMORPH_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  if(name STREQUAL "cholesky" AND (NOT SPHEREMORPH_CHOLMOD_LIBRARY OR NOT SPHEREMORPH_CHOLMOD_INCLUDE))
    message(STATUS "bench_cholesky left out: CHOLMOD (libsuitesparse-dev) not found")
    continue()
  endif()
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE spheremorph_core)
  if(name STREQUAL "cholesky")
    target_include_directories(bench_${name} PRIVATE ${SPHEREMORPH_CHOLMOD_INCLUDE})
    target_link_libraries(bench_${name} PRIVATE ${SPHEREMORPH_CHOLMOD_LIBRARY})
  endif()
  # Benchmarks that measure what the command-line tool writes run it from here.
  target_compile_definitions(bench_${name} PRIVATE SPHEREMORPH_DATA_DIR="${SPHEREMORPH_DATA_DIR}"
                                                   SPHEREMORPH_CLI="$<TARGET_FILE:spheremorph-cli>")
  add_dependencies(bench_${name} spheremorph-cli)
endforeach()
