# Benchmarks: each bench/*.cpp is a program printing a table (run through scripts/bench).
file(GLOB SPHEREMORPH_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${SPHEREMORPH_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE spheremorph_core)
  # Benchmarks that measure what the command-line tool writes run it from here.
  target_compile_definitions(bench_${name} PRIVATE SPHEREMORPH_DATA_DIR="${SPHEREMORPH_DATA_DIR}"
                                                   SPHEREMORPH_CLI="$<TARGET_FILE:spheremorph-cli>")
  add_dependencies(bench_${name} spheremorph-cli)
endforeach()
