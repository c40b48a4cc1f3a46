# Every tests/test_*.cpp is one QtTest executable over core; every tests/gui_test_*.cpp is one
# over the UI and runs under xvfb-run (QOpenGLWidget needs a real X server; Mesa gives GL 4.5).
file(GLOB SPHEREMORPH_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(spheremorph_test_support STATIC ${SPHEREMORPH_TEST_SUPPORT})
target_include_directories(spheremorph_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(spheremorph_test_support PUBLIC spheremorph_core Qt6::Test Qt6::Gui)
target_compile_definitions(spheremorph_test_support PUBLIC
  SPHEREMORPH_DATA_DIR="${SPHEREMORPH_DATA_DIR}"
  SPHEREMORPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

find_program(XVFB_RUN xvfb-run)

file(GLOB SPHEREMORPH_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${SPHEREMORPH_CORE_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE spheremorph_test_support)
  # Tests that drive the command-line tool find it here.
  target_compile_definitions(${name} PRIVATE SPHEREMORPH_CLI="$<TARGET_FILE:spheremorph-cli>")
  add_dependencies(${name} spheremorph-cli)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()

set(SPHEREMORPH_GUI_TESTS)
if(TARGET spheremorph_ui)
  file(GLOB SPHEREMORPH_GUI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui_test_*.cpp)
endif()
foreach(src ${SPHEREMORPH_GUI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE spheremorph_test_support spheremorph_ui Qt6::Test)
  if(XVFB_RUN)
    add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT 900 ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
  # They measure the event loop's responsiveness: no other test may compete for the two cores.
  if(name MATCHES "^gui_test_(editing|parallel|morph|large_model)$")
    set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
  endif()
endforeach()

# core must not see Qt: this object library includes a Qt header with core's usage requirements
# only, and the test passes only when the compiler says that Qt header cannot be found; any other
# failure (a killed build, an error elsewhere) fails the test.
add_library(core_qt_probe OBJECT EXCLUDE_FROM_ALL core_qt_probe.cpp)
target_link_libraries(core_qt_probe PRIVATE spheremorph_core)
add_test(NAME core_has_no_qt
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target core_qt_probe)
set_tests_properties(core_has_no_qt PROPERTIES
  PASS_REGULAR_EXPRESSION "QtCore/QString: No such file or directory|'QtCore/QString' file not found")

# libFuzzer targets (clang, -DSPHEREMORPH_FUZZ=ON; run by scripts/fuzz).
if(SPHEREMORPH_FUZZ)
  add_subdirectory(fuzz)
endif()
