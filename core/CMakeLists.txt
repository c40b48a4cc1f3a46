# spheremorph_core: the whole pipeline as plain C++ (Eigen, CGAL, Ipopt, Boost Graph, Assimp).
# It must never see Qt: no Qt target is linked here, and tests/core_qt_probe proves that a Qt
# include inside core fails to build.
file(GLOB_RECURSE SPHEREMORPH_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

add_library(spheremorph_core STATIC ${SPHEREMORPH_CORE_SOURCES})
target_include_directories(spheremorph_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(spheremorph_core
  PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL Boost::graph assimp::assimp PkgConfig::IPOPT spheremorph_metis)
target_compile_definitions(spheremorph_core PRIVATE CGAL_DISABLE_ROUNDING_MATH_CHECK CGAL_EIGEN3_ENABLED)
set_target_properties(spheremorph_core PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

# CGAL 5.5's heat method swaps a default-constructed Eigen_sparse_matrix whose m_is_symmetric its
# default constructor leaves unset (CGAL/Eigen_sparse_matrix.h): UBSan's bool check stops every
# test at that load. The value is overwritten in the same swap and never read. The check is off
# for this one file, which instantiates the heat method; every other check stays on.
if(SPHEREMORPH_SANITIZE OR SPHEREMORPH_FUZZ)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/features/extremities.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=bool)
endif()
