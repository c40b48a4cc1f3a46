# spheremorph_ui: Qt Widgets and the QOpenGLWidget viewer over spheremorph_core.
file(GLOB SPHEREMORPH_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
if(NOT SPHEREMORPH_UI_SOURCES)
  return()
endif()
add_library(spheremorph_ui STATIC ${SPHEREMORPH_UI_SOURCES})
target_include_directories(spheremorph_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spheremorph_ui PUBLIC spheremorph_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent)
# Shaders and the application icon: resources/spheremorph.qrc (registered by ui::initResources()).
qt_add_resources(SPHEREMORPH_QRC_SOURCES ${PROJECT_SOURCE_DIR}/resources/spheremorph.qrc)
target_sources(spheremorph_ui PRIVATE ${SPHEREMORPH_QRC_SOURCES})
# Translations: translations/spheremorph_<lang>.ts compiled into the library as :/i18n/*.qm.
# `cmake --build build --target update_translations` refreshes the .ts files from the sources.
file(GLOB SPHEREMORPH_TS_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/translations/*.ts)
qt_add_translations(spheremorph_ui TS_FILES ${SPHEREMORPH_TS_FILES} RESOURCE_PREFIX /i18n
                    LUPDATE_OPTIONS -no-obsolete -locations none)
