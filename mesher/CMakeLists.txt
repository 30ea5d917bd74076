# Panel mesh type and geometry, shape generators, the space-frame mesher. CGAL and Embree are
# linked PRIVATE and included only by mesher/cgal_*.cpp and mesher/embree_*.cpp (each CGAL
# translation unit costs about 2 min and 2.4 GB to compile), behind plain-vector interfaces.
file(GLOB TETHYS_MESHER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tethys_mesher STATIC ${TETHYS_MESHER_SOURCES})
target_include_directories(tethys_mesher PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tethys_mesher PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL embree)
