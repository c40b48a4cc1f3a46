# libFuzzer targets (clang, -DSPHEREMORPH_FUZZ=ON; run by scripts/fuzz): every mesh loader entry
# point through loadMesh() and, for what loads, repairMesh(); and the pair / landmark / JSON / project readers.
# They link a small library of just the reader sources instead of spheremorph_core: building all of
# core (the CGAL-heavy sphere, feature and merge stages) with clang + ASan costs far more than
# fuzzing on two cores, and none of it is reachable from a reader.
set(SPHEREMORPH_FUZZ_SOURCES
  common/common.cpp common/json.cpp
  io/load_mesh.cpp io/read_off.cpp io/read_ply.cpp io/read_obj.cpp io/read_vrml.cpp
  io/read_assimp.cpp io/save_mesh.cpp io/gltf_writer.cpp
  mesh/mesh.cpp mesh/repair.cpp mesh/tangents.cpp mesh/validate.cpp
  features/feature_pairs.cpp io/project_file.cpp pipeline/pipeline_options.cpp sphere/sphere_map.cpp)
list(TRANSFORM SPHEREMORPH_FUZZ_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/core/)
# The project reader needs only the option names in sphere_map.cpp (initialMapName,
# parseInitialMapMethod), not the solvers that file also calls: fuzz_text_readers links without
# them (--unresolved-symbols=ignore-in-object-files; --gc-sections alone did not drop
# computeSphereMap once the sanitizers' metadata referenced it). Nothing a reader runs calls them.
set_source_files_properties(${PROJECT_SOURCE_DIR}/core/sphere/sphere_map.cpp PROPERTIES
  COMPILE_OPTIONS "-ffunction-sections;-fdata-sections")
add_library(spheremorph_fuzz_core STATIC EXCLUDE_FROM_ALL ${SPHEREMORPH_FUZZ_SOURCES})
target_include_directories(spheremorph_fuzz_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spheremorph_fuzz_core
  PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL Boost::graph assimp::assimp)
target_compile_definitions(spheremorph_fuzz_core PRIVATE CGAL_DISABLE_ROUNDING_MATH_CHECK CGAL_EIGEN3_ENABLED)
set_target_properties(spheremorph_fuzz_core PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

foreach(ext off ply obj wrl stl gltf 3ds)
  add_executable(fuzz_load_${ext} EXCLUDE_FROM_ALL fuzz_load.cpp)
  target_compile_definitions(fuzz_load_${ext} PRIVATE FUZZ_EXT="${ext}")
  target_link_libraries(fuzz_load_${ext} PRIVATE spheremorph_fuzz_core)
  target_link_options(fuzz_load_${ext} PRIVATE -fsanitize=fuzzer -Wl,--gc-sections)
  set_target_properties(fuzz_load_${ext} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
endforeach()
add_executable(fuzz_text_readers EXCLUDE_FROM_ALL fuzz_text_readers.cpp)
target_link_libraries(fuzz_text_readers PRIVATE spheremorph_fuzz_core)
target_link_options(fuzz_text_readers PRIVATE -fsanitize=fuzzer -Wl,--gc-sections
  -Wl,--unresolved-symbols=ignore-in-object-files -no-pie)  # (a PIE with unresolved symbols fails to load)
set_target_properties(fuzz_text_readers PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
