file(GLOB TETHYS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tethys ${TETHYS_APP_SOURCES})
target_link_libraries(tethys PRIVATE tethys_io tethys_bem tethys_mesher)
