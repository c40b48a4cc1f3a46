# spheremorph_core: the whole pipeline as plain C++ (Eigen, CGAL, Ipopt, Boost Graph, Assimp).
# It must never see Qt: no Qt target is linked here, and tests/core_qt_probe proves that a Qt
# include inside core fails to build.
file(GLOB_RECURSE SPHEREMORPH_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

add_library(spheremorph_core STATIC ${SPHEREMORPH_CORE_SOURCES})
target_include_directories(spheremorph_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(spheremorph_core
  PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL Boost::graph assimp::assimp PkgConfig::IPOPT)
target_compile_definitions(spheremorph_core PRIVATE CGAL_DISABLE_ROUNDING_MATH_CHECK CGAL_EIGEN3_ENABLED)
set_target_properties(spheremorph_core PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
