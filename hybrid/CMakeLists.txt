# The hybrid step: panel results lumped per space-frame member (and per segment along it) into
# 6-DOF shares and Morison-form coefficients, moment corrections, Morison-only members, member loads.
file(GLOB TETHYS_HYBRID_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tethys_hybrid STATIC ${TETHYS_HYBRID_SOURCES})
target_include_directories(tethys_hybrid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tethys_hybrid PUBLIC tethys_bem tethys_mesher)
